// Force kernels as pure functions: formulas, Newton's third law, degenerate springs, and the
// Jacobians against finite differences of the forces, energies against forces.
#include <gtest/gtest.h>

#include "dynamics.hpp"
#include "forces/gravitation.hpp"
#include "forces/springs.hpp"
#include "ressort/energy.hpp"

#include <Eigen/Eigenvalues>

namespace ressort {
namespace {

using Eigen::Vector3d;

TEST(SpringForce, HookeAndAxialDamping) {
  const Spring s{0, 1, 1.0, 100.0, 2.0};
  const Vector3d xi(0, 0, 0), xj(0, 1.5, 0), vi(0, 0, 0), vj(3, -1, 0);
  const Vector3d f = forces::spring_force(forces::spring_frame(xi, xj, s.rest_length), vi, vj, s);
  // k (ℓ − L0) u = 100·0.5 ŷ; c ((v_j − v_i)·u) u = 2·(−1) ŷ; the x velocity is transverse.
  EXPECT_NEAR(f.y(), 50.0 - 2.0, 1e-13);
  EXPECT_EQ(f.x(), 0.0);
  EXPECT_EQ(f.z(), 0.0);
}

TEST(SpringForce, ZeroLengthHasNoNaN) {
  const Spring s{0, 1, 1.0, 100.0, 2.0};
  const Vector3d p(1, 2, 3), v(1, 0, 0);
  const auto frame = forces::spring_frame(p, p, s.rest_length);
  EXPECT_TRUE(frame.degenerate);
  EXPECT_EQ(forces::spring_force(frame, v, -v, s), Vector3d::Zero());
  EXPECT_TRUE(forces::spring_stiffness_block(frame, s).allFinite());
  EXPECT_TRUE(forces::spring_dfdx_times(frame, s, v, v, true).allFinite());
  // A zero-rest-length spring is smooth through ℓ = 0: F = k d.
  const Spring zero{0, 1, 0.0, 100.0, 0.0};
  EXPECT_EQ(forces::spring_force(forces::spring_frame(p, p, 0.0), v, v, zero), Vector3d::Zero());
  const Vector3d q = p + Vector3d(1e-3, 0, 0);
  // 1e-12 relative: d = q − p = 1e-3 m is itself rounded to ~1e-16/1e-3 relative.
  EXPECT_NEAR(forces::spring_force(forces::spring_frame(p, q, 0.0), v, v, zero).x(), 0.1, 1e-13);
}

// A small irregular network with every force term, away from any degenerate configuration.
Model test_model() {
  Model m;
  m.mass = Eigen::Vector4d(1.0, 2.0, 0.5, 1.5);
  m.springs = {{0, 1, 0.8, 40.0, 0.3},
               {1, 2, 1.3, 25.0, 0.1},
               {2, 3, 0.9, 60.0, 0.0},
               {3, 0, 1.1, 10.0, 0.7},
               {0, 2, 1.0, 5.0, 0.2}};
  m.gravity = Vector3d(0, -9.81, 0);
  m.viscous_drag = 0.05;
  m.gravitation = Gravitation{0.8, 0.1};
  m.constant_forces = {{1, Vector3d(0.5, 0, -1)}};
  return m;
}
Eigen::Matrix3Xd test_positions() {
  Eigen::Matrix3Xd x(3, 4);
  x << 0.0, 1.0, 1.2, 0.1,  //
      0.0, 0.1, 1.1, 0.9,   //
      0.0, 0.3, -0.2, 0.4;
  return x;
}
Eigen::Matrix3Xd test_velocities() {
  Eigen::Matrix3Xd v(3, 4);
  v << 0.3, -0.2, 0.5, 0.1,  //
      -0.4, 0.2, 0.0, 0.6,   //
      0.1, 0.7, -0.3, -0.5;
  return v;
}

TEST(Dynamics, InternalForcesSumToZero) {
  Model m = test_model();
  m.gravity.reset();
  m.viscous_drag = 0.0;
  m.constant_forces.clear();
  const Dynamics dyn(m);
  Eigen::Matrix3Xd F(3, 4);
  dyn.forces(test_positions(), test_velocities(), F);
  EXPECT_LT(F.rowwise().sum().norm(), 1e-13 * F.norm());  // Newton's third law, pair by pair
}

// The exact Jacobian-vector product (Taylor-2's ȧ) against central differences of the forces
// along a random direction. Central differences with ε = 1e-6 have truncation error O(ε²·F''')
// ≈ 1e-11 and round-off O(1e-16·F/ε) ≈ 1e-9 relative: 1e-7 is a safe margin that still catches
// any missing or wrong term (those are O(1) relative).
TEST(Dynamics, JacobianProductMatchesFiniteDifferences) {
  const Model m = test_model();
  const Dynamics dyn(m);
  const Eigen::Matrix3Xd x = test_positions(), v = test_velocities();
  Eigen::Matrix3Xd dx(3, 4), dv(3, 4);
  dx << 0.2, -0.1, 0.3, 0.5, -0.6, 0.4, 0.1, -0.2, 0.3, 0.2, -0.5, 0.1;
  dv << -0.3, 0.6, 0.2, -0.1, 0.4, -0.2, 0.5, 0.3, -0.1, 0.2, 0.4, -0.6;
  Eigen::Matrix3Xd jvp(3, 4), fp(3, 4), fm(3, 4);
  dyn.acceleration_derivative(x, v, dx, dv, jvp);
  const double eps = 1e-6;
  dyn.acceleration(x + eps * dx, v + eps * dv, fp);
  dyn.acceleration(x - eps * dx, v - eps * dv, fm);
  const Eigen::Matrix3Xd fd = (fp - fm) / (2.0 * eps);
  EXPECT_LT((jvp - fd).norm(), 1e-7 * fd.norm());
}

// Conservative forces are minus the gradient of the energy: with v = 0 (no damping force) the
// directional derivative of the potential along δ equals −F·δ (central differences, as above).
TEST(Dynamics, ForcesAreMinusEnergyGradient) {
  const Model m = test_model();
  Model conservative = m;
  conservative.viscous_drag = 0.0;
  const Dynamics dyn(conservative);
  const Eigen::Matrix3Xd x = test_positions(), zero = Eigen::Matrix3Xd::Zero(3, 4);
  Eigen::Matrix3Xd delta(3, 4), F(3, 4);
  delta << 0.2, -0.1, 0.3, 0.5, -0.6, 0.4, 0.1, -0.2, 0.3, 0.2, -0.5, 0.1;
  dyn.forces(x, zero, F);
  const double eps = 1e-6;
  const double ep = compute_energy(conservative, State{x + eps * delta, zero, 0, 0}).potential();
  const double em = compute_energy(conservative, State{x - eps * delta, zero, 0, 0}).potential();
  const double dE = (ep - em) / (2.0 * eps);
  const double work = (F.array() * delta.array()).sum();
  EXPECT_NEAR(dE, -work, 1e-7 * std::abs(work));
}

// The symmetric block used by implicit Euler equals the exact Jacobian for a stretched,
// undamped spring, and is symmetric positive semidefinite even when compressed.
TEST(SpringJacobian, StiffnessBlockIsExactWhenStretchedAndDefiniteWhenCompressed) {
  const Spring s{0, 1, 1.0, 30.0, 0.0};
  const Vector3d xi(0.1, 0.2, 0.3), stretched(1.0, 0.9, 0.5), compressed(0.3, 0.4, 0.5);
  const Vector3d w = Vector3d::Zero(), delta(0.3, -0.7, 0.2);
  const auto f1 = forces::spring_frame(xi, stretched, s.rest_length);
  EXPECT_LT((forces::spring_stiffness_block(f1, s) * delta -
             forces::spring_dfdx_times(f1, s, w, delta, true))
                .norm(),
            1e-13);
  const Eigen::Matrix3d K =
      forces::spring_stiffness_block(forces::spring_frame(xi, compressed, 1.0), s);
  EXPECT_LT((K - K.transpose()).norm(), 1e-14);
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(K).eigenvalues().minCoeff(), -1e-12);
}

TEST(Gravitation, InverseSquareAndThirdLaw) {
  Eigen::VectorXd mass(2);
  mass << 3.0, 5.0;
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, 2), F = Eigen::Matrix3Xd::Zero(3, 2);
  x(0, 1) = 2.0;
  forces::add_gravitation_forces(Gravitation{6.674e-11, 0.0}, mass, x, F);
  const double expected = 6.674e-11 * 15.0 / 4.0;
  EXPECT_NEAR(F(0, 0), expected, 1e-15 * expected);  // pulled towards the other body (+x)
  EXPECT_EQ(F(0, 1), -F(0, 0));
}

}  // namespace
}  // namespace ressort
