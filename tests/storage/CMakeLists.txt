add_executable(storage_tests
  atomic_write_test.cpp
  blob_codec_test.cpp
  abaqus_reader_test.cpp
  abaqus_roundtrip_test.cpp
  exodus_test.cpp
  file_error_test.cpp
  gmsh_reader_test.cpp
  gmsh_roundtrip_test.cpp
  gmsh_tools_test.cpp
  medit_broken_test.cpp
  medit_groups_test.cpp
  medit_models_test.cpp
  medit_roundtrip_test.cpp
  medit_syntax_test.cpp
  ovm_test.cpp
  model_statistics_test.cpp
  parameters_json_test.cpp
  project_bad_files_test.cpp
  project_crash_test.cpp
  project_migration_test.cpp
  project_targets_test.cpp
  project_persistence_test.cpp
  project_save_as_test.cpp
  project_verify_test.cpp
  project_filesystem_test.cpp
  target_broken_test.cpp
  target_formats_test.cpp
  vtk_meshio_test.cpp
  vtk_reader_test.cpp
  vtk_writer_test.cpp
)
# SQLite directly too: the project tests damage and inspect files the way another
# program would. (Imported targets are per directory: storage/ found it already.)
find_package(SQLite3 REQUIRED)
# storage/src too: tests reseal a tampered file's checksum chain (schema::writeDigestChain).
target_include_directories(storage_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support ${CMAKE_SOURCE_DIR}/storage/src)
target_link_libraries(storage_tests PRIVATE hexforge_storage SQLite::SQLite3 GTest::gtest_main)
# The Exodus tests make damaged files with the library itself (storage/ found it).
target_include_directories(storage_tests PRIVATE ${EXODUSII_INCLUDE_DIR})
target_link_libraries(storage_tests PRIVATE ${EXODUSII_LIBRARY})
target_compile_definitions(storage_tests PRIVATE
  HEXFORGE_MODELS_DIR="${HEXFORGE_TEST_MODELS}"
  HEXFORGE_BROKEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/broken"
  HEXFORGE_PROJECTS_DIR="${CMAKE_SOURCE_DIR}/tests/data/projects"
  HEXFORGE_MESHIO_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_meshio.py"
  HEXFORGE_MESHIO_GROUPS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/check_meshio_groups.py"
  HEXFORGE_MESHIO_REWRITE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/rewrite_with_meshio.py"
  HEXFORGE_MESHIO_SETS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/check_meshio_sets.py"
)
gtest_discover_tests(storage_tests DISCOVERY_MODE PRE_TEST)
