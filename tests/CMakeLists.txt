# One folder per layer. The HexBox paper's models (MIT) are in tests/data/hexbox-models,
# so every test runs on a plain clone; a missing model is a failure, not a skip.
set(HEXFORGE_TEST_MODELS "${CMAKE_SOURCE_DIR}/tests/data/hexbox-models" CACHE PATH
    "Folder with the HexBox paper's .mesh models and TABLE1.md")

add_subdirectory(kernel)
add_subdirectory(storage)
add_subdirectory(cli)
add_subdirectory(plugins)
add_subdirectory(operators)
add_subdirectory(spatial)
if(HEXFORGE_BUILD_GUI)
  add_subdirectory(gui)
endif()
