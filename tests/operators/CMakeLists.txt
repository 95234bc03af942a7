# The operator families, linked directly (hexforge_ops_*), driven through the document.
add_executable(operator_tests
  extrude_test.cpp
  face_refine_test.cpp
  hex_rotations_test.cpp
  journal_roundtrip_test.cpp
  make_conforming_test.cpp
  make_conforming_geometry_test.cpp
  plugin_modules_test.cpp
  random_edits_test.cpp
  refine3_test.cpp
  refinement_templates_test.cpp
  remove_test.cpp
  subdivide2_test.cpp
  fit_test.cpp
  groups_test.cpp
  projection_test.cpp
  targets_test.cpp
  loop_cut_test.cpp
  pad_test.cpp
  preview_test.cpp
  smooth_test.cpp
  smooth_property_test.cpp
  transform_test.cpp
  untangle_solver_test.cpp
  untangle_test.cpp
  vec3_parameters_test.cpp
)
hexforge_require_tbb()  # the smoothing test limits the threads (tbb::global_control)
target_link_libraries(operator_tests PRIVATE hexforge_ops_core hexforge_storage hexforge_plugins
                      GTest::gtest_main TBB::tbb)
target_include_directories(operator_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(operator_tests PRIVATE
  HEXFORGE_MODELS_DIR="${HEXFORGE_TEST_MODELS}"
  HEXFORGE_REFINE_MODULE="$<TARGET_FILE:hexforge_plugin_refine>"
  HEXFORGE_TOPOLOGY_MODULE="$<TARGET_FILE:hexforge_plugin_topology>"
  HEXFORGE_CONFORM_MODULE="$<TARGET_FILE:hexforge_plugin_conform>"
  HEXFORGE_GEOMETRY_MODULE="$<TARGET_FILE:hexforge_plugin_geometry>"
  HEXFORGE_GROUPS_MODULE="$<TARGET_FILE:hexforge_plugin_groups>"
  HEXFORGE_TARGETS_MODULE="$<TARGET_FILE:hexforge_plugin_targets>"
  HEXFORGE_PROJECT_MODULE="$<TARGET_FILE:hexforge_plugin_project>"
  HEXFORGE_UNTANGLE_MODULE="$<TARGET_FILE:hexforge_plugin_untangle>")
add_dependencies(operator_tests hexforge_plugin_refine hexforge_plugin_topology hexforge_plugin_conform
                 hexforge_plugin_geometry hexforge_plugin_groups hexforge_plugin_targets hexforge_plugin_project
                 hexforge_plugin_untangle)
gtest_discover_tests(operator_tests DISCOVERY_MODE PRE_TEST)
