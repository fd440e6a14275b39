// Wind (engine/README.md, "Wind"): the force on one triangle against the drag-and-lift formula
// of wind.hpp written out here from the angle θ between the flow and the normal, measured both
// from wind_force() and from the first semi-implicit Euler step of a free triangle in a World;
// then a flag on a pole that streams out in a 10 m/s wind and hangs without one.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <string>

#include "networks.hpp"

namespace ressort {
namespace {

constexpr double kPi = std::numbers::pi;

// --- one triangle ---------------------------------------------------------------------------

// A triangle in its own frame: in the plane z = 0, normal +z, area ½ · 0.6 · 0.5 = 0.15 m².
const Eigen::Vector3d kA(0.0, 0.0, 0.0), kB(0.6, 0.0, 0.0), kC(0.2, 0.5, 0.0);
constexpr double kArea = 0.15;
// An in-plane direction t̂ for the tangential part of the flow.
const Eigen::Vector3d kTangent(std::cos(0.4), std::sin(0.4), 0.0);

// Air velocity relative to the triangle, in its frame: speed U at θ from the normal, on the
// side `side` (+1: the flow goes along +z, −1: along −z, so the downstream normal is side · ẑ).
Eigen::Vector3d relative_flow(double U, double theta, int side) {
  return U * (std::sin(theta) * kTangent + side * std::cos(theta) * Eigen::Vector3d::UnitZ());
}

// wind.hpp's force written out in the triangle's frame with q = ½ ρ, cos θ and sin θ known:
//   drag  ½ ρ C_d A cos θ |u| u,
//   lift  ½ ρ C_l A cos θ |u|² (n̂ − cos θ û), and n̂ − cos θ û = sin θ (side · sin θ ẑ − cos θ t̂)
// (n̂ = side · ẑ, û = sin θ t̂ + side · cos θ ẑ).
Eigen::Vector3d expected_force(double U, double theta, int side, double rho,
                               const Aerodynamics& aero) {
  const double q = 0.5 * rho, c = std::cos(theta), s = std::sin(theta);
  const Eigen::Vector3d drag = q * aero.drag * kArea * c * U * relative_flow(U, theta, side);
  const Eigen::Vector3d lift =
      q * aero.lift * kArea * c * U * U * s * (side * s * Eigen::Vector3d::UnitZ() - c * kTangent);
  return drag + lift;
}

// The placement of the triangle in the world: a generic rotation and an offset.
const Eigen::Matrix3d kRotation =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
const Eigen::Vector3d kOffset(1.0, 2.0, -3.0);

const Aerodynamics kAero{1.1, 0.7};  // not the defaults, so the body's coefficients are used
constexpr double kRho = 1.25, kSpeed = 8.0;
// θ from face-on to edge-on, in degrees; 90 is edge-on (zero force).
const double kAnglesDeg[] = {0.0, 10.0, 30.0, 45.0, 60.0, 75.0, 89.0, 90.0};

// Relative error of `got` against `want`, or against 1% of q A U² max(C) where the force nearly
// vanishes (edge-on, θ = 90°: cos θ is then round-off, ~6e-17, in both computations).
double relative_error(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  const double scale = 0.5 * kRho * kArea * kSpeed * kSpeed * std::max(kAero.drag, kAero.lift);
  return (got - want).norm() / std::max(want.norm(), 1e-2 * scale);
}

TEST(Wind, TriangleForceIsTheDragAndLiftFormula) {
  const Eigen::Vector3d moving(0.3, -0.2, 0.1);  // a triangle velocity, m/s
  for (const double deg : kAnglesDeg) {
    for (const int side : {1, -1}) {
      const double theta = deg * kPi / 180.0;
      const Eigen::Vector3d want = kRotation * expected_force(kSpeed, theta, side, kRho, kAero);
      const Eigen::Vector3d a = kOffset + kRotation * kA, b = kOffset + kRotation * kB,
                            c = kOffset + kRotation * kC;
      for (const Eigen::Vector3d& vt : {Eigen::Vector3d::Zero().eval(), moving}) {
        const Wind wind{vt + kRotation * relative_flow(kSpeed, theta, side), kRho};
        const Eigen::Vector3d got = wind_force(a, b, c, vt, wind, kAero);
        EXPECT_LE(relative_error(got, want), 1e-12) << deg << "° side " << side;
        // The winding does not matter: the normal is turned downstream.
        EXPECT_LE(relative_error(wind_force(a, c, b, vt, wind, kAero), want), 1e-12) << deg;
        // Downstream, and the lift is across the flow: F · û = drag · û.
        const Eigen::Vector3d u_hat = (wind.velocity - vt).normalized();
        EXPECT_GE(got.dot(u_hat), 0.0);
        EXPECT_NEAR(got.dot(u_hat),
                    0.5 * kRho * kAero.drag * kArea * std::cos(theta) * kSpeed * kSpeed,
                    1e-12 * 0.5 * kRho * kArea * kSpeed * kSpeed);
      }
    }
  }
  // Zero for still air relative to the triangle, no air, or a degenerate triangle.
  const Wind wind{Eigen::Vector3d(1.0, 2.0, 3.0), kRho};
  EXPECT_EQ(wind_force(kA, kB, kC, wind.velocity, wind, kAero), Eigen::Vector3d::Zero());
  EXPECT_EQ(wind_force(kA, kB, kC, Eigen::Vector3d::Zero(), Wind{wind.velocity, 0.0}, kAero),
            Eigen::Vector3d::Zero());
  EXPECT_EQ(wind_force(kA, kB, 2.0 * kB, Eigen::Vector3d::Zero(), wind, kAero),
            Eigen::Vector3d::Zero());
}

// In a World, each corner of a free triangle gets a third of the force: semi-implicit Euler's
// first step gives v₁ = v₀ + h F_i / m_i, so F_i = m_i (v₁ − v₀) / h (no gravity, no springs).
TEST(Wind, EachCornerOfAFreeTriangleGetsAThirdOfTheForceInAWorld) {
  const Eigen::Vector3d moving(0.3, -0.2, 0.1);
  const Eigen::Vector3d masses(0.01, 0.02, 0.04);
  const double h = 1e-3;
  for (const double deg : kAnglesDeg) {
    for (const int side : {1, -1}) {
      for (const Eigen::Vector3d& vt : {Eigen::Vector3d::Zero().eval(), moving}) {
        const double theta = deg * kPi / 180.0;
        BodyDef def;
        def.positions.resize(3, 3);
        def.positions << kA, kB, kC;
        def.positions = (kRotation * def.positions).colwise() + kOffset;
        def.velocities = vt.replicate(1, 3);
        def.masses = masses;
        def.triangles = {{0, 1, 2}};
        def.aerodynamics = kAero;
        WorldSettings settings;
        settings.dt = h;
        // The guard stays on: its energy scale includes the wind's dynamic pressure, so the
        // first windy step of a body at rest without gravity is not taken for a blow-up.
        World world(settings, std::nullopt);
        const BodyId id = world.add_body(def);
        world.set_wind(Wind{vt + kRotation * relative_flow(kSpeed, theta, side), kRho});
        ASSERT_TRUE(world.step().ok()) << world.status().message();
        const Eigen::Vector3d third =
            kRotation * expected_force(kSpeed, theta, side, kRho, kAero) / 3.0;
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector3d F = masses[i] * (world.state(id).v.col(i) - vt) / h;
          EXPECT_LE(relative_error(F, third), 1e-12) << deg << "° side " << side << " corner " << i;
        }
      }
    }
  }
}

// --- a flag ---------------------------------------------------------------------------------

// 16 × 12 particles, 1 m (the fly, along +x) × 0.75 m (the hoist, along z), 0.1 kg. The hoist is
// pinned along a horizontal pole on the z axis, across the wind (+x) and across gravity (−y), so
// the flag is a flap: without wind it hangs straight down from the pole. (Pinned along a
// vertical pole it would not hang: it is then a cantilever in its own plane, held by its shear
// springs, 3.7° below horizontal after 4 s without wind; the wind only turns it edge-on, where
// this model, which has no skin friction, exerts no force.) It starts horizontal, along the flow
// (edge-on: no wind force), and falls.
constexpr int kFly = 16, kHoist = 12;
constexpr double kFlagFrame = 1.0 / 60.0, kFlagStep = 1.0 / 600.0;

BodyDef flag() {
  BodyDef def = test::cloth_body(kFly, kHoist, Eigen::Vector3d(0.0, 0.0, -0.375),
                                 Eigen::Vector3d(1.0 / (kFly - 1), 0.0, 0.0),
                                 Eigen::Vector3d(0.0, 0.0, 0.75 / (kHoist - 1)), 0.1,
                                 /*k=*/20.0, /*c=*/0.002, /*bending=*/true);
  for (int r = 0; r < kHoist; ++r) def.pins.push_back(r * kFly);  // column 0: the pole
  // Still-air damping of the swing (rate ν/m ≈ 1.9 /s), the same with and without wind.
  def.viscous_drag = 1e-3;
  return def;
}

struct FlagAngles {
  double below_horizontal = 0.0;  ///< mean over the last second, degrees
  double from_wind = 0.0;         ///< mean over the last second, degrees
  double min_below = 1e300, max_below = -1e300;
};

// Steps the flag for 4 s of 60 Hz frames (h = 1/600 s, semi-implicit Euler) and averages, over
// the frames of the last second and the 12 rows, the direction from the pole to the free edge
// (column 15): its angle below the horizontal and its angle from the wind direction +x.
FlagAngles fly(std::optional<Wind> wind) {
  WorldSettings settings;
  settings.integrator = Integrator::semi_implicit_euler;
  settings.dt = kFlagStep;
  settings.max_substeps = 10;
  World world(settings, Eigen::Vector3d(0.0, -9.81, 0.0));
  const BodyDef def = flag();
  const BodyId id = world.add_body(def);
  world.set_wind(wind);
  FlagAngles out;
  int samples = 0;
  for (int frame = 0; frame < 240; ++frame) {
    const FrameReport& report = world.step(kFlagFrame);
    EXPECT_EQ(report.substeps, 10);
    EXPECT_EQ(report.dropped_time, 0.0);
    EXPECT_FALSE(report.refused) << world.status().message();
    if (frame < 180) continue;
    const Eigen::Matrix3Xd& x = world.state(id).x;
    for (int r = 0; r < kHoist; ++r) {
      const Eigen::Vector3d d = x.col(r * kFly + kFly - 1) - x.col(r * kFly);
      const double below = std::atan2(-d.y(), std::hypot(d.x(), d.z())) * 180.0 / kPi;
      out.below_horizontal += below;
      out.from_wind += std::acos(d.x() / d.norm()) * 180.0 / kPi;
      out.min_below = std::min(out.min_below, below);
      out.max_below = std::max(out.max_below, below);
      ++samples;
    }
  }
  out.below_horizontal /= samples;
  out.from_wind /= samples;
  EXPECT_EQ(world.step_count(), 2400);
  return out;
}

// Force balance of a rigid flap of area A and weight W hanging at α below the flow: the normal
// sees cos θ = sin α, drag q A C_d sin α along the flow (moment arm ½ L sin α about the pole),
// lift q A C_l sin α cos α upward (arm ½ L cos α) against the weight's moment ½ L W cos α:
//   W cos α = q A sin α (C_d sin α + C_l cos² α),  q = ½ ρ U² = 60 Pa, q A = 45 N ≫ W = 0.98 N,
// so α ≈ 2.3° (C_d = 1, C_l = 0.5; 8.5° with drag alone). The cloth is not rigid, hence the
// generous bound of 30°.
TEST(Flag, StreamsOutInTheWindAndHangsWithout) {
  const FlagAngles windy = fly(Wind{Eigen::Vector3d(10.0, 0.0, 0.0), 1.2});
  const FlagAngles still = fly(std::nullopt);
  std::cout << "flag, wind 10 m/s: free edge " << windy.below_horizontal
            << " deg below horizontal (range " << windy.min_below << " .. " << windy.max_below
            << "), " << windy.from_wind << " deg from the wind\n"
            << "flag, no wind: free edge " << still.below_horizontal
            << " deg below horizontal (range " << still.min_below << " .. " << still.max_below
            << ")\n";
  RecordProperty("wind_below_horizontal_deg", std::to_string(windy.below_horizontal));
  RecordProperty("wind_from_wind_deg", std::to_string(windy.from_wind));
  RecordProperty("still_below_horizontal_deg", std::to_string(still.below_horizontal));
  EXPECT_LT(windy.from_wind, 30.0);
  EXPECT_LT(std::abs(windy.below_horizontal), 30.0);
  EXPECT_GT(still.below_horizontal, 60.0);
}

}  // namespace
}  // namespace ressort
