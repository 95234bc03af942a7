add_executable(kernel_tests
  adjacency_test.cpp
  delta_test.cpp
  document_test.cpp
  history_test.cpp
  hex_tables_test.cpp
  interfaces_test.cpp
  invariants_test.cpp
  journal_test.cpp
  quality_test.cpp
  statistics_test.cpp
  growth_limit_test.cpp
  mesh_at_test.cpp
)
target_link_libraries(kernel_tests PRIVATE hexforge_kernel GTest::gtest_main)
target_include_directories(kernel_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
gtest_discover_tests(kernel_tests DISCOVERY_MODE PRE_TEST)
