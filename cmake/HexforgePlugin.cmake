# hexforge_add_plugin(NAME source... [OUTPUT_DIRECTORY dir] [NO_INSTALL])
#
# Builds a Hexforge plugin module: target `hexforge_plugin_<NAME>`, file
# `hexforge-plugin-<NAME>.so` (the only file name the plugin host considers), linked to
# Hexforge::kernel, placed in ${CMAKE_BINARY_DIR}/lib/hexforge/plugins so an executable
# in ${CMAKE_BINARY_DIR}/bin finds it through its `../lib/hexforge/plugins` search path,
# and installed to ${HEXFORGE_PLUGIN_INSTALL_DIR} (lib/hexforge/plugins).
#
# The same file serves the Hexforge tree itself (operators/) and out-of-tree plugins,
# which get it through find_package(Hexforge). OUTPUT_DIRECTORY and NO_INSTALL exist
# for test fixtures, which must not land where the real program would load them.
#
# Symbols are hidden by default: the host looks up exactly one symbol
# (hexforge_plugin_entry, exported by HEXFORGE_PLUGIN), and with RTLD_LOCAL nothing
# else of a plugin should be able to interpose on another plugin or on the kernel.

include_guard(GLOBAL)
include(GNUInstallDirs)

# Relative to the install prefix. HexforgeConfig.cmake sets it to the directory the
# installed Hexforge searches, so a plugin installed into the same prefix is found.
if(NOT DEFINED HEXFORGE_PLUGIN_INSTALL_DIR)
  set(HEXFORGE_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/hexforge/plugins")
endif()

function(hexforge_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_INSTALL" "OUTPUT_DIRECTORY" "")
  if(NOT name MATCHES "^[A-Za-z0-9_-]+$")
    message(FATAL_ERROR "hexforge_add_plugin: plugin name '${name}' may only hold letters, digits, '-' and '_'")
  endif()
  set(sources ${arg_UNPARSED_ARGUMENTS})
  if(NOT sources)
    message(FATAL_ERROR "hexforge_add_plugin(${name}): no sources given")
  endif()
  if(NOT TARGET Hexforge::kernel)
    message(FATAL_ERROR "hexforge_add_plugin(${name}): target Hexforge::kernel is not defined; "
                        "call find_package(Hexforge REQUIRED) first")
  endif()
  set(output_dir "${CMAKE_BINARY_DIR}/lib/hexforge/plugins")
  if(arg_OUTPUT_DIRECTORY)
    set(output_dir "${arg_OUTPUT_DIRECTORY}")
  endif()

  set(target "hexforge_plugin_${name}")
  add_library(${target} MODULE ${sources})
  target_link_libraries(${target} PRIVATE Hexforge::kernel)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "hexforge-plugin-${name}"
    LIBRARY_OUTPUT_DIRECTORY "${output_dir}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    # Installed next to lib/ (lib/hexforge/plugins -> lib): finds the kernel of its prefix.
    INSTALL_RPATH "$ORIGIN/../..")
  if(NOT arg_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${HEXFORGE_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
