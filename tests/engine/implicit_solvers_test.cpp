// Implicit Euler's four linear solvers (SolverSettings::method, engine/README.md §16) solve the
// same system: CG with Jacobi, incomplete-Cholesky or multigrid preconditioning, and sparse
// direct LDLᵀ.
#include <gtest/gtest.h>

#include "networks.hpp"

namespace ressort {
namespace {

World cloth(LinearSolver method, bool floor) {
  Model model;
  State state;
  state.x = test::add_cloth_grid(model, 16, 1.0, 0.3, 1.0, 1000.0, 0.05, /*bending=*/true);
  state.v = Eigen::Matrix3Xd::Zero(3, state.x.cols());
  model.pinned.assign(static_cast<std::size_t>(state.x.cols()), false);
  model.pinned[0] = model.pinned[15] = true;
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  // A floor the sagging middle reaches: the constrained re-solve (§8.3) runs too.
  if (floor)
    model.colliders.push_back(Collider{Plane{Eigen::Vector3d::UnitY(), 0.15}, {0.5, 0.4, 0.0}});
  WorldSettings settings;
  settings.integrator = Integrator::implicit_euler;
  settings.dt = 1.0 / 240.0;
  settings.solver.method = method;
  settings.solver.tolerance = 1e-13;
  return World(std::move(model), std::move(state), settings);
}

// Relative residual r bounds the relative error of Δv by κ r, κ = cond(M − h ∂F/∂v − h² ∂F/∂x)
// ≤ 1 + h² ω_max² + h c_max/m ≈ 1 + (2.7e2 / 240)² ≈ 2.3 for this cloth (ω_max ≈ 2.7e2 rad/s with
// 3.9 g particles); over 48 steps of Δv ≤ 0.04 m/s, |Δx| ≤ 48 · h · 2.3 · 1e-13 · 0.04 ≈ 1e-15 m
// per solve's share. 1e-11 m leaves round-off of the different orderings room.
TEST(ImplicitSolvers, EveryMethodGivesTheSameSteps) {
  for (const bool floor : {false, true}) {
    World jacobi = cloth(LinearSolver::cg_jacobi, floor);
    World ic = cloth(LinearSolver::cg_incomplete_cholesky, floor);
    World direct = cloth(LinearSolver::direct_ldlt, floor);
    World multigrid = cloth(LinearSolver::cg_multigrid, floor);
    for (int n = 0; n < 48; ++n) {
      ASSERT_TRUE(jacobi.step().ok());
      ASSERT_TRUE(ic.step().ok());
      ASSERT_TRUE(direct.step().ok());
      ASSERT_TRUE(multigrid.step().ok());
    }
    EXPECT_GT(
        (jacobi.state().x - cloth(LinearSolver::cg_jacobi, floor).state().x).cwiseAbs().maxCoeff(),
        0.01);  // the cloth moved
    if (floor) {
      EXPECT_LT(jacobi.state().x.row(1).minCoeff(), 0.15 + 1e-9);  // and rests on it
    }
    EXPECT_LT((ic.state().x - jacobi.state().x).cwiseAbs().maxCoeff(), 1e-11) << floor;
    EXPECT_LT((direct.state().x - jacobi.state().x).cwiseAbs().maxCoeff(), 1e-11) << floor;
    EXPECT_LT((multigrid.state().x - jacobi.state().x).cwiseAbs().maxCoeff(), 1e-11) << floor;
    // The direct solve iterates zero times and meets the tolerance; the preconditioners differ.
    EXPECT_EQ(direct.solver_stats().total_iterations, 0);
    EXPECT_EQ(direct.solver_stats().unconverged, 0);
    EXPECT_EQ(jacobi.solver_stats().unconverged, 0);
    EXPECT_LT(ic.solver_stats().total_iterations, jacobi.solver_stats().total_iterations);
    EXPECT_EQ(multigrid.solver_stats().unconverged, 0);
    EXPECT_LT(multigrid.solver_stats().total_iterations, jacobi.solver_stats().total_iterations)
        << jacobi.solver_stats().total_iterations;
  }
}

}  // namespace
}  // namespace ressort
