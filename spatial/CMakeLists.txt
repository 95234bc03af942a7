# libhexforge_spatial: the surface of the mesh as a set of quad slots kept up to date
# from deltas, and an Embree BVH over it; an Embree BVH over target triangles (TriangleBvh).
# Ray and closest-point queries, one component shared by the GUI's picking and the
# projection operator (DESIGN.md, "spatial/"). Knows no Qt.
find_package(embree 3 QUIET)
if(NOT TARGET embree)
  hexforge_missing("Embree 3" libembree-dev)
endif()

hexforge_require_tbb()  # batched closest-point queries

add_library(hexforge_spatial STATIC
  src/boundary_surface.cpp
  src/sharp_features.cpp
  src/surface_bvh.cpp
  src/triangle_bvh.cpp
)
add_library(Hexforge::spatial ALIAS hexforge_spatial)
target_include_directories(hexforge_spatial PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(hexforge_spatial PUBLIC cxx_std_20)
target_link_libraries(hexforge_spatial PUBLIC hexforge_kernel PRIVATE embree TBB::tbb)
