# ressort-playground's headless mode: the screenshot of the hanging cloth against the particles'
# projections written in the sidecar. The test runs the real executable (as a user would) and
# reads the PNG back with libpng.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLAYGROUND_TEST_PNG REQUIRED IMPORTED_TARGET libpng)
add_executable(playground_tests playground_test.cpp)
target_link_libraries(playground_tests PRIVATE GTest::gtest_main PkgConfig::PLAYGROUND_TEST_PNG
                      ressort_warnings)
target_compile_definitions(playground_tests PRIVATE
  RESSORT_PLAYGROUND="$<TARGET_FILE:ressort-playground>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(playground_tests ressort-playground)
# Under the asan preset the playground runs instrumented; lsan.supp names Mesa's libraries only
# (a safety net: Debian 12's Mesa reports nothing), so a leak of ours is still reported. About 5 s
# under ASan.
gtest_discover_tests(playground_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS playground TIMEOUT 120
             ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
