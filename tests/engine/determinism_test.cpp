// Determinism (engine/README.md §11): the same inputs give bit-identical trajectories, and the
// model is shared read-only between worlds.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "forces/spring_pass.hpp"
#include "networks.hpp"
#include "parallel.hpp"
#include "ressort/energy.hpp"
#include "ressort/guard.hpp"

namespace ressort {
namespace {

TEST(Determinism, TwoWorldsOnOneModelStepBitIdentically) {
  for (Integrator i : all_integrators()) {
    World a = test::hanging_chain(12, 0.01, 100.0, 0.05, i, 1e-3);
    auto shared = std::make_shared<const Model>(a.model());
    World b(shared, a.state(), a.settings());
    World c(shared, a.state(), a.settings());
    for (int n = 0; n < 500; ++n) {
      a.step();
      b.step();
      c.step();
    }
    EXPECT_TRUE((a.state().x.array() == b.state().x.array()).all()) << integrator_name(i);
    EXPECT_TRUE((b.state().x.array() == c.state().x.array()).all()) << integrator_name(i);
    EXPECT_TRUE((b.state().v.array() == c.state().v.array()).all()) << integrator_name(i);
  }
}

// Single-step methods carry no history: restarting from a copied state continues the exact same
// trajectory. (Leapfrog and Störmer–Verlet restart from [x, v], which changes the rounding of
// their history, so they are excluded.)
TEST(Determinism, OneStepMethodsRestartExactly) {
  for (Integrator i :
       {Integrator::explicit_euler, Integrator::semi_implicit_euler, Integrator::taylor2,
        Integrator::midpoint, Integrator::heun, Integrator::rk4}) {
    World a = test::hanging_chain(12, 0.01, 100.0, 0.05, i, 1e-3);
    test::run(a, 200);
    World b(a.model(), a.state(), a.settings());
    test::run(a, 300);
    test::run(b, 300);
    EXPECT_TRUE((a.state().x.array() == b.state().x.array()).all()) << integrator_name(i);
    EXPECT_EQ(a.state().step, b.state().step);
  }
}

// The threaded spring pass adds each particle's springs in the order the one-thread pass
// scatters them (engine/README.md §16), so forces and energy are equal bit for bit, on a network
// of random springs over four chunks of particles (nearly every spring between two chunks, each
// computed by both), with a zero-length and a degenerate one among them.
TEST(Determinism, SpringPassIsBitIdenticalOnEveryThreadCount) {
  const int n = 3 * static_cast<int>(parallel::kChunk) + 100;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, n - 1);
  Eigen::Matrix3Xd x(3, n), v(3, n);
  for (int i = 0; i < n; ++i) {
    x.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    v.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  std::vector<Spring> springs;
  for (int k = 0; k < 5 * forces::SpringPass::kBlock + 17; ++k) {
    const int i = pick(rng);
    int j = pick(rng);
    if (j == i) j = (i + 1) % n;
    springs.push_back({i, j, 0.5 + 0.5 * u(rng), 100.0 + 50.0 * u(rng), 0.1 + 0.05 * u(rng)});
  }
  springs[3].rest_length = 0.0;               // k d, smooth through ℓ = 0
  x.col(springs[5].j) = x.col(springs[5].i);  // no direction: no force
  const Eigen::Matrix3Xd start = Eigen::Matrix3Xd::Constant(3, n, 0.25);
  Eigen::Matrix3Xd one = start;
  double e1 = 0.0;
  forces::SpringPass serial;
  serial.prepare(springs, n, 1);
  serial.add(springs, x, v, one, &e1);
  EXPECT_TRUE(one.allFinite());
  for (int threads : {2, 3, 5}) {
    forces::SpringPass pass;
    pass.prepare(springs, n, threads);
    EXPECT_EQ(pass.threads(), std::min(threads, 4));  // one thread per chunk at most
    Eigen::Matrix3Xd many = start;
    double e = 0.0;
    pass.add(springs, x, v, many, &e);
    EXPECT_TRUE((many.array() == one.array()).all()) << threads << " threads";
    EXPECT_EQ(e, e1) << threads << " threads";
  }
}

// Every integrator steps a 72×72 cloth (5,184 particles: two chunks, 4,096 and 1,088,
// parallel.hpp, for the particle passes and the spring pass, the rows between them computed by
// both), with drag, to the same states and energies bit for bit on 1, 2 and 3 threads
// (WorldSettings::threads).
TEST(Determinism, EveryIntegratorIsBitIdenticalOnEveryThreadCount) {
  constexpr int n = 72;
  for (Integrator i : all_integrators()) {
    std::vector<World> worlds;
    for (int threads : {1, 2, 3}) {
      Model model;
      State state;
      state.x = test::add_cloth_grid(model, n, 1.0, 0.0, 1.0, 1000.0, 0.05, false);
      state.v = Eigen::Matrix3Xd::Zero(3, state.x.cols());
      model.pinned.assign(static_cast<std::size_t>(state.x.cols()), false);
      model.pinned[0] = model.pinned[n - 1] = true;
      model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
      model.viscous_drag = 1e-4;
      WorldSettings settings;
      settings.integrator = i;
      settings.dt = 2e-5;
      settings.threads = threads;
      worlds.emplace_back(std::move(model), std::move(state), settings);
    }
    for (int n = 0; n < 20; ++n)
      for (World& w : worlds) ASSERT_TRUE(w.step().ok()) << integrator_name(i);
    for (std::size_t k = 1; k < worlds.size(); ++k) {
      EXPECT_TRUE((worlds[k].state().x.array() == worlds[0].state().x.array()).all())
          << integrator_name(i) << ", " << k + 1 << " threads";
      EXPECT_TRUE((worlds[k].state().v.array() == worlds[0].state().v.array()).all())
          << integrator_name(i) << ", " << k + 1 << " threads";
      EXPECT_EQ(worlds[k].energy().total(), worlds[0].energy().total())
          << integrator_name(i) << ", " << k + 1 << " threads";
    }
  }
}

// The guard's pass over the particles in chunks (parallel.hpp): on 1, 2 and 3 threads the same
// verdict, the same first offender and, bit for bit, compute_energy's energy (the chunk sums in
// chunk order), on a state of three chunks.
TEST(Determinism, TheGuardsPassIsTheSameOnEveryThreadCount) {
  Model model;
  State state;
  state.x = test::add_cloth_grid(model, 100, 1.0, 0.0, 1.0, 1000.0, 0.05, false);  // 10,000
  state.v = Eigen::Matrix3Xd::Random(3, state.x.cols());
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  GuardSettings settings;
  const BlowUpGuard guard(model, state, settings);
  const double expected = compute_energy(model, state).total();
  for (int threads : {1, 2, 3}) {
    const GuardVerdict v = guard.check(model, state, std::nullopt, threads);
    EXPECT_EQ(v.outcome, StepOutcome::ok) << threads;
    EXPECT_EQ(v.energy, expected) << threads << " threads";
  }
  // Offenders in the second and third chunks: the first in particle order is named.
  state.x(1, 9000) = std::numeric_limits<double>::quiet_NaN();
  state.x(0, 5000) = 1e12;
  for (int threads : {1, 2, 3}) {
    const GuardVerdict v = guard.check(model, state, std::nullopt, threads);
    EXPECT_EQ(v.outcome, StepOutcome::out_of_bounds) << threads;
    EXPECT_EQ(v.particle, 5000) << threads << " threads";
  }
}

}  // namespace
}  // namespace ressort
