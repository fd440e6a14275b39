# The fuzz preset builds the libFuzzer targets alone (tests/fuzz/, clang with -fsanitize=fuzzer).
if(RESSORT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

# gtest_discover_tests for `target`, with PROPERTIES on every test; the tests named in HEAVY
# (Suite.Name) get the label `heavy` besides: minutes of physics under the sanitizers (15-40x
# slower there), which the asan test preset leaves to the release suite (CMakePresets.json,
# README.md "Development"). The sanitizers still see the same code through the shorter tests.
function(ressort_discover_tests target)
  cmake_parse_arguments(T "" "" "HEAVY;PROPERTIES" ${ARGN})
  set(args DISCOVERY_TIMEOUT 60)
  if(T_PROPERTIES)
    list(APPEND args PROPERTIES ${T_PROPERTIES})
  endif()
  if(NOT T_HEAVY)
    gtest_discover_tests(${target} ${args})
    return()
  endif()
  list(JOIN T_HEAVY ":" heavy)
  gtest_discover_tests(${target} ${args} TEST_FILTER "-${heavy}")
  if(NOT T_PROPERTIES)
    list(APPEND args PROPERTIES)
  endif()
  gtest_discover_tests(${target} ${args} LABELS heavy TEST_FILTER "${heavy}")
endfunction()

# Shared scenes and meshes for tests: the scene suite of the repo, and the reference meshes of
# ../shared when present (tests skip with a message when they are absent).
set(RESSORT_SCENES_DIR ${PROJECT_SOURCE_DIR}/compare/scenes)

# A folder's tests are added only when the libraries they test are built (RESSORT_BUILD_*).
add_subdirectory(engine)
if(RESSORT_BUILD_MESHES)
  add_subdirectory(meshes)  # the scene tests in it need RESSORT_BUILD_SCENE as well
endif()
if(RESSORT_BUILD_TOOLS)
  add_subdirectory(tools)
  add_subdirectory(compare)  # compare_tests run the ressort command too
  add_subdirectory(bad_inputs)  # the catalogue of bad scenes and meshes, through the command
endif()
if(RESSORT_BUILD_PLAYGROUND)
  add_subdirectory(playground)  # the headless mode's screenshot against the projected particles
  add_subdirectory(game)  # the jelly game's recorded replay, with and without GL
endif()
add_subdirectory(benchmarks)

# The installed package, used from an outside project (tests/consumer/, consumer_test.cmake).
if(RESSORT_BUILD_MESHES)
  add_test(NAME packaging.consumer
           COMMAND ${CMAKE_COMMAND}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -DBUILD_TYPE=$<CONFIG>
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                   "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
  set_tests_properties(packaging.consumer PROPERTIES LABELS packaging TIMEOUT 900)
endif()
