// Time per step of a cloth in Bullet's btSoftRigidDynamicsWorld with its default soft-body solver
// (btDefaultSoftBodySolver: one position-based link sweep, kLST = 1) against the same world with
// Ressort's plugin (compare/README.md §16.6): an n×n cloth of 1 m (n = 32, 64), 1 kg, pinned at
// two corners, structural and shear links, swinging under gravity without colliders, one internal
// step of h = 1/1024 s per stepSimulation. The plugin runs semi-implicit Euler with
// k = 100 (32/n)² N/m, which keeps h ω_max ≈ 1.25, below its stable limit 2 (a step the guard
// refuses would time the blow-up handling instead), and implicit Euler with ten times that k; the
// stiffness changes nothing in Bullet's default solver's cost. Warm-up: 64 steps before timing;
// a plugin run whose body is not ok at the end is reported as an error.
// Run: build/bin/bullet_plugin_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "plugin_scene.hpp"
#include "ressort/bullet/soft_body_solver.hpp"

namespace {

using namespace ressort;

constexpr double kStep = 1.0 / 1024.0;

double stiffness(int n) { return 100.0 * (32.0 / n) * (32.0 / n); }  // N/m

void run(benchmark::State& state, btSoftBodySolver* solver, double k) {
  const int n = static_cast<int>(state.range(0));
  const double mass = 1.0 / (n * n);
  test::BulletWorld bullet(solver, btVector3(0, -9.81, 0));
  const BodyDef cloth = test::grid_cloth(n, 1.0, 1.0, mass, k, 0.01, {0, n - 1});
  btSoftBody* soft = bullet.add_soft(test::soft_body(bullet.world->getWorldInfo(), cloth, 0.01));
  for (int i = 0; i < 64; ++i) bullet.world->stepSimulation(kStep, 0);
  for (auto _ : state) bullet.world->stepSimulation(kStep, 0);
  state.counters["nodes"] = n * n;
  if (auto* plugin = dynamic_cast<bullet::SoftBodySolver*>(solver);
      plugin != nullptr && !plugin->status(soft).ok())
    state.SkipWithError(plugin->status(soft).message().c_str());
}

void BM_BulletDefaultSolver(benchmark::State& state) {
  run(state, nullptr, stiffness(static_cast<int>(state.range(0))));
}

void plugin_run(benchmark::State& state, Integrator integrator, double k) {
  bullet::SolverSettings settings;
  settings.integrator = integrator;
  settings.links = {k, 0.01};
  bullet::SoftBodySolver plugin(settings);
  run(state, &plugin, k);
}

void BM_PluginSemiImplicitEuler(benchmark::State& state) {
  plugin_run(state, Integrator::semi_implicit_euler, stiffness(static_cast<int>(state.range(0))));
}

void BM_PluginImplicitEuler(benchmark::State& state) {
  plugin_run(state, Integrator::implicit_euler, 10 * stiffness(static_cast<int>(state.range(0))));
}

BENCHMARK(BM_BulletDefaultSolver)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PluginSemiImplicitEuler)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PluginImplicitEuler)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
