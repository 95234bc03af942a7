# The `hexforge` executable. CLI11 is slow to parse, so only main.cpp includes it;
# each subcommand lives in commands/ behind a plain function.
hexforge_require_cli11()
hexforge_require_json()

add_executable(hexforge
  main.cpp
  commands/apply.cpp
  commands/convert.cpp
  commands/export.cpp
  commands/head_moves.cpp
  commands/list.cpp
  commands/log.cpp
  commands/new.cpp
  commands/plugins.cpp
  commands/run.cpp
  commands/stats.cpp
  commands/verify.cpp
  operator_help.cpp
  statistics_report.cpp
)
target_include_directories(hexforge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexforge PRIVATE hexforge_kernel hexforge_storage hexforge_spatial hexforge_plugins CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
target_compile_definitions(hexforge PRIVATE HEXFORGE_VERSION="${PROJECT_VERSION}")
# The executable finds the kernel library next to itself, in the build tree and installed.
set_target_properties(hexforge PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  BUILD_RPATH "$ORIGIN/../lib;${CMAKE_BINARY_DIR}/lib"
  INSTALL_RPATH "$ORIGIN/../lib")

# The GUI and `hexforge render` (gui/), when configured with HEXFORGE_BUILD_GUI.
if(TARGET hexforge_gui)
  target_sources(hexforge PRIVATE commands/gui.cpp)
  target_link_libraries(hexforge PRIVATE hexforge_gui)
  target_compile_definitions(hexforge PRIVATE HEXFORGE_WITH_GUI=1)
endif()
