cmake_minimum_required(VERSION 3.25)
project(Hexforge VERSION 0.1.0 LANGUAGES CXX)

# Release by default: users and CI should never get an unoptimised build by accident.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HEXFORGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HEXFORGE_BUILD_BENCH "Build hexforge-bench" ON)
option(HEXFORGE_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(HEXFORGE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HEXFORGE_BUILD_GUI "Build the Qt6 GUI (hexforge without arguments, hexforge render)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Same bits on every machine: no fused multiply-add contraction, no fast-math.
# -Wmissing-field-initializers fires on designated initializers that rely on default
# member initializers, which is the idiom for option structs here.
# -Wrestrict: GCC 12 false positives inside std::string concatenation (GCC PR 105329).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(HEXFORGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HexforgeDependencies)

hexforge_require_eigen()
include(HexforgePlugin)

add_subdirectory(kernel)
add_subdirectory(storage)
add_subdirectory(plugins)
add_subdirectory(operators)
# spatial/ (Embree) is part of the SDK with or without the GUI: projection needs it headless.
add_subdirectory(spatial)
if(HEXFORGE_BUILD_GUI)
  add_subdirectory(gui)
endif()
add_subdirectory(cli)
include(HexforgeInstall)

if(HEXFORGE_BUILD_TESTS)
  hexforge_require_gtest()
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXFORGE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(HEXFORGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
