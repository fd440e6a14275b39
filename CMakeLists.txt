cmake_minimum_required(VERSION 3.25)
project(ressort VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Particle/spring networks for cloths and jellies, measured against Bullet")

# Options are prefixed; tests, tools and comparisons are built only when ressort is the top-level
# project, so a game that add_subdirectory()s us gets the engine alone (ARCHITECTURE.md §11).
option(RESSORT_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(RESSORT_BUILD_TOOLS "Build the ressort command-line tool and the file loaders" ${PROJECT_IS_TOP_LEVEL})
option(RESSORT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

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

include(GNUInstallDirs)
add_subdirectory(engine)
if(RESSORT_BUILD_TOOLS)
  add_subdirectory(meshes)
  add_subdirectory(compare)
  add_subdirectory(tools)
endif()
if(RESSORT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation: find_package(ressort) gives ressort::engine.
include(CMakePackageConfigHelpers)
install(EXPORT ressortTargets NAMESPACE ressort:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ressort)
configure_package_config_file(engine/cmake/ressortConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ressortConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ressort)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ressortConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ressortConfig.cmake ${PROJECT_BINARY_DIR}/ressortConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ressort)
