# An outside project that uses the installed ressort package, as a game would: find_package, then
# link ressort::engine and ressort::meshes. Built and run by tests/consumer_test.cmake (ctest
# packaging.consumer) against `cmake --install` of the build tree; never part of the main build.
cmake_minimum_required(VERSION 3.25)
project(ressort_consumer LANGUAGES CXX)

find_package(ressort 0.1 REQUIRED)
message(STATUS "ressort_consumer: ressort ${ressort_VERSION} from ${ressort_DIR}")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# A 2-particle spring World, stepped and printed.
add_executable(engine_consumer engine_main.cpp)
target_link_libraries(engine_consumer PRIVATE ressort::engine)

# A mesh file (argv[1]) made into a cloth network; prints its particle count.
add_executable(meshes_consumer meshes_main.cpp)
target_link_libraries(meshes_consumer PRIVATE ressort::meshes)

# The Bullet plugin's example (compare/examples/trampoline.cpp), when the package has the plugin.
set(RESSORT_BULLET_EXAMPLE "" CACHE FILEPATH "The plugin's example to build (optional)")
if(RESSORT_BULLET_EXAMPLE AND TARGET ressort::bullet)
  add_executable(bullet_consumer ${RESSORT_BULLET_EXAMPLE})
  target_link_libraries(bullet_consumer PRIVATE ressort::bullet)
endif()

# The README's embedding example (README.md, between the embedding-example markers), extracted by
# consumer_test.cmake into readme_example.cpp, so the README cannot drift from the API.
set(RESSORT_README_EXAMPLE "" CACHE FILEPATH "The README embedding example to build (optional)")
if(RESSORT_README_EXAMPLE)
  add_executable(readme_example ${RESSORT_README_EXAMPLE})
  target_link_libraries(readme_example PRIVATE ressort::engine ressort::meshes
                        $<TARGET_NAME_IF_EXISTS:ressort::scene>)
endif()
