// What collisions within a cloth cost per step (engine/README.md, "Collisions between bodies"):
// an n×n cloth of 1 m folded in half onto itself on a floor — every vertex of the upper layer in
// proximity contact with the lower one — stepped with self-collision on and off. The difference
// is the collision handling's cost, reported per particle and as a multiple of the step without;
// 32², 64² and 128² show how it grows with the particle count.
// Run: build/bin/collision_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <cmath>

#include "ressort/ressort.hpp"
#include "world_fixtures.hpp"

namespace {

using namespace ressort;
using Eigen::Vector3d;

// The cloth of world_fixtures.hpp (structural, shear and bending springs), k = 100 N/m,
// c = 0.05 N·s/m, 0.1 kg, folded: the half at x > 0 is mirrored about x = spacing / 4 over the
// half at x < 0, one thickness above it (thickness: a quarter of the spacing), which lies on the
// floor y = 0;
// the quarter spacing keeps the crease's edges longer than twice the thickness, which add_body
// requires, and puts the upper vertices above the lower triangles' insides. Its
// springs are at rest in that shape, so the upper layer starts at rest on the lower one, every
// vertex at the contact distance, and gravity presses it on: stepped kSettle steps before timing,
// so that the warm start holds every contact's impulses (resting contact, the common case in a
// game; "touching" reports the share of the upper layer's particles with a contact force). One
// step for every n, h = 2e-5 s: below the damped stable step of the 128² cloth, 2.35e-5 s (its
// particles of 6 mg make c/m = 8,200 /s; engine/README.md §6.1).
constexpr int kSettle = 200;

World folded_cloth(int n, bool collide) {
  BodyDef cloth = test::cloth_def(n, 1.0, 0.0, 100.0, 0.05);
  const double spacing = 1.0 / (n - 1), thickness = 0.25 * spacing;
  for (int i = 0; i < cloth.size(); ++i) {
    Vector3d& p = *reinterpret_cast<Vector3d*>(cloth.positions.col(i).data());
    if (p.x() > 0.0)
      p = Vector3d(0.5 * spacing - p.x(), thickness, p.z());
    else
      p.y() = 0.0;
  }
  for (Spring& sp : cloth.springs)
    sp.rest_length = (cloth.positions.col(sp.j) - cloth.positions.col(sp.i)).norm();
  cloth.collision.self = collide;
  cloth.collision.thickness = thickness;
  cloth.collision.surface = {0.3, 0.2, 0.0};
  WorldSettings s;
  s.integrator = Integrator::semi_implicit_euler;
  s.dt = 2e-5;
  World world(s, Vector3d(0, -9.81, 0));
  world.add_collider(Collider{Plane{}, Surface{0.5, 0.4, 0.0}, Vector3d::Zero()});
  world.add_body(cloth);
  for (int k = 0; k < kSettle; ++k) world.step();
  return world;
}

// The share of the upper layer's particles (x < 0, above the lower layer) with a contact force.
double touching(const World& world, double thickness) {
  const BodyId body = world.bodies().front();
  const Eigen::Matrix3Xd& x = world.state(body).x;
  const Eigen::Matrix3Xd& f = world.contact_forces(body);
  int upper = 0, touch = 0;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    if (x(1, i) < 0.5 * thickness) continue;  // the lower layer, on the floor
    ++upper;
    if (f.col(i).squaredNorm() > 0.0) ++touch;
  }
  return upper > 0 ? static_cast<double>(touch) / upper : 0.0;
}

void BM_Folded(benchmark::State& st, bool collide) {
  const int n = static_cast<int>(st.range(0));
  World world = folded_cloth(n, collide);
  const CollisionStats before = world.collision_stats();
  for (auto _ : st) {
    if (!world.step().ok()) {
      st.SkipWithError(world.status().message().c_str());
      break;
    }
  }
  const double particles = static_cast<double>(n) * n;
  // Seconds per particle per step ("n" prefix: ns per particle per step).
  st.counters["per_particle"] = benchmark::Counter(
      particles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  if (collide) {
    const CollisionStats& c = world.collision_stats();
    const double steps = static_cast<double>(st.iterations());
    st.counters["proximity_per_step"] = static_cast<double>(c.proximity - before.proximity) / steps;
    st.counters["ccd_per_step"] = static_cast<double>(c.ccd - before.ccd) / steps;
    st.counters["sweeps_per_step"] =
        static_cast<double>(c.contact_sweeps - before.contact_sweeps) / steps;
    st.counters["touching"] = touching(world, 0.25 / (n - 1));
  }
}

BENCHMARK_CAPTURE(BM_Folded, self_collision, true)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Folded, no_collision, false)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
