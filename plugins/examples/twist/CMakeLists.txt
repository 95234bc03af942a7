# A third-party Hexforge plugin, built out of tree against an installed Hexforge:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/hexforge/is/installed
#   cmake --build build
#   HEXFORGE_PLUGIN_PATH=$PWD/build/lib/hexforge/plugins hexforge ops
cmake_minimum_required(VERSION 3.25)
project(AcmeTwist VERSION 1.0.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Hexforge 0.1 REQUIRED)

# Target hexforge_plugin_acme, file hexforge-plugin-acme.so in build/lib/hexforge/plugins,
# installed to <prefix>/lib/hexforge/plugins.
hexforge_add_plugin(acme twist.cpp)
target_compile_definitions(hexforge_plugin_acme PRIVATE ACME_TWIST_VERSION="${PROJECT_VERSION}")
# Designated initializers that leave fields to their defaults are the idiom of the SDK's
# declarations; -Wextra would flag each of them.
target_compile_options(hexforge_plugin_acme PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
