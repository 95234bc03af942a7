#pragma once
// The main window on a fresh session, driven by real (synthetic) mouse and key events:
// shared by the window tests and the history panel tests.

#include <gtest/gtest.h>

#include <memory>

#include <QCoreApplication>
#include <QTest>

#include "hexforge/gui/main_window.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/gui/viewport.hpp"

namespace hexforge::gui {

class WindowFixture : public ::testing::Test {
 protected:
  explicit WindowFixture(QSize size) : size_(size) {}
  void SetUp() override { start(); }
  void TearDown() override { stop(); }
  void start() {
    session = std::make_unique<Session>();
    window = std::make_unique<MainWindow>(*session);
    window->resize(size_);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    window->activateWindow();
    window->viewport()->setFocus();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
    viewport()->setStandardView("front");
    settle();  // the first statistics and checkpoint check are done: changes act at once
  }
  void stop() {
    window.reset();
    session.reset();
  }
  Viewport* viewport() const { return window->viewport(); }
  QPoint centre() const { return QPoint(viewport()->width() / 2, viewport()->height() / 2); }
  // A real mouse move to `p`, as the user makes it (the viewport tracks the mouse); first
  // elsewhere, since Qt drops a move to where the pointer already is. Under Xvfb the
  // second of two quick synthetic moves is now and then not delivered (the viewport's
  // cursor stays at the first), so the pair is repeated until the viewport has seen the
  // cursor at `p`; the test fails if it never does, or if nothing is hovered there.
  void hoverCentre() { hoverAt(centre()); }
  void hoverAt(QPoint p) {
    moveMouseTo(p);
    ASSERT_TRUE(session->hover()) << "nothing hovered at (" << p.x() << ", " << p.y() << ") after a mouse move there";
  }
  void moveMouseTo(QPoint p) {
    for (int attempt = 0; attempt < 5 && viewport()->cursor() != QPointF(p); ++attempt) {
      QTest::mouseMove(viewport(), p + QPoint(7 + attempt, 5));
      QCoreApplication::processEvents();
      QTest::mouseMove(viewport(), p);
      QCoreApplication::processEvents();
    }
    ASSERT_EQ(viewport()->cursor(), std::optional<QPointF>(QPointF(p))) << "the mouse move never reached the viewport";
  }
  // A key press, then until what it asked for is done: a change asked while the
  // background reader runs (an idle-time checkpoint after the previous event) is
  // deferred until the reader is idle, not refused.
  void key(int k, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::keyClick(viewport(), Qt::Key(k), m);
    QCoreApplication::processEvents();
    settle();
  }
  void settle() {
    ASSERT_TRUE(QTest::qWaitFor([&] { return session->reader().idle() && session->deferredCount() == 0; }, 30000))
        << "a deferred change never ran";
  }

  std::unique_ptr<Session> session;
  std::unique_ptr<MainWindow> window;

 private:
  QSize size_;
};

}  // namespace hexforge::gui
