# The catalogue of bad inputs (issue 17): every file of files/ and the large inputs the test
# writes at run time, through the real `ressort` command, each with its exit code and message
# (catalogue.txt). None may crash or hang; the suite runs under the asan preset too.
add_executable(bad_inputs_tests bad_inputs_test.cpp)
target_link_libraries(bad_inputs_tests PRIVATE GTest::gtest_main ressort_warnings)
target_include_directories(bad_inputs_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/tools)
target_compile_definitions(bad_inputs_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}"
  RESSORT_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bad_inputs_tests ressort)
gtest_discover_tests(bad_inputs_tests DISCOVERY_TIMEOUT 60)
