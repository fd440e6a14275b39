# ressort::compare — the same scene in Bullet 3.24 (deformable and classic soft-body worlds),
# trajectory metrics against a reference, and the comparison report. Bullet enters the build only
# in this directory (README.md, "Conventions" 7): here, PRIVATE, and in the plugin ressort::bullet
# below, PUBLIC.
# The shared scene suite lives in compare/scenes/ and is used by tests and tools.
#
# Bullet: Debian's libbullet-dev ships a double-precision build next to the float one
# (libBullet*-float64.so, bullet-float64.pc, BulletConfig-float64.cmake). We compare against the
# float64 build (compare/README.md §2): its pkg-config file carries -DBT_USE_DOUBLE_PRECISION and
# the four libraries the soft-body worlds need. (BulletConfig-float64.cmake also lists
# BulletInverseDynamics-float64, which libbullet-dev does not ship, so it is not used.) Linked
# PRIVATE and kept out of the public headers: nothing that links ressort::compare sees a Bullet
# header or the BT_USE_DOUBLE_PRECISION define, so it cannot mix float and double Bullet types.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_FLOAT64 REQUIRED IMPORTED_TARGET bullet-float64>=3.24)

add_library(ressort_compare
  src/bullet_mode.cpp
  src/run_spec.cpp
  src/bullet_network.cpp
  src/bullet_colliders.cpp
  src/deformable_network.cpp
  src/classic_network.cpp
  src/classic_calibration.cpp
  src/bullet_mapping.cpp
  src/frame_schedule.cpp
  src/metrics.cpp
  src/reference.cpp
  src/failure_monitor.cpp
  src/recorded_run.cpp
  src/comparison.cpp
  src/report.cpp
  src/sweep.cpp
  src/convergence.cpp
  src/sweep_report.cpp
  src/stability_study.cpp
  src/gnuplot.cpp
  src/output_file.cpp
  src/machine.cpp
  src/bullet_bodies.cpp
  src/bullet_bodies_plan.cpp
)
add_library(ressort::compare ALIAS ressort_compare)
set_target_properties(ressort_compare PROPERTIES EXPORT_NAME compare OUTPUT_NAME ressort_compare)
target_include_directories(ressort_compare
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# CGAL (header-only, Debian's libcgal-dev) decides triangle intersections exactly for the
# independent count of compare/intersections.hpp, in a library of its own: CGAL::CGAL brings
# -frounding-math, which must not reach the sources that compile Bullet's or the engine's
# arithmetic.
find_package(CGAL REQUIRED)
add_library(ressort_intersections STATIC src/intersections.cpp)
target_include_directories(ressort_intersections
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(ressort_intersections PUBLIC ressort::engine
                      PRIVATE CGAL::CGAL ressort_warnings)
# Imported targets' include directories are SYSTEM for their consumers, so Bullet's own warnings
# do not trip -Werror here.
target_link_libraries(ressort_compare
  PUBLIC ressort::engine ressort::scene ressort_intersections
  PRIVATE PkgConfig::BULLET_FLOAT64 ressort_warnings)

# What measurements record about the build (run_info.json, report.md): build type, flags, and the
# git commit, refreshed at every build by a script that rewrites its output only on a change.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _ressort_build_type)
# The engine adds -ffp-contract=off to these (engine/CMakeLists.txt).
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_ressort_build_type}} -ffp-contract=off"
       _ressort_flags)
target_compile_definitions(ressort_compare PRIVATE
  RESSORT_BUILD_TYPE="${CMAKE_BUILD_TYPE}" RESSORT_CXX_FLAGS="${_ressort_flags}")
add_custom_target(ressort_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.inc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.inc
  COMMENT "Recording the git commit of the sources"
  VERBATIM)
add_dependencies(ressort_compare ressort_git_commit)
target_include_directories(ressort_compare PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# ressort::bullet — Ressort inside Bullet: a btSoftBodySolver that steps a btSoftRigidDynamicsWorld's
# soft bodies with the engine (compare/README.md §16). Unlike ressort::compare, its public header
# derives from Bullet's btSoftBodySolver and so includes Bullet's headers: Bullet (float64) is
# linked PUBLIC, which hands every consumer Bullet's SYSTEM include directories and the
# BT_USE_DOUBLE_PRECISION define, so a program cannot build its Bullet calls in float against a
# double library. ressort::compare keeps Bullet PRIVATE as before.
add_library(ressort_bullet
  src/bullet_plugin/body_mapping.cpp
  src/bullet_plugin/node_write_back.cpp
  src/bullet_plugin/rigid_contacts.cpp
  src/bullet_plugin/soft_body_solver.cpp
)
add_library(ressort::bullet ALIAS ressort_bullet)
set_target_properties(ressort_bullet PROPERTIES EXPORT_NAME bullet OUTPUT_NAME ressort_bullet)
target_include_directories(ressort_bullet
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/bullet_plugin)
target_link_libraries(ressort_bullet PUBLIC ressort::engine PkgConfig::BULLET_FLOAT64
                      PRIVATE $<BUILD_INTERFACE:ressort_warnings>)
# Installed with the engine (find_package(ressort) then ressort::bullet, for a game that already
# runs Bullet): its headers only, ressort::compare stays in the build tree. The package's config
# recreates PkgConfig::BULLET_FLOAT64 (engine/cmake/ressortConfig.cmake.in).
install(TARGETS ressort_bullet EXPORT ressortTargets)
install(DIRECTORY include/ressort/bullet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ressort)
