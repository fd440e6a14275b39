// The cost of one step against this machine's limit (engine/README.md §16): the
// hanging cloth of n×n particles (1 m, 1 kg, pinned at its two top corners, structural and both
// shear springs, k = 1000 N/m, c = 0.05 N·s/m, gravity) stepped by semi-implicit Euler with the
// guard on and off, beside a minimal hand-written loop of the same physics on flat arrays (springs
// then the Euler update; no guard, no pins test, no contacts) — the floor a general engine can
// approach. Every explicit scheme on one and two threads on cloths of 32² to 512², implicit Euler
// at h = 1/240 s with its CG iterations, fast mass-spring at the same h, and every integrator on a
// lattice jelly of 16³ and 32³ particles. The same networks in Bullet: bullet_step_bench.
// Run: build/bin/step_cost_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only
//      (add --benchmark_filter=threads for the thread counts)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "bench_networks.hpp"

namespace {

using namespace ressort;

WorldSettings settings_for(Integrator integrator, double dt, bool guard, int threads = 1,
                           LinearSolver method = LinearSolver::cg_jacobi) {
  WorldSettings settings;
  settings.integrator = integrator;
  settings.dt = dt;
  settings.guard.enabled = guard;
  settings.threads = threads;
  settings.solver.method = method;
  return settings;
}

World hanging_cloth(int n, Integrator integrator, double dt, bool guard, int threads = 1,
                    LinearSolver method = LinearSolver::cg_jacobi, bool bending = false) {
  bench::Network net = bench::hanging_cloth(n, bending);
  return World(std::move(net.model), std::move(net.state),
               settings_for(integrator, dt, guard, threads, method));
}

// Semi-implicit Euler at h = 2e-5 s (stable at every size: the damped limit is 5e-5 s at 256²).
void BM_SemiImplicit(benchmark::State& st) {
  World world = hanging_cloth(static_cast<int>(st.range(0)), Integrator::semi_implicit_euler, 2e-5,
                              st.range(1) != 0, static_cast<int>(st.range(2)));
  for (auto _ : st)
    if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
  bench::per_spring(st, static_cast<double>(world.model().springs.size()));
}

// The explicit schemes' step on the n×n cloth: 2e-5 s up to 256², where the damped limit of
// semi-implicit Euler is 5e-5 s; it falls as the particle masses, 1/n² (c/m grows,
// engine/README.md §6.1), so 5e-6 s at 512² (2e-5 s is unstable there for every scheme, and each
// refusal's diagnosis would be timed instead of steps). The cost of a step does not depend on h.
double explicit_step(int n) { return n <= 256 ? 2e-5 : 5e-6; }

// Every explicit scheme on the same cloth at explicit_step(n), guard on, one and two threads
// (integrator index: the order of `ressort --list-integrators`). Explicit Euler and the RK2
// family gain energy at every step (engine/README.md §4): when the guard refuses a step the
// world starts again from the initial state (counted in `restarts`), so the loop goes on
// timing steps, not refusals.
void time_steps(benchmark::State& st, World world) {
  const State initial = world.state();
  double restarts = 0.0;
  // One step before timing: implicit Euler's matrix pattern and fast mass-spring's factorization
  // are made in the first step (11.9 s for the 32³ jelly's), not in every one.
  if (!world.step().ok()) world = World(world.model(), initial, world.settings());
  for (auto _ : st) {
    if (!world.step().ok()) {
      world = World(world.model(), initial, world.settings());
      ++restarts;
    }
  }
  bench::per_spring(st, static_cast<double>(world.model().springs.size()));
  st.counters["restarts"] = restarts;
  st.SetLabel(std::string(integrator_name(world.settings().integrator)));
}

void BM_Explicit(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  time_steps(st, hanging_cloth(n, static_cast<Integrator>(st.range(1)), explicit_step(n), true,
                               static_cast<int>(st.range(2))));
}

// The lattice jelly of bench_networks.hpp (n³ particles, 13 springs per particle inside) in free
// fall, every integrator: the explicit ones at h = 1e-5 s (below every scheme's damped limit,
// 2/ω_max ≈ 1e-4 s at n = 32), implicit Euler and fast mass-spring at h = 1 ms.
void BM_Jelly(benchmark::State& st) {
  const auto integrator = static_cast<Integrator>(st.range(1));
  bench::Network net = bench::lattice_jelly(static_cast<int>(st.range(0)));
  time_steps(st, World(std::move(net.model), std::move(net.state),
                       settings_for(integrator, integrator_is_implicit(integrator) ? 1e-3 : 1e-5,
                                    true, static_cast<int>(st.range(2)))));
}

// The same physics, hand-written: flat arrays of endpoints and constants, one reciprocal square
// root per spring, then v += h a, x += h v over the free particles.
void BM_HandLoop(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  Model model;
  Eigen::Matrix3Xd x = test::add_cloth_grid(model, n, 1.0, 0.0, 1.0, 1000.0, 0.05, false);
  const std::size_t S = model.springs.size(), N = static_cast<std::size_t>(n * n);
  std::vector<int> si(S), sj(S);
  std::vector<double> k(S), c(S), L0(S), px(3 * N), pv(3 * N, 0.0), f(3 * N), inv_m(N);
  for (std::size_t s = 0; s < S; ++s) {
    si[s] = model.springs[s].i;
    sj[s] = model.springs[s].j;
    k[s] = model.springs[s].stiffness;
    c[s] = model.springs[s].damping;
    L0[s] = model.springs[s].rest_length;
  }
  for (std::size_t p = 0; p < N; ++p) {
    for (int r = 0; r < 3; ++r) px[3 * p + static_cast<std::size_t>(r)] = x(r, static_cast<int>(p));
    inv_m[p] = 1.0 / model.mass[static_cast<int>(p)];
  }
  inv_m[0] = inv_m[static_cast<std::size_t>(n - 1)] = 0.0;
  const double h = 2e-5, g = -9.81;
  for (auto _ : st) {
    for (std::size_t p = 0; p < N; ++p) {
      const double m = model.mass[static_cast<int>(p)];
      f[3 * p] = 0.0;
      f[3 * p + 1] = m * g;
      f[3 * p + 2] = 0.0;
    }
    for (std::size_t s = 0; s < S; ++s) {
      const std::size_t a = 3 * static_cast<std::size_t>(si[s]),
                        b = 3 * static_cast<std::size_t>(sj[s]);
      const double dx = px[b] - px[a], dy = px[b + 1] - px[a + 1], dz = px[b + 2] - px[a + 2];
      const double wx = pv[b] - pv[a], wy = pv[b + 1] - pv[a + 1], wz = pv[b + 2] - pv[a + 2];
      const double inv = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
      const double l = (dx * dx + dy * dy + dz * dz) * inv;
      const double mag = (k[s] * (l - L0[s]) + c[s] * (wx * dx + wy * dy + wz * dz) * inv) * inv;
      f[a] += mag * dx;
      f[a + 1] += mag * dy;
      f[a + 2] += mag * dz;
      f[b] -= mag * dx;
      f[b + 1] -= mag * dy;
      f[b + 2] -= mag * dz;
    }
    for (std::size_t p = 0; p < N; ++p)
      for (std::size_t r = 0; r < 3; ++r) {
        pv[3 * p + r] += h * inv_m[p] * f[3 * p + r];
        px[3 * p + r] += h * pv[3 * p + r];
      }
    benchmark::DoNotOptimize(px.data());
  }
  bench::per_spring(st, static_cast<double>(S));
}

// Implicit Euler at h = 1/240 s; solver 0: CG + Jacobi, 1: CG + incomplete Cholesky, 2: direct
// LDLᵀ, 3: CG + multigrid (SolverSettings::method).
void BM_Implicit(benchmark::State& st) {
  World world =
      hanging_cloth(static_cast<int>(st.range(0)), Integrator::implicit_euler, 1.0 / 240.0, true,
                    static_cast<int>(st.range(1)), static_cast<LinearSolver>(st.range(2)));
  // One step before timing: the matrix pattern (and multigrid's aggregates, the direct solver's
  // ordering) are made once per body, in its first step.
  if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
  const SolverStats first = world.solver_stats();
  for (auto _ : st)
    if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
  SolverStats s = world.solver_stats();
  s.solves -= first.solves;
  s.total_iterations -= first.total_iterations;
  if (s.solves > 0 && world.settings().solver.method != LinearSolver::direct_ldlt)
    st.counters["cg_iterations"] =
        static_cast<double>(s.total_iterations) / static_cast<double>(s.solves);
}

// Fast mass-spring (engine/README.md §3.11) at h = 1/240 s with `iterations` local/global
// iterations; the factorization is made in the first step, before the timed loop.
void BM_FastMassSpring(benchmark::State& st) {
  World world =
      hanging_cloth(static_cast<int>(st.range(0)), Integrator::fast_mass_spring, 1.0 / 240.0, true);
  WorldSettings settings = world.settings();
  settings.solver.local_global_iterations = static_cast<int>(st.range(1));
  world = World(world.model(), world.state(), settings);
  if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
  for (auto _ : st)
    if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
}

// A game's frame (README.md, "Playground"): the cloth with bending springs too (100 N/m), one
// fast mass-spring step of h = 1/60 s with 10 iterations.
void BM_FastMassSpringFrame(benchmark::State& st) {
  World world = hanging_cloth(static_cast<int>(st.range(0)), Integrator::fast_mass_spring,
                              1.0 / 60.0, true, 1, LinearSolver::cg_jacobi, /*bending=*/true);
  if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
  for (auto _ : st)
    if (!world.step().ok()) st.SkipWithError(world.status().message().c_str());
}

BENCHMARK(BM_SemiImplicit)
    ->ArgNames({"n", "guard", "threads"})
    ->ArgsProduct({{32, 64, 128, 256}, {1, 0}, {1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SemiImplicit)
    ->Name("BM_SemiImplicit/threads")
    ->ArgNames({"n", "guard", "threads"})
    ->ArgsProduct({{64, 256}, {1}, {1, 2}})
    ->UseRealTime()  // with two threads the main thread's CPU time is not the step's
    ->Unit(benchmark::kMicrosecond);
// The integrators as benchmark arguments (their enum values; each run is labelled with the
// name), every one or the explicit ones only.
std::vector<std::int64_t> integrators(bool with_implicit) {
  std::vector<std::int64_t> out;
  for (const Integrator i : all_integrators())
    if (with_implicit || !integrator_is_implicit(i)) out.push_back(static_cast<std::int64_t>(i));
  return out;
}

BENCHMARK(BM_Explicit)
    ->ArgNames({"n", "integrator", "threads"})
    ->ArgsProduct({{32, 64, 128, 256, 512}, integrators(false), {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jelly)
    ->ArgNames({"n", "integrator", "threads"})
    ->ArgsProduct({{16, 32}, integrators(true), {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_HandLoop)
    ->ArgName("n")
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Implicit)
    ->ArgNames({"n", "threads", "solver"})
    ->ArgsProduct({{32, 64, 128}, {1}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Implicit)  // the default solver and multigrid only at 256² and 512² (2-9 s a step)
    ->ArgNames({"n", "threads", "solver"})
    ->Args({256, 1, 0})
    ->Args({256, 2, 0})
    ->Args({256, 1, 3})
    ->Args({256, 2, 3})
    ->Args({512, 1, 3})  // multigrid only: Jacobi's CG stops at max_iterations (1000) there
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastMassSpring)
    ->ArgNames({"n", "iterations"})
    ->ArgsProduct({{32, 64, 128, 256}, {10}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FastMassSpringFrame)->ArgName("n")->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
