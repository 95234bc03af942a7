# The installable SDK: the kernel library and its public headers, the exported target
# Hexforge::kernel, spatial/ (Hexforge::spatial: a static library, so its Embree and TBB
# come along as link dependencies that HexforgeConfig.cmake finds), HexforgeConfig.cmake (which also brings hexforge_add_plugin()) and the
# hexforge executable. Out-of-tree plugins build against this with find_package(Hexforge).
#
# Layout under the prefix:
#   bin/hexforge
#   <libdir>/libhexforge_kernel.so
#   <libdir>/libhexforge_spatial.a
#   <libdir>/hexforge/plugins/hexforge-plugin-*.so   (HEXFORGE_PLUGIN_INSTALL_DIR)
#   <libdir>/cmake/Hexforge/{HexforgeConfig,HexforgeConfigVersion,HexforgeTargets,HexforgePlugin}.cmake
#   include/hexforge/kernel/*.hpp, include/hexforge/spatial/*.hpp

include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(HEXFORGE_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Hexforge")

# A plugin is refused unless its SDK version equals the host's, and the package version
# is what find_package() matches: the two must be one number.
file(STRINGS "${PROJECT_SOURCE_DIR}/kernel/include/hexforge/kernel/plugin.hpp" hexforge_sdk_line
     REGEX "^#define HEXFORGE_SDK_VERSION ")
string(REGEX REPLACE "^#define HEXFORGE_SDK_VERSION \"([^\"]*)\".*" "\\1" hexforge_sdk_version "${hexforge_sdk_line}")
if(NOT hexforge_sdk_version STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "HEXFORGE_SDK_VERSION in kernel/include/hexforge/kernel/plugin.hpp is "
                      "'${hexforge_sdk_version}' but the project version is '${PROJECT_VERSION}'; make them equal")
endif()

# The consumer's name for the kernel is Hexforge::kernel, in the tree (alias) and installed.
set_target_properties(hexforge_kernel PROPERTIES EXPORT_NAME kernel)
install(TARGETS hexforge_kernel EXPORT HexforgeTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# The include directory of the installed target is the kernel's $<INSTALL_INTERFACE:include>.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/kernel/include/hexforge/kernel"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/hexforge"
  FILES_MATCHING PATTERN "*.hpp")
set_target_properties(hexforge_spatial PROPERTIES EXPORT_NAME spatial)
install(TARGETS hexforge_spatial EXPORT HexforgeTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/spatial/include/hexforge/spatial"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/hexforge"
  FILES_MATCHING PATTERN "*.hpp")
# Present even when no plugin is installed, so HEXFORGE_PLUGIN_DIR always names a directory.
install(DIRECTORY DESTINATION "${HEXFORGE_PLUGIN_INSTALL_DIR}")

install(EXPORT HexforgeTargets
  NAMESPACE Hexforge::
  FILE HexforgeTargets.cmake
  DESTINATION "${HEXFORGE_CMAKE_INSTALL_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/HexforgeConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/HexforgeConfig.cmake"
  INSTALL_DESTINATION "${HEXFORGE_CMAKE_INSTALL_DIR}"
  PATH_VARS HEXFORGE_PLUGIN_INSTALL_DIR CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a minor release may change the SDK, so only the same major.minor is compatible.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/HexforgeConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/HexforgeConfig.cmake"
  "${PROJECT_BINARY_DIR}/HexforgeConfigVersion.cmake"
  "${PROJECT_SOURCE_DIR}/cmake/HexforgePlugin.cmake"
  DESTINATION "${HEXFORGE_CMAKE_INSTALL_DIR}")

if(TARGET hexforge)
  # bin/ -> <libdir>: the installed executable finds the kernel of its own prefix.
  set_target_properties(hexforge PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS hexforge RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
