# File formats at the file level (MEDIT, VTK, Gmsh, Abaqus, Exodus II, OpenVolumeMesh) plus
# the atomic writer every export goes through, the glue that turns files into kernel meshes
# (mesh_files.cpp), project files (SQLite; project*.cpp, blob_codec.cpp,
# parameters_json.cpp), and target surfaces (OpenMesh; target_*.cpp).
find_package(SQLite3 QUIET)
if(NOT TARGET SQLite::SQLite3)
  message(FATAL_ERROR "Hexforge needs SQLite 3 for project files: install the Debian package 'libsqlite3-dev' "
                      "(apt-get install libsqlite3-dev), or run tools/setup.")
endif()
find_package(ZLIB QUIET)
if(NOT TARGET ZLIB::ZLIB)
  message(FATAL_ERROR "Hexforge needs zlib for compressed .vtu arrays: install the Debian package 'zlib1g-dev', "
                      "or run tools/setup.")
endif()
find_package(OpenSSL QUIET COMPONENTS Crypto)
if(NOT TARGET OpenSSL::Crypto)
  message(FATAL_ERROR "Hexforge needs OpenSSL's libcrypto for the projects' event checksums: install the Debian "
                      "package 'libssl-dev', or run tools/setup.")
endif()
# Target surfaces (OBJ, OFF, STL, PLY) are read through OpenMesh's readers.
find_package(OpenMesh QUIET)
if(NOT TARGET OpenMeshCore)
  message(FATAL_ERROR "Hexforge needs OpenMesh to read target surfaces: install the Debian package "
                      "'libopenmesh-dev' (apt-get install libopenmesh-dev), or run tools/setup.")
endif()
hexforge_require_json()
# Exodus II through Debian's libexodusii (no CMake config or pkg-config file ships with it).
find_path(EXODUSII_INCLUDE_DIR exodusII.h)
find_library(EXODUSII_LIBRARY NAMES exoIIv2c exodus)
if(NOT EXODUSII_INCLUDE_DIR OR NOT EXODUSII_LIBRARY)
  message(FATAL_ERROR "Hexforge needs libexodusii for Exodus II meshes: install the Debian package "
                      "'libexodusii-dev' (apt-get install libexodusii-dev), or run tools/setup.")
endif()

add_library(hexforge_storage STATIC
  src/abaqus_reader.cpp
  src/abaqus_writer.cpp
  src/atomic_write.cpp
  src/blob_codec.cpp
  src/blobs.cpp
  src/creatable_path.cpp
  src/event_digest.cpp
  src/exodus_reader.cpp
  src/exodus_writer.cpp
  src/file_error.cpp
  src/format_medit.cpp
  src/format_vtk.cpp
  src/gmsh_reader.cpp
  src/gmsh_writer.cpp
  src/hex_face_lookup.cpp
  src/written_groups.cpp
  src/medit_compare.cpp
  src/medit_reader.cpp
  src/medit_writer.cpp
  src/mesh_files.cpp
  src/mesh_formats.cpp
  src/ovm_reader.cpp
  src/ovm_writer.cpp
  src/parameters_json.cpp
  src/project.cpp
  src/project_load.cpp
  src/project_open.cpp
  src/project_schema.cpp
  src/project_verify.cpp
  src/project_write.cpp
  src/protected_files.cpp
  src/publish_file.cpp
  src/soup_groups.cpp
  src/sqlite_db.cpp
  src/stored_events.cpp
  src/text_cursor.cpp
  src/vtk_groups.cpp
  src/vtk_reader.cpp
  src/target_ply_check.cpp
  src/target_reader.cpp
  src/target_report.cpp
  src/target_stl_binary.cpp
  src/target_text_checks.cpp
  src/vtk_writer.cpp
  src/vtu_reader.cpp
  src/whole_file.cpp
  src/writer_lock.cpp
)
target_include_directories(hexforge_storage
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${EXODUSII_INCLUDE_DIR}
)
target_compile_features(hexforge_storage PUBLIC cxx_std_20)
target_link_libraries(hexforge_storage
  PUBLIC hexforge_kernel
  PRIVATE SQLite::SQLite3 OpenSSL::Crypto nlohmann_json::nlohmann_json ZLIB::ZLIB ${EXODUSII_LIBRARY} ${CMAKE_DL_LIBS}
          OpenMeshCore
)
# Recorded in each project's meta table (app_version).
target_compile_definitions(hexforge_storage PRIVATE HEXFORGE_VERSION="${Hexforge_VERSION}")
