add_executable(storage_tests
  atomic_write_test.cpp
  blob_codec_test.cpp
  file_error_test.cpp
  medit_broken_test.cpp
  medit_models_test.cpp
  medit_roundtrip_test.cpp
  medit_syntax_test.cpp
  model_statistics_test.cpp
  parameters_json_test.cpp
  project_bad_files_test.cpp
  project_crash_test.cpp
  project_migration_test.cpp
  project_persistence_test.cpp
  project_save_as_test.cpp
  project_verify_test.cpp
  project_filesystem_test.cpp
  target_broken_test.cpp
  target_formats_test.cpp
  vtk_meshio_test.cpp
  vtk_writer_test.cpp
)
# SQLite directly too: the project tests damage and inspect files the way another
# program would. (Imported targets are per directory: storage/ found it already.)
find_package(SQLite3 REQUIRED)
# storage/src too: tests reseal a tampered file's checksum chain (schema::writeDigestChain).
target_include_directories(storage_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support ${CMAKE_SOURCE_DIR}/storage/src)
target_link_libraries(storage_tests PRIVATE hexforge_storage SQLite::SQLite3 GTest::gtest_main)
target_compile_definitions(storage_tests PRIVATE
  HEXFORGE_MODELS_DIR="${HEXFORGE_TEST_MODELS}"
  HEXFORGE_BROKEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/broken"
  HEXFORGE_PROJECTS_DIR="${CMAKE_SOURCE_DIR}/tests/data/projects"
  HEXFORGE_MESHIO_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_meshio.py"
)
gtest_discover_tests(storage_tests DISCOVERY_MODE PRE_TEST)
