add_executable(engine_tests
  forces_test.cpp
  integrator_names_test.cpp
  free_fall_test.cpp
  oscillator_test.cpp
  stability_test.cpp
  damped_stable_step_test.cpp
  damped_oscillator_test.cpp
  kepler_test.cpp
  hanging_chain_test.cpp
  guard_test.cpp
  determinism_test.cpp
  buffers_test.cpp
  friction_test.cpp
  proximity_test.cpp
  contact_bodies_test.cpp
  implicit_linearization_test.cpp
  implicit_solvers_test.cpp
  fast_mass_spring_test.cpp
  golden_hashes_test.cpp
  force_evaluations_test.cpp
  wind_flag_test.cpp
  grab_cloth_test.cpp
  world_handles_test.cpp
  world_frame_test.cpp
  world_runtime_test.cpp
  world_inputs_test.cpp
  world_policy_test.cpp
  world_surface_test.cpp
  body_collision_test.cpp
  world_checkpoint_test.cpp
)
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE ressort::engine GTest::gtest_main ressort_warnings)
target_compile_definitions(engine_tests PRIVATE
  RESSORT_GOLDEN_HASHES="${CMAKE_CURRENT_SOURCE_DIR}/golden_hashes.txt")
ressort_discover_tests(engine_tests HEAVY DampedStableStep.MatchesTheExactSpectralRadiusOnAMassRatioChain
                                    GoldenHashes.*)
