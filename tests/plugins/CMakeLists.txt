add_subdirectory(fixtures)

add_executable(plugins_tests
  plugin_host_test.cpp
  plugin_isolation_test.cpp
  search_path_test.cpp
)
target_link_libraries(plugins_tests PRIVATE hexforge_plugins hexforge_kernel GTest::gmock GTest::gtest_main)
target_compile_definitions(plugins_tests PRIVATE HEXFORGE_FIXTURE_PLUGIN_DIR="${fixture_plugin_dir}")
add_dependencies(plugins_tests ${fixture_plugin_targets})
gtest_discover_tests(plugins_tests DISCOVERY_MODE PRE_TEST)

# The installed SDK, used the way a third party would (see the script).
add_executable(twist_smoke twist_smoke.cpp)
target_link_libraries(twist_smoke PRIVATE hexforge_plugins hexforge_kernel)
add_test(NAME plugins.out_of_tree_twist
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin_test.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/plugins/examples/twist $<TARGET_FILE:twist_smoke>
          ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(plugins.out_of_tree_twist PROPERTIES TIMEOUT 180 LABELS "plugins;install")
