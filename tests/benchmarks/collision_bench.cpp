// What collisions within a cloth cost per step (engine/README.md, "Collisions between bodies"):
// an n×n cloth of 1 m folded in half onto itself on a floor — every vertex of the upper layer in
// proximity contact with the lower one — stepped with self-collision on and off. The difference
// is the collision handling's cost, reported per particle and as a multiple of the step without.
// 32² and 64² only: the 128² fold blows up at its crease within 12 ms of simulated time, with or
// without collisions and at h = 5e-5 s or 2.5e-5 s (before its layers touch), so it measures
// nothing yet (engine/README.md §15, "Cost").
// Run: build/bin/collision_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "ressort/ressort.hpp"
#include "world_fixtures.hpp"

namespace {

using namespace ressort;
using Eigen::Vector3d;

// The cloth of world_fixtures.hpp (structural, shear and bending springs), k = 100 N/m,
// c = 0.05 N·s/m, 0.1 kg, folded along x = 0: the half at x > 0 is mirrored over the half at
// x < 0, 2.05 thicknesses above it (thickness: a quarter of the spacing; a tighter crease would
// make its edges shorter than twice the thickness, which add_body refuses), on the floor y = 0;
// stepped 0.05 s so that the upper layer has come to rest on the lower one before timing.
World folded_cloth(int n, bool collide) {
  BodyDef cloth = test::cloth_def(n, 1.0, 0.0, 100.0, 0.05);
  const double spacing = 1.0 / (n - 1), thickness = 0.25 * spacing;
  for (int i = 0; i < cloth.size(); ++i) {
    Vector3d& p = *reinterpret_cast<Vector3d*>(cloth.positions.col(i).data());
    if (p.x() > 0.0)
      p = Vector3d(-p.x(), 2.55 * thickness, p.z());
    else
      p.y() = 0.5 * thickness;
  }
  // Springs at rest in the folded shape: the crease is not a load (at 128² its springs, strained
  // from their flat lengths, would throw the cloth apart in a few steps).
  for (Spring& sp : cloth.springs)
    sp.rest_length = (cloth.positions.col(sp.j) - cloth.positions.col(sp.i)).norm();
  cloth.collision.self = collide;
  cloth.collision.thickness = thickness;
  cloth.collision.surface = {0.3, 0.2, 0.0};
  WorldSettings s;
  s.integrator = Integrator::semi_implicit_euler;
  s.dt = 5e-5;
  World world(s, Vector3d(0, -9.81, 0));
  world.add_collider(Collider{Plane{}, Surface{0.5, 0.4, 0.0}, Vector3d::Zero()});
  world.add_body(cloth);
  for (int k = 0; k < 1000; ++k) world.step();
  return world;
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
  }
}

BENCHMARK_CAPTURE(BM_Folded, self_collision, true)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Folded, no_collision, false)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
