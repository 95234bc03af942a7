#include "hexforge/gui/tool_mode.hpp"

#include <QPainter>

namespace hexforge::gui {

void drawPivotMarker(QPainter& painter, QPointF at) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing);
  // Light under dark: visible on the light background and on the mesh alike.
  painter.setPen(QPen(QColor(255, 255, 255, 220), 4));
  painter.setBrush(Qt::NoBrush);
  painter.drawEllipse(at, 6, 6);
  painter.setPen(QPen(QColor(230, 110, 0), 2));
  painter.drawEllipse(at, 6, 6);
  painter.drawLine(at + QPointF(-10, 0), at + QPointF(-3, 0));
  painter.drawLine(at + QPointF(3, 0), at + QPointF(10, 0));
  painter.drawLine(at + QPointF(0, -10), at + QPointF(0, -3));
  painter.drawLine(at + QPointF(0, 3), at + QPointF(0, 10));
  painter.restore();
}

}  // namespace hexforge::gui
