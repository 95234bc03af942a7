# libhexforge_plugins: the plugin host (search paths, dlopen, handshake, error isolation).
# Static: only executables (cli/, gui/) host plugins, and a static host means one fewer
# library to find at run time. Plugins themselves link only the kernel.
add_library(hexforge_plugins STATIC
  src/host.cpp
  src/search_path.cpp
  src/shared_module.cpp
)
add_library(Hexforge::plugins ALIAS hexforge_plugins)
target_include_directories(hexforge_plugins
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(hexforge_plugins PUBLIC cxx_std_20)
target_link_libraries(hexforge_plugins PUBLIC hexforge_kernel PRIVATE ${CMAKE_DL_LIBS})

# The install prefix's plugin directory, compiled in. An installed tree moved elsewhere
# (cmake --install --prefix, a relocated package) still finds its plugins through the
# executable-relative entries, which come first.
cmake_path(ABSOLUTE_PATH HEXFORGE_PLUGIN_INSTALL_DIR BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}"
           OUTPUT_VARIABLE hexforge_installed_plugin_dir)
target_compile_definitions(hexforge_plugins PRIVATE
  HEXFORGE_INSTALLED_PLUGIN_DIR="${hexforge_installed_plugin_dir}"
  HEXFORGE_PLUGIN_INSTALL_DIR="${HEXFORGE_PLUGIN_INSTALL_DIR}")
