# Tests of ressort::compare (the Bullet adapter, references, metrics, report) and of the
# `ressort compare` command, which they run as a real executable.
add_executable(compare_tests
  bullet_mapping_test.cpp
  bullet_agreement_test.cpp
  classic_calibration_test.cpp
  reference_test.cpp
  compare_command_test.cpp
  convergence_test.cpp
  body_contact_test.cpp
  bullet_bodies_test.cpp
)
# body_contact_test.cpp builds its bodies with the engine tests' fixtures (world_fixtures.hpp).
target_include_directories(compare_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(compare_tests PRIVATE ressort::compare ressort::scene GTest::gtest_main
                      ressort_warnings)
target_compile_definitions(compare_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(compare_tests ressort)
ressort_discover_tests(compare_tests PROPERTIES TIMEOUT 900
  HEAVY BulletAgreement.HangingClothScene BulletAgreement.HangingClothInCode
        BulletBodies.ASelfCollidingClothFoldsOverARodWithoutCrossingItself
        CompareCommand.EveryShippedSceneInEveryBulletMode)

# A cloth folding onto itself, checked by the exact intersection count every 10 ms, and the
# colliding scenes through `ressort compare` in both engines, the sweep's reference of a contact
# scene: minutes in release, many more under the sanitizers, so labelled `long` (the asan test
# preset leaves those out; the collision code runs there through body_contact_test.cpp).
add_executable(compare_long_tests cloth_fold_test.cpp colliding_scenes_test.cpp
                                  sweep_reference_test.cpp)
target_include_directories(compare_long_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(compare_long_tests PRIVATE ressort::compare GTest::gtest_main ressort_warnings)
target_compile_definitions(compare_long_tests PRIVATE
  RESSORT_CLI="$<TARGET_FILE:ressort>"
  RESSORT_SCENES_DIR="${RESSORT_SCENES_DIR}")
add_dependencies(compare_long_tests ressort)
ressort_discover_tests(compare_long_tests PROPERTIES LABELS long TIMEOUT 900)

# The Ressort soft-body solver plugin inside Bullet (ressort::bullet, compare/README.md §16), and
# the README's example program built and run as a test.
add_executable(bullet_plugin_tests bullet_plugin_test.cpp)
target_link_libraries(bullet_plugin_tests PRIVATE ressort::bullet GTest::gtest_main
                      ressort_warnings)
ressort_discover_tests(bullet_plugin_tests PROPERTIES TIMEOUT 600
  HEAVY BulletPlugin.BoxRestsOnATrampolineWithRessortsSag BulletPlugin.SphereRollsAcrossADrapedCloth)
# The example of README.md ("Ressort inside Bullet"), built and run; bullet_plugin_tests checks
# that the README shows this file verbatim.
add_executable(bullet_plugin_example ${PROJECT_SOURCE_DIR}/compare/examples/trampoline.cpp)
target_link_libraries(bullet_plugin_example PRIVATE ressort::bullet ressort_warnings)
add_test(NAME BulletPlugin.example COMMAND bullet_plugin_example)
target_compile_definitions(bullet_plugin_tests PRIVATE
  RESSORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
