#include "hexforge/gui/statistics_panel.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTimer>
#include <QVBoxLayout>

#include "hexforge/gui/session.hpp"

namespace hexforge::gui {

StatisticsPanel::StatisticsPanel(Session& session, QWidget* parent) : QWidget(parent), session_(session) {
  // The panel shares the right-hand column with the inspector and the history: its
  // minimum size bounds how narrow that column and how short this dock can be made, so
  // it must stay small. The state wraps beside the button (a no-wrap label would ask
  // for its whole text's width); the figures (eleven lines, longer with an undefined
  // genus) wrap in a scroll area instead of asking for their whole height.
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  state_ = new QLabel(this);
  state_->setObjectName("statistics:state");
  state_->setWordWrap(true);
  compute_ = new QPushButton(tr("Compute"), this);
  compute_->setObjectName("statistics:compute");
  row->addWidget(state_, 1);
  row->addWidget(compute_, 0, Qt::AlignTop);
  layout->addLayout(row);
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("statistics:scroll");
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // the figures wrap instead
  figures_ = new QLabel;
  figures_->setObjectName("statistics:figures");
  figures_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  figures_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  figures_->setWordWrap(true);
  scroll->setWidget(figures_);
  layout->addWidget(scroll, 1);
  connect(compute_, &QPushButton::clicked, &session_, &Session::computeStatistics);
  // The automatic computation waits for the event loop to be idle, like the checkpoint:
  // a burst of changes asks for it once, after the last.
  autoCompute_ = new QTimer(this);
  autoCompute_->setSingleShot(true);
  autoCompute_->setInterval(0);
  connect(autoCompute_, &QTimer::timeout, this, [this] {
    if (!session_.busy() && !session_.statisticsCurrent() && !session_.computingStatistics() &&
        session_.document().mesh().liveHexCount() <= autoLimit_)
      session_.computeStatistics();
  });
  connect(&session_, &Session::statisticsChanged, this, &StatisticsPanel::onStateChanged);
  connect(&session_, &Session::busyChanged, this, [this](bool busy) {
    if (!busy) onStateChanged();
    else refresh();
  });
  onStateChanged();
}

QString StatisticsPanel::text() const { return state_->text() + "\n" + figures_->text(); }

void StatisticsPanel::onStateChanged() {
  // Small meshes stay current by themselves (a few ms on the reader); big ones on request.
  if (!session_.busy() && !session_.statisticsCurrent()) autoCompute_->start();
  refresh();
}

void StatisticsPanel::refresh() {
  const bool current = !session_.busy() && session_.statisticsCurrent();
  compute_->setEnabled(!session_.busy() && !session_.computingStatistics() && !current);
  if (session_.computingStatistics()) state_->setText(tr("Computing …"));
  else if (!current) state_->setText(tr("Out of date — Compute"));
  else state_->setText(tr("Current (event %1)").arg(session_.document().head()));
  if (!current) {
    // Never the figures of another state.
    figures_->clear();
    return;
  }
  const kernel::MeshStatistics& s = *session_.statistics();
  QString valences;
  for (int v : s.edgeValences) valences += QString::number(v) + " ";
  const QString genus = s.genusUndefined.empty()
                            ? QString::number(s.genus)
                            : tr("undefined (%1)").arg(QString::fromStdString(s.genusUndefined));
  figures_->setText(tr("vertices %1\nhexes %2\nboundary faces %3\ngenus %4\nblocks %5\nsingular vertices %6\n"
                       "singular edges %7\nedge valences %8\nSJ min %9 avg %10\nhanging vertices %11\ninverted %12")
                        .arg(s.vertices).arg(s.hexes).arg(s.boundaryFaces).arg(genus).arg(s.blocks)
                        .arg(s.singularVertices).arg(s.singularEdges).arg(valences)
                        .arg(s.sjMin, 0, 'f', 3).arg(s.sjAvg, 0, 'f', 3).arg(s.hangingVertices).arg(s.invertedHexes));
}

}  // namespace hexforge::gui
