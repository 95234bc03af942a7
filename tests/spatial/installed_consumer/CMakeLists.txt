# A third party using Hexforge::spatial from the installed SDK (installed_spatial_test.sh).
cmake_minimum_required(VERSION 3.25)
project(spatial_consumer LANGUAGES CXX)
find_package(Hexforge REQUIRED)
add_executable(spatial_consumer main.cpp)
target_link_libraries(spatial_consumer PRIVATE Hexforge::spatial)
