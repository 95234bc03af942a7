# hexforge-bench: one JSON object per line (DESIGN.md, "Benchmarks"). Not a test: figures
# are read by people and copied into README's performance table; CI only smoke-runs --quick.
add_executable(hexforge-bench
  main.cpp
  harness.cpp
  kernel_benchmarks.cpp
  storage_benchmarks.cpp
)
target_include_directories(hexforge-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexforge-bench PRIVATE hexforge_kernel hexforge_storage)
set_target_properties(hexforge-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
