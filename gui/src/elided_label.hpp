#pragma once
// A one-line label that never asks for more width than it gets: its text is elided
// ("…") to fit, the whole text is its tooltip. The status bar uses it so a long message
// cannot run into the counts beside it or push them out of the window.

#include <QLabel>
#include <QPainter>

namespace hexforge::gui {

class ElidedLabel : public QLabel {
 public:
  using QLabel::QLabel;
  void setFullText(const QString& text) {
    setText(text);
    setToolTip(text);
    update();
  }
  // What is drawn: the text cut to the label's width.
  QString shownText() const { return fontMetrics().elidedText(text(), Qt::ElideRight, contentsRect().width()); }
  QSize minimumSizeHint() const override { return {0, QLabel::minimumSizeHint().height()}; }
  QSize sizeHint() const override { return {0, QLabel::sizeHint().height()}; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.setPen(palette().color(foregroundRole()));
    p.drawText(contentsRect(), Qt::AlignLeft | Qt::AlignVCenter, shownText());
  }
};

}  // namespace hexforge::gui
