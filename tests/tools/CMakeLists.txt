# Tests of the `ressort` command: they run the real executable.
add_executable(run_command_tests run_command_test.cpp contact_scenes_test.cpp
                                 stability_command_test.cpp extreme_suite_test.cpp
                                 sweep_command_test.cpp bodies_command_test.cpp)
target_link_libraries(run_command_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(run_command_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}"
  RESSORT_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/tests/meshes/scenes")
add_dependencies(run_command_tests ressort)
gtest_discover_tests(run_command_tests DISCOVERY_TIMEOUT 60)

# The stability study and the sweep over the extreme suite: label `long`, which the asan test
# preset excludes (CMakePresets.json) — 15-20 min each under the sanitizers, 40 s in release.
add_executable(extreme_study_tests extreme_studies_test.cpp)
target_link_libraries(extreme_study_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(extreme_study_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(extreme_study_tests ressort)
gtest_discover_tests(extreme_study_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long)

# The damped stable-step prediction against the stability study (three damped scenes within 5%,
# and every shipped and extreme scene) and a damped jelly at 0.9x and 1.1x of it: label `long`
# (about 1.5 min and 10 min in release).
add_executable(stability_prediction_tests damped_stability_test.cpp
                                          stability_prediction_scenes_test.cpp)
target_link_libraries(stability_prediction_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(stability_prediction_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(stability_prediction_tests ressort)
gtest_discover_tests(stability_prediction_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS long)

# `ressort info` on mesh and scene files, and `ressort run --export-frames`.
add_executable(info_command_tests info_command_test.cpp export_frames_test.cpp)
target_link_libraries(info_command_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(info_command_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}"
  RESSORT_MODELS_DIR="${PROJECT_SOURCE_DIR}/meshes/models"
  RESSORT_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes")
add_dependencies(info_command_tests ressort)
gtest_discover_tests(info_command_tests DISCOVERY_TIMEOUT 60)

# Outputs that survive a kill: every command killed with SIGKILL at 20 random moments (seeded,
# RESSORT_KILL_SEED), SIGINT/SIGTERM stopping after the current frame, write errors (a file
# size limit; a full 64 KiB tmpfs, skipped where it cannot be mounted).
add_executable(output_safety_tests output_safety_test.cpp)
target_link_libraries(output_safety_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(output_safety_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(output_safety_tests ressort)
gtest_discover_tests(output_safety_tests DISCOVERY_TIMEOUT 60)

# `ressort sweep --submit slurm` on a one-node Slurm it starts (slurmctld, slurmd, munged; skipped
# when not root or they are not installed). RESOURCE_LOCK: one such cluster at a time.
add_executable(slurm_tests slurm_test.cpp)
target_link_libraries(slurm_tests PRIVATE GTest::gtest_main ressort_warnings)
target_compile_definitions(slurm_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(slurm_tests ressort)
gtest_discover_tests(slurm_tests DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK slurm TIMEOUT 300)
