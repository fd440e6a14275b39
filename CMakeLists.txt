cmake_minimum_required(VERSION 3.25)
project(ressort VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Particle/spring networks for cloths and jellies, measured against Bullet")

# Options are prefixed; tests, tools and comparisons are built only when ressort is the top-level
# project, so a game that add_subdirectory()s us gets the engine alone (README.md, "Conventions" 12).
# Each library above the engine brings one outside dependency and can be left out: meshes (assimp)
# <- scene (nlohmann_json) <- compare (Bullet) <- tools (CLI11, fmt). An option whose
# prerequisite is off is off too (CMakeDependentOption), so -DRESSORT_BUILD_COMPARE=OFF builds the
# engine, meshes and scene without looking for Bullet.
include(CMakeDependentOption)
option(RESSORT_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(RESSORT_BUILD_MESHES "Build ressort::meshes, the mesh-file loaders (assimp)" ${PROJECT_IS_TOP_LEVEL})
cmake_dependent_option(RESSORT_BUILD_SCENE "Build ressort::scene, the scene-file loader (nlohmann_json)"
                       ${PROJECT_IS_TOP_LEVEL} "RESSORT_BUILD_MESHES" OFF)
cmake_dependent_option(RESSORT_BUILD_COMPARE "Build ressort::compare, the Bullet comparison (Bullet 3.24)"
                       ${PROJECT_IS_TOP_LEVEL} "RESSORT_BUILD_SCENE" OFF)
cmake_dependent_option(RESSORT_BUILD_TOOLS "Build the ressort command-line tool (CLI11, fmt)"
                       ${PROJECT_IS_TOP_LEVEL} "RESSORT_BUILD_COMPARE" OFF)
option(RESSORT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# ressort-playground (tools/playground/): a viewer on GLFW, libepoxy, Dear ImGui, EGL and libpng.
# On by default only when those packages are found, so a machine without them still builds the
# rest; only the playground links GL, never the engine.
set(_ressort_playground_default OFF)
if(PROJECT_IS_TOP_LEVEL AND RESSORT_BUILD_SCENE)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(RESSORT_PLAYGROUND_DEPS QUIET imgui glfw3 epoxy egl libpng)
    set(_ressort_playground_default ${RESSORT_PLAYGROUND_DEPS_FOUND})
  endif()
endif()
option(RESSORT_BUILD_PLAYGROUND "Build ressort-playground (GLFW, libepoxy, Dear ImGui, EGL, libpng)"
       ${_ressort_playground_default})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
endif()

# One interface target carries the warning flags so every ressort target compiles the same way.
add_library(ressort_warnings INTERFACE)
target_compile_options(ressort_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${RESSORT_WARNINGS_AS_ERRORS}>:-Werror>)

# Determinism across a portable and a CPU-tuned build (-march=native, engine/README.md §11): in
# C++ GCC contracts a * b + c into a fused multiply-add by default wherever the CPU has one, so
# a tuned build of any target that computes values (a test's initial state, a scene's rest
# lengths) would compute others. No target of the project contracts.
add_compile_options(-ffp-contract=off)

include(GNUInstallDirs)
add_subdirectory(engine)
if(RESSORT_BUILD_MESHES)
  add_subdirectory(meshes)  # ressort::meshes, and ressort::scene (meshes/scene/) when asked
endif()
if(RESSORT_BUILD_COMPARE)
  add_subdirectory(compare)
endif()
if(RESSORT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(RESSORT_BUILD_PLAYGROUND)
  # Not through tools/CMakeLists.txt: that one needs the Bullet chain, the playground only scene.
  add_subdirectory(tools/playground)
  add_subdirectory(tools/game)  # ressort-jelly-game, on the playground's pieces
endif()
message(STATUS "ressort: meshes ${RESSORT_BUILD_MESHES}, scene ${RESSORT_BUILD_SCENE}, "
               "compare ${RESSORT_BUILD_COMPARE}, tools ${RESSORT_BUILD_TOOLS}, "
               "playground ${RESSORT_BUILD_PLAYGROUND}, tests ${RESSORT_BUILD_TESTS}")
if(RESSORT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation: find_package(ressort) gives ressort::engine, and ressort::meshes,
# ressort::scene and ressort::bullet when they were built (one export set, ressortTargets; their headers are
# installed next to the engine's). tests/consumer is an outside project that checks it.
include(CMakePackageConfigHelpers)
install(EXPORT ressortTargets NAMESPACE ressort:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ressort)
configure_package_config_file(engine/cmake/ressortConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ressortConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ressort)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ressortConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ressortConfig.cmake ${PROJECT_BINARY_DIR}/ressortConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ressort)
