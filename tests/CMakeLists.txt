# One folder per layer. Shared data: the HexBox paper's models live outside the repo in
# ../shared; tests that need them skip (visibly) when that folder is absent.
set(HEXFORGE_SHARED_MODELS "${CMAKE_SOURCE_DIR}/../shared/data/hexbox-models" CACHE PATH
    "Folder with the HexBox paper's .mesh models and TABLE1.md")

add_subdirectory(kernel)
add_subdirectory(storage)
add_subdirectory(cli)
add_subdirectory(plugins)
add_subdirectory(operators)
if(HEXFORGE_BUILD_GUI)
  add_subdirectory(gui)
endif()
