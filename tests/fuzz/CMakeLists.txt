# libFuzzer targets (issue 17), built by the `fuzz` preset only (clang 14, RESSORT_FUZZ=ON): the
# whole build has -fsanitize=fuzzer-no-link,address,undefined, the targets link libFuzzer's main.
# Seeds in corpus/<target>/; `ctest -L fuzz` runs each target for RESSORT_FUZZ_SECONDS on its
# corpus (CI), and by hand:
#   LSAN_OPTIONS=suppressions=tests/fuzz/lsan.supp nice -n 19 build-fuzz/bin/scene_fuzz -max_total_time=1800 NEW_DIR tests/fuzz/corpus/scene_fuzz
set(RESSORT_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")

set(ressort_shared_meshes ${PROJECT_SOURCE_DIR}/../shared/meshes)

function(ressort_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} ressort_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # Inputs found in this run go to a scratch directory; the corpus in the tree is only read.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/${name}_found)
  set(seeds "")
  if(name STREQUAL "mesh_import_fuzz")
    set(seeds "'${CMAKE_CURRENT_SOURCE_DIR}/shared_seeds.sh' '${ressort_shared_meshes}' '${scratch}' &&")
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                   LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp
                   sh -c "mkdir -p '${scratch}' && ${seeds} exec '$<TARGET_FILE:${name}>' -max_total_time=${RESSORT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 '${scratch}' '${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}'")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                       TIMEOUT 600 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

ressort_fuzz_target(scene_fuzz ressort::scene)
ressort_fuzz_target(mesh_import_fuzz ressort::meshes)
ressort_fuzz_target(tet_reader_fuzz ressort::meshes)
