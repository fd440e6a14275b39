# Google Benchmark targets: timing lives here, never in unit tests.
find_package(benchmark REQUIRED)
add_executable(engine_step_bench engine_step_bench.cpp)
target_include_directories(engine_step_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(engine_step_bench PRIVATE ressort::engine benchmark::benchmark ressort_warnings)
# A smoke run so the benchmark cannot rot unnoticed; it asserts nothing about speed.
add_test(NAME benchmark.engine_step.smoke
         COMMAND engine_step_bench --benchmark_min_time=0.001 --benchmark_filter=rk4|implicit)

# The step against this machine's limit: every integrator on cloths of 32² to 512² and a lattice
# jelly, with and without the guard, a hand-written loop, implicit solvers, threads
# (engine/README.md §16).
add_executable(step_cost_bench step_cost_bench.cpp)
target_include_directories(step_cost_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(step_cost_bench PRIVATE ressort::engine benchmark::benchmark ressort_warnings)
# The smallest cloth and jelly of every benchmark (names are BM_x/n:32/...: a filter that
# matches none runs nothing and still exits 0).
add_test(NAME benchmark.step_cost.smoke
         COMMAND step_cost_bench --benchmark_min_time=0.001
                 "--benchmark_filter=^BM_(Explicit|SemiImplicit|HandLoop|Implicit|FastMassSpring)/n:32/|^BM_Jelly/n:16/")

# Self-collision of a folded cloth, 32², 64², 128², with and without (engine/README.md §15).
add_executable(collision_bench collision_bench.cpp)
target_include_directories(collision_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
target_link_libraries(collision_bench PRIVATE ressort::engine benchmark::benchmark ressort_warnings)
add_test(NAME benchmark.collision.smoke
         COMMAND collision_bench --benchmark_min_time=0.001 --benchmark_filter=/32)

# A cloth in Bullet's soft-rigid world: Bullet's default soft-body solver against Ressort's plugin
# (compare/README.md §16.6). Built with the Bullet comparison only.
if(RESSORT_BUILD_COMPARE)
  add_executable(bullet_plugin_bench bullet_plugin_bench.cpp)
  target_include_directories(bullet_plugin_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/compare)
  target_link_libraries(bullet_plugin_bench PRIVATE ressort::bullet benchmark::benchmark
                        ressort_warnings)
  add_test(NAME benchmark.bullet_plugin.smoke
           COMMAND bullet_plugin_bench --benchmark_min_time=0.001 --benchmark_filter=/32)
  # step_cost_bench's networks in Bullet's classic and implicit deformable worlds (README.md,
  # "Results").
  add_executable(bullet_step_bench bullet_step_bench.cpp)
  target_include_directories(bullet_step_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine)
  target_link_libraries(bullet_step_bench PRIVATE ressort::compare benchmark::benchmark
                        ressort_warnings)
  add_test(NAME benchmark.bullet_step.smoke
           COMMAND bullet_step_bench --benchmark_min_time=0.001 --benchmark_filter=n:32/)
endif()
