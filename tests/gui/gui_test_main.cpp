// main() of the GUI tests: a QApplication (the tests run under Xvfb: see CMakeLists.txt)
// and a private, empty place for everything the GUI writes (unnamed projects, settings,
// the recent sessions' thumbnails).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <QApplication>
#include <QSurfaceFormat>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests (ctest's discovery) needs no window system.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  char pattern[] = "/tmp/hexforge-gui-test-XXXXXX";
  const char* dir = ::mkdtemp(pattern);  // 0700, as XDG_RUNTIME_DIR must be
  if (!dir) return 2;
  ::setenv("XDG_RUNTIME_DIR", dir, 1);
  ::setenv("XDG_CONFIG_HOME", (std::string(dir) + "/config").c_str(), 1);
  ::setenv("XDG_DATA_HOME", (std::string(dir) + "/data").c_str(), 1);
  ::setenv("XDG_CACHE_HOME", (std::string(dir) + "/cache").c_str(), 1);
  ::setenv("HEXFORGE_UNNAMED_DIR", (std::string(dir) + "/unnamed").c_str(), 1);
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  const int result = RUN_ALL_TESTS();
  std::error_code ignored;
  std::filesystem::remove_all(dir, ignored);
  return result;
}
