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
  conjugate_gradient_test.cpp
)
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(engine_tests PRIVATE ressort::engine GTest::gtest_main ressort_warnings)
target_compile_definitions(engine_tests PRIVATE
  RESSORT_GOLDEN_HASHES="${CMAKE_CURRENT_SOURCE_DIR}/golden_hashes.txt")
ressort_discover_tests(engine_tests HEAVY DampedStableStep.MatchesTheExactSpectralRadiusOnAMassRatioChain
                                    GoldenHashes.*)

# The portable build against a CPU-tuned one (engine/README.md §11): the engine's sources
# compiled again for this machine's CPU (-march=native: AVX2 and FMA, or AVX-512, where Eigen works in
# packets of 4 instead of 2) and the golden hashes checked against the same table. On in the
# release preset (RESSORT_TUNED_CHECK); its test is labelled heavy like the portable one.
option(RESSORT_TUNED_CHECK "Also build the engine for this CPU and check its golden hashes" OFF)
if(RESSORT_TUNED_CHECK)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # the engine's imported targets, in this directory
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  get_target_property(_sources ressort_engine SOURCES)
  get_target_property(_dir ressort_engine SOURCE_DIR)
  list(TRANSFORM _sources PREPEND ${_dir}/)
  add_library(ressort_engine_tuned STATIC ${_sources})
  foreach(_property COMPILE_OPTIONS COMPILE_DEFINITIONS INCLUDE_DIRECTORIES LINK_LIBRARIES)
    get_target_property(_value ressort_engine ${_property})
    set_target_properties(ressort_engine_tuned PROPERTIES ${_property} "${_value}")
  endforeach()
  # On a CPU with AVX-512, GCC 12 flags its own intrinsics (the self-initialized __Y of
  # _mm256_undefined_pd in avxintrin.h) inlined into Eigen's AVX-512 reductions as "may be used
  # uninitialized": a false positive inside the compiler's header, not in this code.
  set(_tuned -march=native -Wno-maybe-uninitialized)
  target_compile_options(ressort_engine_tuned PRIVATE ${_tuned})
  target_include_directories(ressort_engine_tuned PUBLIC ${PROJECT_SOURCE_DIR}/engine/include)
  target_link_libraries(ressort_engine_tuned INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)
  add_executable(golden_hashes_tuned_tests golden_hashes_test.cpp)
  target_compile_options(golden_hashes_tuned_tests PRIVATE ${_tuned})
  target_include_directories(golden_hashes_tuned_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(golden_hashes_tuned_tests PRIVATE ressort_engine_tuned GTest::gtest_main
                        ressort_warnings)
  target_compile_definitions(golden_hashes_tuned_tests PRIVATE RESSORT_TUNED_BUILD
    RESSORT_GOLDEN_HASHES="${CMAKE_CURRENT_SOURCE_DIR}/golden_hashes.txt")
  gtest_discover_tests(golden_hashes_tuned_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX tuned.
                       PROPERTIES LABELS heavy)
endif()
