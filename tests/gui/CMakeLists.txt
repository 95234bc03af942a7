# spatial/ (no display needed) and the GUI: the window tests need an X server for
# OpenGL, so ctest wraps them in `xvfb-run -a` (24-bit screen: xvfb-run's default 8-bit
# one has no usable GL visual); `hexforge render` is tested with no display at all.
add_executable(spatial_tests spatial_test.cpp camera_test.cpp scene_rebuild_test.cpp target_geometry_test.cpp
                             edge_chain_test.cpp feature_geometry_test.cpp)
target_include_directories(spatial_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(spatial_tests PRIVATE hexforge_spatial hexforge_gui_core hexforge_ops_refine hexforge_ops_topology GTest::gtest_main)
gtest_discover_tests(spatial_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "gui.")

# The history panel's Qt-free layout model, driven by the tests' tiny operators.
add_executable(history_layout_tests history_layout_test.cpp)
target_include_directories(history_layout_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(history_layout_tests PRIVATE hexforge_gui_core GTest::gtest_main)
gtest_discover_tests(history_layout_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "gui.")

# The example third-party plugin, built in-tree for the operator panel test only.
set(gui_fixture_plugins "${CMAKE_CURRENT_BINARY_DIR}/plugins")
hexforge_add_plugin(gui-test-acme ${CMAKE_SOURCE_DIR}/plugins/examples/twist/twist.cpp
                    OUTPUT_DIRECTORY "${gui_fixture_plugins}" NO_INSTALL)
target_compile_definitions(hexforge_plugin_gui-test-acme PRIVATE ACME_TWIST_VERSION="1.0.0")
hexforge_add_plugin(gui-test-wait wait_for_cancel_plugin.cpp OUTPUT_DIRECTORY "${gui_fixture_plugins}" NO_INSTALL)

find_package(Qt6 REQUIRED COMPONENTS Gui Widgets Test)
add_executable(gui_tests gui_test_main.cpp gui_window_test.cpp history_panel_test.cpp start_view_test.cpp
                         hover_repick_test.cpp worker_test.cpp statistics_panel_test.cpp groups_panel_test.cpp targets_panel_test.cpp checkpoint_test.cpp
                         feature_pairing_test.cpp
                         render_edges_test.cpp transform_tool_test.cpp)
target_include_directories(gui_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(gui_tests PRIVATE hexforge_gui Qt6::Test GTest::gtest)
target_compile_definitions(gui_tests PRIVATE HEXFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(gui_tests hexforge_plugin_gui-test-acme hexforge_plugin_gui-test-wait hexforge_plugin_refine
                 hexforge_plugin_topology hexforge_plugin_targets hexforge_plugin_project hexforge_plugin_untangle)

# Every test of gui_tests is registered by discovery (no hand-kept list), each run in its
# own Xvfb: xvfb-run wraps discovery and the tests through the target's emulator property.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  set_target_properties(gui_tests PROPERTIES
    CROSSCOMPILING_EMULATOR "${XVFB_RUN};-a;-s;-screen 0 1600x1200x24 -nolisten tcp")
  # xvfb-run -a picks its display number racily: one window test at a time.
  gtest_discover_tests(gui_tests DISCOVERY_MODE PRE_TEST TEST_PREFIX "gui.window." DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120 LABELS gui RESOURCE_LOCK xvfb_run
               ENVIRONMENT "HEXFORGE_PLUGIN_PATH=${CMAKE_BINARY_DIR}/lib/hexforge/plugins:${gui_fixture_plugins}")
else()
  message(WARNING "xvfb-run not found (Debian package 'xvfb'): the GUI window tests are not registered")
endif()

add_executable(render_command_test render_command_test.cpp)
target_link_libraries(render_command_test PRIVATE Qt6::Gui GTest::gtest_main)
target_compile_definitions(render_command_test PRIVATE HEXFORGE_EXE="$<TARGET_FILE:hexforge>"
                                                       HEXFORGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(render_command_test hexforge)
add_test(NAME gui.render_command COMMAND render_command_test)
set_tests_properties(gui.render_command PROPERTIES TIMEOUT 120 LABELS "gui"
  ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:;QT_QPA_PLATFORM=unset:")
