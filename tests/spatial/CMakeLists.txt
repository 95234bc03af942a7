# spatial/'s queries without the GUI (TriangleBvh; SurfaceBvh's closest points): no display,
# built and run with or without HEXFORGE_BUILD_GUI. The picking tests that need gui/'s
# Scene stay in tests/gui/spatial_test.cpp.
add_executable(spatial_query_tests triangle_bvh_test.cpp surface_closest_point_test.cpp sharp_features_test.cpp)
# spatial/src too: the tests' brute force uses the BVHs' own closest-point arithmetic;
# tests/support for the tiny operators that edit a document.
target_include_directories(spatial_query_tests PRIVATE ${CMAKE_SOURCE_DIR}/spatial/src ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(spatial_query_tests PRIVATE hexforge_spatial GTest::gtest_main)
gtest_discover_tests(spatial_query_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "spatial.")

# The installed SDK's Hexforge::spatial, used the way a third party would (see the script).
add_test(NAME spatial.installed_sdk
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_spatial_test.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/installed_consumer
          ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}" "${HEXFORGE_SANITIZE}")
set_tests_properties(spatial.installed_sdk PROPERTIES TIMEOUT 180 LABELS "spatial;install")
