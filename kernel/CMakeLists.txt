# libhexforge_kernel: everything the model is and every rule it obeys. Eigen only.
add_library(hexforge_kernel SHARED
  src/blob.cpp
  src/dag.cpp
  src/document_state.cpp
  src/group_upkeep.cpp
  src/groups.cpp
  src/face_geometry.cpp
  src/delta.cpp
  src/document.cpp
  src/grid.cpp
  src/growth_limit.cpp
  src/history.cpp
  src/interfaces.cpp
  src/invariants.cpp
  src/journal.cpp
  src/journal_replay.cpp
  src/mesh.cpp
  src/operator.cpp
  src/operator_arguments.cpp
  src/parameters.cpp
  src/quality.cpp
  src/registry.cpp
  src/state_arrays.cpp
  src/statistics.cpp
  src/text.cpp
  src/targets.cpp
  src/transaction.cpp
  src/triangle_surface.cpp
)
add_library(Hexforge::kernel ALIAS hexforge_kernel)
target_include_directories(hexforge_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(hexforge_kernel PUBLIC Eigen3::Eigen)
target_compile_features(hexforge_kernel PUBLIC cxx_std_20)
set_target_properties(hexforge_kernel PROPERTIES OUTPUT_NAME hexforge_kernel)
