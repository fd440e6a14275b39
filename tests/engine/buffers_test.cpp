// A body pays only for its integrator's work arrays (engine/README.md §16, "Memory"): the 3×N
// arrays Buffers::prepare allocates for each scheme are exactly those its step reads or writes,
// and switching schemes releases the previous one's.
#include <gtest/gtest.h>

#include <map>

#include "integrators/integrators.hpp"
#include "ressort/integrator.hpp"

namespace ressort {
namespace {

int allocated(const Buffers& b) {
  int count = 0;
  for (const Eigen::Matrix3Xd* m : {&b.a, &b.b, &b.c, &b.d, &b.xs, &b.vs, &b.history, &b.next_a}) {
    if (m->cols() == 0) continue;
    EXPECT_EQ(m->cols(), b.particles);
    ++count;
  }
  return count;
}

TEST(Buffers, EachSchemeHoldsOnlyTheArraysItsStepUses) {
  // Counted from the steps of engine/src/integrators/: a(x, v) alone for the Euler schemes and
  // fast mass-spring; taylor2 adds its derivative; midpoint and Heun a stage (x, v) and its a;
  // rk4 four stage derivatives and a stage (x, v); Störmer–Verlet and leapfrog their history,
  // a(t) and a stage velocity; implicit Euler keeps its own vectors.
  const std::map<Integrator, int> expected{{Integrator::explicit_euler, 1},
                                           {Integrator::semi_implicit_euler, 1},
                                           {Integrator::fast_mass_spring, 1},
                                           {Integrator::taylor2, 2},
                                           {Integrator::midpoint, 4},
                                           {Integrator::heun, 4},
                                           {Integrator::rk4, 6},
                                           {Integrator::stormer_verlet, 3},
                                           {Integrator::leapfrog, 3},
                                           {Integrator::implicit_euler, 0}};
  ASSERT_EQ(expected.size(), all_integrators().size());
  for (const Integrator from : all_integrators()) {
    for (const Integrator to : all_integrators()) {
      Buffers b(17);
      b.prepare(from);
      EXPECT_EQ(allocated(b), expected.at(from)) << integrator_name(from);
      b.history_valid = true;
      b.start_valid = true;
      b.prepare(to);
      EXPECT_EQ(allocated(b), expected.at(to))
          << integrator_name(from) << " to " << integrator_name(to);
      // A history or a first stage only survives where its array does.
      if (b.history.cols() == 0) {
        EXPECT_FALSE(b.history_valid);
      }
      if (b.a.cols() == 0) {
        EXPECT_FALSE(b.start_valid);
      }
    }
  }
}

}  // namespace
}  // namespace ressort
