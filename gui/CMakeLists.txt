# gui/: the Qt6 window (hexforge_gui) on top of a Qt-free view model (hexforge_gui_core:
# camera, surface vertex data, scene) that the benchmarks use without Qt or a display.
find_package(Qt6 6.2 QUIET COMPONENTS Widgets OpenGL OpenGLWidgets Test)
if(NOT Qt6_FOUND)
  message(FATAL_ERROR "HEXFORGE_BUILD_GUI is ON but Qt 6 (Widgets, OpenGL, OpenGLWidgets) was not found: "
                      "install the Debian packages 'qt6-base-dev libqt6opengl6-dev' (or run tools/setup), "
                      "or configure with -DHEXFORGE_BUILD_GUI=OFF.")
endif()

add_library(hexforge_gui_core STATIC
  src/camera.cpp
  src/edge_chain.cpp
  src/face_loop.cpp
  src/feature_geometry.cpp
  src/history_layout.cpp
  src/scene.cpp
  src/selection_geometry.cpp
  src/surface_geometry.cpp
  src/target_geometry.cpp
)
target_include_directories(hexforge_gui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hexforge_gui_core PUBLIC hexforge_kernel hexforge_spatial)

add_library(hexforge_gui STATIC
  include/hexforge/gui/background_reader.hpp
  include/hexforge/gui/history_panel.hpp
  include/hexforge/gui/mesh_file_filters.hpp
  include/hexforge/gui/main_window.hpp
  include/hexforge/gui/operator_panel.hpp
  include/hexforge/gui/operator_runner.hpp
  include/hexforge/gui/project_files.hpp
  include/hexforge/gui/recent_sessions.hpp
  include/hexforge/gui/selection_model.hpp
  include/hexforge/gui/session.hpp
  include/hexforge/gui/start_dialog.hpp
  include/hexforge/gui/statistics_panel.hpp
  include/hexforge/gui/groups_panel.hpp
  include/hexforge/gui/feature_renderer.hpp
  include/hexforge/gui/target_display.hpp
  include/hexforge/gui/target_renderer.hpp
  include/hexforge/gui/targets_panel.hpp
  include/hexforge/gui/tool_mode.hpp
  include/hexforge/gui/transform_tool.hpp
  include/hexforge/gui/viewport.hpp
  src/background_reader.cpp
  src/main_window.cpp
  src/mesh_renderer.cpp
  src/offscreen_render.cpp
  src/operator_panel.cpp
  src/operator_runner.cpp
  src/project_files.cpp
  src/display_support.cpp
  src/elided_label.hpp
  src/recent_sessions.cpp
  src/start_dialog.cpp
  src/history_panel.cpp
  src/mesh_file_filters.cpp
  src/run_gui.cpp
  src/selection_model.cpp
  src/session.cpp
  src/statistics_panel.cpp
  src/groups_panel.cpp
  src/feature_renderer.cpp
  src/target_renderer.cpp
  src/targets_panel.cpp
  src/tool_mode.cpp
  src/transform_tool.cpp
  src/viewport.cpp
)
set_target_properties(hexforge_gui PROPERTIES AUTOMOC ON)
target_link_libraries(hexforge_gui PUBLIC hexforge_gui_core hexforge_storage hexforge_plugins
                                          Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
