# Tests of the `ressort` command: they run the real executable.

# One test executable of the command: RESSORT_CLI and RESSORT_SCENES_DIR defined (plus
# DEFINITIONS), built after ressort, its tests discovered with PROPERTIES (HEAVY: the tests
# labelled `heavy`, tests/CMakeLists.txt).
function(ressort_command_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEFINITIONS;PROPERTIES;HEAVY" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ressort_warnings)
  target_compile_definitions(${name} PRIVATE
    RESSORT_CLI="$<TARGET_FILE:ressort>"
    RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}"
    ${T_DEFINITIONS})
  add_dependencies(${name} ressort)
  ressort_discover_tests(${name} PROPERTIES ${T_PROPERTIES} HEAVY ${T_HEAVY})
endfunction()

ressort_command_test(run_command_tests
  SOURCES run_command_test.cpp contact_scenes_test.cpp stability_command_test.cpp
          extreme_suite_test.cpp sweep_command_test.cpp bodies_command_test.cpp
          resume_command_test.cpp
  DEFINITIONS RESSORT_TEST_SCENES_DIR="${PROJECT_SOURCE_DIR}/tests/meshes/scenes"
  HEAVY RunCommand.InfoListsEveryBodyAfterTheTotals RunCommand.EveryShippedSceneRuns
        RunCommand.ExtremeSuiteEndsStableOrDiagnosedWithEveryIntegrator
        RunCommand.EveryContactSceneRunsWithEveryIntegratorWithoutNaN
        RunCommand.SweepResultsDoNotDependOnTheThreadCountOrOnSharding
        RunCommand.StabilityAndSweepStepTheWorldOfBothBodies
        RunCommand.ABlockDroppedOnAClothRunsToTheEnd RunCommand.ExportFramesJoinsTheMeshBodiesSurfaces
        RunCommand.StabilityOfAChainAndAClothGridAtRestMatchesTheory RunCommand.SetReachesABodysKeys
        ResumeCommand.BodiesInContactKilledBetweenCheckpointsResumeToTheSameBytes)

# The stability study and the sweep over the extreme suite: label `long`, which the asan test
# preset excludes (CMakePresets.json) — 15-20 min each under the sanitizers, 40 s in release.
ressort_command_test(extreme_study_tests SOURCES extreme_studies_test.cpp
  PROPERTIES LABELS long)

# The damped stable-step prediction against the stability study (three damped scenes within 5%,
# and every shipped and extreme scene) and a damped jelly at 0.9x and 1.1x of it: label `long`
# (about 1.5 min and 10 min in release).
ressort_command_test(stability_prediction_tests
  SOURCES damped_stability_test.cpp stability_prediction_scenes_test.cpp
  PROPERTIES LABELS long)

# `ressort info` on mesh and scene files, and `ressort run --export-frames`.
ressort_command_test(info_command_tests SOURCES info_command_test.cpp export_frames_test.cpp
  DEFINITIONS RESSORT_MODELS_DIR="${PROJECT_SOURCE_DIR}/meshes/models"
              RESSORT_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
  HEAVY ExportFrames.PlyAndGlbFormats ExportFrames.JellyDropWritesOneObjPerFrame
        InfoCommand.SceneWithAMeshReportsTheMeshKinds)

# Outputs that survive a kill: every command killed with SIGKILL at 20 random moments (seeded,
# RESSORT_KILL_SEED), SIGINT/SIGTERM stopping after the current frame, write errors (a file
# size limit; a full 64 KiB tmpfs, skipped where it cannot be mounted).
ressort_command_test(output_safety_tests SOURCES output_safety_test.cpp
  HEAVY OutputSafety.FrameExportKilledAtRandomMomentsLeavesOneCompleteSet)

# `ressort sweep --submit slurm` on a one-node Slurm it starts (slurmctld, slurmd, munged; skipped
# when not root or they are not installed). RESOURCE_LOCK: one such cluster at a time.
ressort_command_test(slurm_tests SOURCES slurm_test.cpp
  PROPERTIES RESOURCE_LOCK slurm TIMEOUT 300)
