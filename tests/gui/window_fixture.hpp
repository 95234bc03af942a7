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
  }
  void stop() {
    window.reset();
    session.reset();
  }
  Viewport* viewport() const { return window->viewport(); }
  QPoint centre() const { return QPoint(viewport()->width() / 2, viewport()->height() / 2); }
  void hoverCentre() {
    // A real mouse move, as the user makes it (the viewport tracks the mouse); first
    // elsewhere, since Qt drops a move to where the pointer already is. Under Xvfb a move
    // right after a mesh change is now and then merged away before it is delivered, so a
    // few attempts (each a genuine move) before the test goes on; what the test asserts
    // about the hover comes after.
    for (int attempt = 0; attempt < 5; ++attempt) {
      QTest::mouseMove(viewport(), centre() + QPoint(7 + attempt, 5));
      QCoreApplication::processEvents();
      QTest::mouseMove(viewport(), centre());
      QCoreApplication::processEvents();
      if (session->hover()) return;
      QTest::qWait(20);
    }
  }
  void key(int k, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::keyClick(viewport(), Qt::Key(k), m);
    QCoreApplication::processEvents();
  }

  std::unique_ptr<Session> session;
  std::unique_ptr<MainWindow> window;

 private:
  QSize size_;
};

}  // namespace hexforge::gui
