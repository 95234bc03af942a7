# libFuzzer targets; configured with HEXFORGE_SANITIZE=ON so the libraries they link are
# instrumented by ASan/UBSan as well.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "Fuzzers need clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} found, skipping them")
  return()
endif()

set(HEXFORGE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# libFuzzer is guided by coverage, and ASan/UBSan instrumentation gives none: without this the
# parser is opaque to it (measured: 40 coverage points, all in the harness, against ~700).
# The sanitizer runtime that HEXFORGE_SANITIZE links into every program provides the hooks
# this adds, so the other executables that link hexforge_storage still link.
if(HEXFORGE_SANITIZE)
  target_compile_options(hexforge_storage PRIVATE -fsanitize=fuzzer-no-link)
else()
  message(WARNING "Configure fuzz builds with HEXFORGE_SANITIZE=ON: otherwise the libraries "
                  "are neither sanitized nor coverage-instrumented and the fuzzers run blind")
endif()

# A libFuzzer target linking the given libraries.
function(hexforge_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${HEXFORGE_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${HEXFORGE_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

hexforge_add_fuzzer(medit_fuzzer hexforge_storage)

# Replays the seed corpus once (no fuzzing), so a fuzz build's ctest catches regressions.
# Run the fuzzer itself by hand, e.g.
#   medit_fuzzer -dict=tests/fuzz/medit.dict -max_total_time=60 NEWDIR tests/fuzz/corpus/medit
add_test(NAME medit_fuzzer_corpus
         COMMAND medit_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/medit)

# The Gmsh reader (text and binary), e.g.
#   gmsh_fuzzer -dict=tests/fuzz/gmsh.dict -max_total_time=60 NEWDIR tests/fuzz/corpus/gmsh
hexforge_add_fuzzer(gmsh_fuzzer hexforge_storage)
add_test(NAME gmsh_fuzzer_corpus
         COMMAND gmsh_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gmsh)

# The Abaqus reader, e.g.
#   abaqus_fuzzer -dict=tests/fuzz/abaqus.dict -max_total_time=60 NEWDIR tests/fuzz/corpus/abaqus
hexforge_add_fuzzer(abaqus_fuzzer hexforge_storage)
add_test(NAME abaqus_fuzzer_corpus
         COMMAND abaqus_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/abaqus)

# The project BLOB decoders (delta, id list, mesh and DAG checkpoints), e.g.
#   delta_fuzzer -max_total_time=60 NEWDIR tests/fuzz/corpus/delta
hexforge_add_fuzzer(delta_fuzzer hexforge_storage)
add_test(NAME delta_fuzzer_corpus
         COMMAND delta_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/delta)

# The journal parser, with the core operators' declarations, e.g.
#   journal_fuzzer -max_total_time=60 NEWDIR tests/fuzz/corpus/journal
hexforge_add_fuzzer(journal_fuzzer hexforge_kernel hexforge_ops_core)
if(HEXFORGE_SANITIZE)
  target_compile_options(hexforge_kernel PRIVATE -fsanitize=fuzzer-no-link)  # coverage, see above
endif()
add_test(NAME journal_fuzzer_corpus
         COMMAND journal_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/journal)

# The VTK legacy, VTU and OpenVolumeMesh readers, each with a write/read round trip, e.g.
#   vtu_fuzzer -max_total_time=60 NEWDIR tests/fuzz/corpus/vtu
foreach(format vtk vtu ovm)
  hexforge_add_fuzzer(${format}_fuzzer hexforge_storage)
  add_test(NAME ${format}_fuzzer_corpus
           COMMAND ${format}_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${format})
endforeach()

# The target surface reader (OBJ, OFF, STL, PLY; the first byte picks the format), e.g.
#   target_fuzzer -max_total_time=60 NEWDIR tests/fuzz/corpus/target
hexforge_add_fuzzer(target_fuzzer hexforge_storage)
add_test(NAME target_fuzzer_corpus
         COMMAND target_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/target)
