# hexforge-bench: one JSON object per line (DESIGN.md, "Benchmarks"). Not a test: figures
# are read by people and copied into README's performance table; CI only smoke-runs --quick.
add_executable(hexforge-bench
  main.cpp
  conform_benchmarks.cpp
  document_benchmarks.cpp
  format_benchmarks.cpp
  geometry_benchmarks.cpp
  groups_benchmarks.cpp
  harness.cpp
  journal_benchmarks.cpp
  kernel_benchmarks.cpp
  operator_benchmarks.cpp
  storage_benchmarks.cpp
  target_benchmarks.cpp
  untangle_benchmarks.cpp
)
# The document benchmarks drive the kernel with the tests' tiny operators, so their
# figures measure the document and the project file, not an operator's algorithm.
target_include_directories(hexforge-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/support)
# OpenMesh directly too: targets.load_stl_binary.openmesh_trimesh times its own reader.
# (Imported targets are per directory: storage/ found it already.)
find_package(OpenMesh REQUIRED)
target_link_libraries(hexforge-bench PRIVATE hexforge_kernel hexforge_storage hexforge_spatial hexforge_ops_core OpenMeshCore)
set_target_properties(hexforge-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(hexforge-bench PRIVATE HEXFORGE_EXAMPLE_JOURNALS_DIR="${CMAKE_SOURCE_DIR}/examples/journals")
# The viewport's CPU side (gui/'s Qt-free view model), when the GUI is configured.
if(TARGET hexforge_gui_core)
  target_sources(hexforge-bench PRIVATE gui_benchmarks.cpp history_benchmarks.cpp)
  target_link_libraries(hexforge-bench PRIVATE hexforge_gui_core)
endif()
# The end-to-end GUI benchmarks in a real window (needs a display: xvfb-run).
if(TARGET hexforge_gui)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(hexforge-gui-bench gui_e2e_main.cpp gui_e2e_benchmarks.cpp harness.cpp)
  target_include_directories(hexforge-gui-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hexforge-gui-bench PRIVATE hexforge_gui Qt6::Test)
  set_target_properties(hexforge-gui-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
