# ressort::engine — the physics. Depends on Eigen, the standard library and the compiler's OpenMP
# runtime (the threaded spring pass, engine/README.md §12; GCC's libgomp, clang's libomp).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(ressort_engine
  src/body_def.cpp
  src/definition.cpp
  src/energy.cpp
  src/guard.cpp
  src/parallel.cpp
  src/integrator.cpp
  src/stability.cpp
  src/stability/damped_stable_step.cpp
  src/stability/linear_network.cpp
  src/stability/linear_step.cpp
  src/step_status.cpp
  src/world.cpp
  src/dynamics.cpp
  src/contacts/collider.cpp
  src/contacts/contact_solver.cpp
  src/contacts/proximity.cpp
  src/collide/collision_solver.cpp
  src/collide/geometry.cpp
  src/forces/gravitation.cpp
  src/forces/springs.cpp
  src/forces/spring_pass.cpp
  src/forces/wind.cpp
  src/integrators/buffers.cpp
  src/integrators/explicit_euler.cpp
  src/integrators/semi_implicit_euler.cpp
  src/integrators/stormer_verlet.cpp
  src/integrators/leapfrog.cpp
  src/integrators/taylor2.cpp
  src/integrators/midpoint.cpp
  src/integrators/heun.cpp
  src/integrators/rk4.cpp
  src/integrators/conjugate_gradient.cpp
  src/integrators/multigrid.cpp
  src/integrators/implicit_euler.cpp
  src/integrators/implicit_supports.cpp
  src/integrators/fast_mass_spring.cpp
)
add_library(ressort::engine ALIAS ressort_engine)
set_target_properties(ressort_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME ressort_engine)
target_include_directories(ressort_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ressort_engine PUBLIC Eigen3::Eigen
                      PRIVATE OpenMP::OpenMP_CXX $<BUILD_INTERFACE:ressort_warnings>)
# Determinism: same binary and inputs give bit-identical trajectories (no fused multiply-add
# contraction that depends on the optimizer's choices). engine/README.md §11.
target_compile_options(ressort_engine PRIVATE -ffp-contract=off)
# Neither errno from std::sqrt nor floating-point traps are read anywhere (the values are the
# same): with them GCC keeps a scalar call path for negative arguments and will not turn a
# comparison into a select, so it cannot vectorise a loop of square roots and guarded divisions
# (fast mass-spring's local step, engine/README.md §16).
target_compile_options(ressort_engine PRIVATE -fno-math-errno -fno-trapping-math)
# The engine chooses its threads (WorldSettings::threads, the spring pass only): Eigen, compiled
# with OpenMP on, would otherwise split its own products over every core on its own, a pool
# whose spinning threads slowed two implicit-Euler tests run side by side 7-fold.
target_compile_definitions(ressort_engine PRIVATE EIGEN_DONT_PARALLELIZE)
# Determinism across a portable and a CPU-tuned build (engine/README.md §11): Eigen vectorizes
# the 3×3 and 3-vector products with unaligned packets whose width (2 with SSE2, 4 with AVX)
# decides which coefficients take the packet path and which the scalar one, and the two sum a
# row's terms in different orders. Scalar for every fixed-size object, on every build: public,
# so that every translation unit instantiates the same Eigen code.
target_compile_definitions(ressort_engine PUBLIC EIGEN_UNALIGNED_VECTORIZE=0)

install(TARGETS ressort_engine EXPORT ressortTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
