# Every third-party dependency comes from a Debian 12 package; when one is missing
# the configure step names the package to install instead of a CMake internals error.

macro(hexforge_missing what package)
  message(FATAL_ERROR "Hexforge needs ${what}: install the Debian package '${package}' "
                      "(apt-get install ${package}), or run tools/setup.")
endmacro()

macro(hexforge_require_eigen)
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  if(NOT TARGET Eigen3::Eigen)
    hexforge_missing("Eigen 3" libeigen3-dev)
  endif()
endmacro()

macro(hexforge_require_gtest)
  find_package(GTest QUIET)
  if(NOT TARGET GTest::gtest_main)
    hexforge_missing("GoogleTest" libgtest-dev)
  endif()
  include(GoogleTest)
endmacro()

macro(hexforge_require_benchmark)
  find_package(benchmark QUIET)
  if(NOT TARGET benchmark::benchmark)
    hexforge_missing("Google Benchmark" libbenchmark-dev)
  endif()
endmacro()

macro(hexforge_require_json)
  find_package(nlohmann_json 3 QUIET)
  if(NOT TARGET nlohmann_json::nlohmann_json)
    hexforge_missing("nlohmann-json" nlohmann-json3-dev)
  endif()
endmacro()

macro(hexforge_require_cli11)
  find_package(CLI11 QUIET)
  if(NOT TARGET CLI11::CLI11)
    hexforge_missing("CLI11" libcli11-dev)
  endif()
endmacro()

macro(hexforge_require_tbb)
  find_package(TBB QUIET)
  if(NOT TARGET TBB::tbb)
    hexforge_missing("oneTBB" libtbb-dev)
  endif()
endmacro()
