// Bullet's cost per step on the networks of step_cost_bench (engine/README.md §16; the same
// particles, masses, pins, springs and gravity, built by ressort::compare::BulletNetwork as the
// comparison builds them, compare/README.md §2–5): the hanging cloth of n×n particles in the
// classic world (btSoftRigidDynamicsWorld, one position-based link iteration, kLST mapped from k)
// and in the deformable world with its implicit scheme (btDeformableMultiBodyDynamicsWorld,
// backward Euler by CG), both at h = 1/240 s, one internal step per stepSimulation, nodes not
// read back (step_unobserved). The lattice jelly of 16³ particles likewise. Ratios against
// Ressort: README.md, "Results".
// Run: build/bin/bullet_step_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "bench_networks.hpp"
#include "ressort/compare/bullet_network.hpp"

namespace {

using namespace ressort;

constexpr double kStep = 1.0 / 240.0;

void time_bullet(benchmark::State& st, const bench::Network& net, compare::BulletMode mode) {
  compare::BulletNetwork bullet(net.model, net.state, kStep, mode);
  bullet.step_unobserved();  // Bullet's first step sets up its solver
  for (auto _ : st) bullet.step_unobserved();
  bench::per_spring(st, static_cast<double>(net.model.springs.size()));
  bullet.sync();
  if (!bullet.state().x.allFinite()) st.SkipWithError("Bullet's state is not finite");
  st.SetLabel(std::string(compare::bullet_mode_name(mode)));
}

void BM_BulletCloth(benchmark::State& st) {
  time_bullet(st, bench::hanging_cloth(static_cast<int>(st.range(0))),
              static_cast<compare::BulletMode>(st.range(1)));
}

void BM_BulletJelly(benchmark::State& st) {
  time_bullet(st, bench::lattice_jelly(static_cast<int>(st.range(0))),
              static_cast<compare::BulletMode>(st.range(1)));
}

constexpr auto kClassic = static_cast<std::int64_t>(compare::BulletMode::classic);
constexpr auto kImplicit = static_cast<std::int64_t>(compare::BulletMode::deformable_implicit);

BENCHMARK(BM_BulletCloth)
    ->ArgNames({"n", "mode"})
    ->ArgsProduct({{32, 64, 128}, {kClassic, kImplicit}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BulletCloth)
    ->ArgNames({"n", "mode"})
    ->Args({256, kClassic})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BulletJelly)
    ->ArgNames({"n", "mode"})
    ->ArgsProduct({{16}, {kClassic, kImplicit}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
