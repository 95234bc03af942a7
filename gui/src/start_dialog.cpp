#include "hexforge/gui/start_dialog.hpp"

#include <QDialogButtonBox>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace hexforge::gui {

namespace {

// A blank frame where a thumbnail is not known (yet).
QPixmap placeholder(const QPalette& palette) {
  QPixmap p(kThumbnailWidth, kThumbnailHeight);
  p.fill(palette.color(QPalette::AlternateBase));
  QPainter painter(&p);
  painter.setPen(palette.color(QPalette::Mid));
  painter.drawRect(0, 0, kThumbnailWidth - 1, kThumbnailHeight - 1);
  painter.drawText(p.rect(), Qt::AlignCenter, QObject::tr("no preview"));
  return p;
}

}  // namespace

StartDialog::StartDialog(std::vector<RecentSession> sessions, QWidget* parent)
    : QDialog(parent), sessions_(std::move(sessions)) {
  setObjectName("start");
  setWindowTitle(tr("Recent sessions"));
  auto* layout = new QVBoxLayout(this);
  auto* title = new QLabel(sessions_.empty() ? tr("No recent sessions.") : tr("Continue where you left off — click a session:"), this);
  layout->addWidget(title);
  list_ = new QListWidget(this);
  list_->setObjectName("start:list");
  list_->setIconSize(QSize(kThumbnailWidth, kThumbnailHeight));
  list_->setSpacing(2);
  list_->setMinimumSize(560, 420);
  layout->addWidget(list_, 1);
  for (int row = 0; row < int(sessions_.size()); ++row) {
    auto* item = new QListWidgetItem(list_);
    item->setData(Qt::UserRole, QString::fromStdString(sessions_[std::size_t(row)].path.string()));
    fill(row);
  }
  // One click opens: the list is a choice of what to open, not a selection to act on.
  // Enter on the current row does too; whichever comes first (a click may also activate).
  auto open = [this](QListWidgetItem* item) {
    if (!item || result() == QDialog::Accepted) return;
    setResult(QDialog::Accepted);
    emit openRequested(item->data(Qt::UserRole).toString());
    accept();
  };
  connect(list_, &QListWidget::itemClicked, this, open);
  connect(list_, &QListWidget::itemActivated, this, open);
  auto* buttons = new QDialogButtonBox(this);
  QPushButton* fresh = buttons->addButton(tr("New unit cube"), QDialogButtonBox::RejectRole);
  fresh->setObjectName("start:new");
  QPushButton* browse = buttons->addButton(tr("Browse…"), QDialogButtonBox::ActionRole);
  browse->setObjectName("start:browse");
  connect(fresh, &QPushButton::clicked, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, [this] {
    emit browseRequested();
    accept();
  });
  layout->addWidget(buttons);
  QTimer::singleShot(0, this, [this] { completeNext(0); });
}

void StartDialog::fill(int row) {
  const RecentSession& s = sessions_[std::size_t(row)];
  QListWidgetItem* item = list_->item(row);
  const QString hexes = s.hexes ? tr("%1 hexes").arg(QLocale().toString(qlonglong(*s.hexes))) : tr("hexes not known yet");
  item->setText(QString("%1\n%2 · %3 · %4 events\nhead #%5 %6")
                    .arg(s.name, QLocale().toString(s.modified, QLocale::ShortFormat), hexes)
                    .arg(s.events)
                    .arg(s.head)
                    .arg(s.headLabel));
  item->setToolTip(QString::fromStdString(s.path.string()));
  item->setIcon(s.thumbnail.isNull() ? QIcon(placeholder(palette())) : QIcon(QPixmap::fromImage(s.thumbnail)));
}

void StartDialog::completeNext(int row) {
  for (; row < int(sessions_.size()); ++row) {
    RecentSession& s = sessions_[std::size_t(row)];
    if (s.hexes && !s.thumbnail.isNull()) continue;
    if (completeFromFile(s, kReadLimitBytes)) fill(row);
    // The next one on the next turn of the event loop: clicks stay responsive.
    QTimer::singleShot(0, this, [this, row] { completeNext(row + 1); });
    return;
  }
  emit completed();
}

}  // namespace hexforge::gui
