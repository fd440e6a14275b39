# Tests of the `ressort` command: they run the real executable.
add_executable(run_command_tests run_command_test.cpp contact_scenes_test.cpp
                                 stability_command_test.cpp extreme_suite_test.cpp)
target_link_libraries(run_command_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(run_command_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(run_command_tests ressort)
gtest_discover_tests(run_command_tests DISCOVERY_TIMEOUT 60)
