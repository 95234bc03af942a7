# Operator families. Each is a plugin module built against the kernel SDK only
# (hexforge_add_plugin); its code is a static library, hexforge_ops_<family>, that the
# module wraps, so tests and benchmarks link the operators directly instead of loading
# them. Symbols stay hidden as in the modules themselves.

function(hexforge_operator_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Hexforge::kernel)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()

# Shared by the families: templates, rotations, lattice points -> vertices, geometry.
hexforge_operator_library(hexforge_ops_common
  common/face_geometry.cpp
  common/interface_vertices.cpp
  common/lattice_vertices.cpp
  common/refine_hexes.cpp
)

hexforge_operator_library(hexforge_ops_refine
  refine/face_refine.cpp
  refine/refine3.cpp
  refine/register.cpp
  refine/subdivide2.cpp
)
target_link_libraries(hexforge_ops_refine PUBLIC hexforge_ops_common)
hexforge_add_plugin(refine refine/plugin.cpp)
target_link_libraries(hexforge_plugin_refine PRIVATE hexforge_ops_refine)

hexforge_operator_library(hexforge_ops_topology
  topology/extrude.cpp
  topology/extrude_checks.cpp
  topology/extrude_plan.cpp
  topology/loop_cut.cpp
  topology/pad.cpp
  topology/register.cpp
  topology/remove.cpp
)
target_link_libraries(hexforge_ops_topology PUBLIC hexforge_ops_common)
hexforge_add_plugin(topology topology/plugin.cpp)
target_link_libraries(hexforge_plugin_topology PRIVATE hexforge_ops_topology)

hexforge_operator_library(hexforge_ops_conform
  conform/conformity_check.cpp
  conform/descendant_points.cpp
  conform/make_conforming.cpp
  conform/refined_region.cpp
  conform/register.cpp
  conform/transition_plan.cpp
  conform/interface_geometry.cpp
)
target_link_libraries(hexforge_ops_conform PUBLIC hexforge_ops_common)
hexforge_add_plugin(conform conform/plugin.cpp)
target_link_libraries(hexforge_plugin_conform PRIVATE hexforge_ops_conform)

hexforge_operator_library(hexforge_ops_geometry
  geometry/fit.cpp
  geometry/least_squares_fits.cpp
  geometry/register.cpp
  geometry/selected_vertices.cpp
  geometry/smooth.cpp
  geometry/smoothing_roles.cpp
  geometry/transform.cpp
  geometry/vertex_moves.cpp
)
# core.smooth runs its passes with oneTBB (deterministic: the same bits for any thread count).
hexforge_require_tbb()
target_link_libraries(hexforge_ops_geometry PUBLIC hexforge_ops_common PRIVATE TBB::tbb)
# core.pad smooths its new layer with core.smooth's passes (one smoothing in the code base).
target_link_libraries(hexforge_ops_topology PUBLIC hexforge_ops_geometry)
hexforge_add_plugin(geometry geometry/plugin.cpp)
target_link_libraries(hexforge_plugin_geometry PRIVATE hexforge_ops_geometry)

hexforge_operator_library(hexforge_ops_groups
  groups/group_add.cpp
  groups/group_remove.cpp
  groups/group_rename.cpp
  groups/group_selection.cpp
  groups/register.cpp
)
hexforge_add_plugin(groups groups/plugin.cpp)
target_link_libraries(hexforge_plugin_groups PRIVATE hexforge_ops_groups)

hexforge_operator_library(hexforge_ops_targets
  targets/named_target.cpp
  targets/register.cpp
  targets/target_add.cpp
  targets/target_transform.cpp
)
hexforge_add_plugin(targets targets/plugin.cpp)
target_link_libraries(hexforge_plugin_targets PRIVATE hexforge_ops_targets)

hexforge_operator_library(hexforge_ops_project
  project/feature_operators.cpp
  project/guarded_moves.cpp
  project/hex_surface.cpp
  project/project.cpp
  project/target_cache.cpp
)
# Queries over the hex surface and the target: the SDK's spatial component (Embree).
target_link_libraries(hexforge_ops_project PUBLIC hexforge_ops_geometry hexforge_ops_targets Hexforge::spatial)
hexforge_add_plugin(project project/plugin.cpp)
target_link_libraries(hexforge_plugin_project PRIVATE hexforge_ops_project)

hexforge_operator_library(hexforge_ops_untangle
  untangle/foldover_energy.cpp
  untangle/lbfgs_memory.cpp
  untangle/register.cpp
  untangle/untangle.cpp
  untangle/untangle_region.cpp
  untangle/untangle_solver.cpp
)
# The solver is plain serial code over Eigen (the same bits for any thread count);
# boundary=target holds the boundary on a target (core-targets' state, spatial's BVH).
target_link_libraries(hexforge_ops_untangle PUBLIC hexforge_ops_common hexforge_ops_targets Hexforge::spatial)
hexforge_add_plugin(untangle untangle/plugin.cpp)
target_link_libraries(hexforge_plugin_untangle PRIVATE hexforge_ops_untangle)

# All families at once, for tests, fuzzers and benchmarks that link the operators.
hexforge_operator_library(hexforge_ops_core core/core_operators.cpp)
target_link_libraries(hexforge_ops_core PUBLIC hexforge_ops_refine hexforge_ops_topology hexforge_ops_conform
                                               hexforge_ops_geometry hexforge_ops_groups hexforge_ops_targets
                                               hexforge_ops_project hexforge_ops_untangle)
