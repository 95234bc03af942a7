# File formats at the file level (MEDIT, VTK) plus the atomic writer every export goes
# through, and the glue that turns files into kernel meshes (mesh_files.cpp).
add_library(hexforge_storage STATIC
  src/atomic_write.cpp
  src/file_error.cpp
  src/medit_compare.cpp
  src/medit_reader.cpp
  src/medit_writer.cpp
  src/mesh_files.cpp
  src/vtk_writer.cpp
)
target_include_directories(hexforge_storage
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
)
target_compile_features(hexforge_storage PUBLIC cxx_std_20)
target_link_libraries(hexforge_storage PUBLIC hexforge_kernel)
