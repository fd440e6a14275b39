// The sweep's orders (compare/README.md, "Orders"): the mean of log2(err(h) / err(h/2)) over the
// finest four consecutive measured halvings, and the notes that say when that mean is not an
// order of convergence.
#include <gtest/gtest.h>

#include <cmath>

#include "ressort/compare/convergence.hpp"

namespace ressort::compare {
namespace {

// Points of `scheme` at h = 1 ms / 2^k, k = 0..4, with err = c h^p.
std::vector<SweepPoint> sequence(const std::string& scheme, double c, double p) {
  std::vector<SweepPoint> points;
  for (int k = 0; k <= 4; ++k) {
    SweepPoint s;
    s.integrator = scheme;
    s.dt = 1e-3 / std::exp2(k);
    s.err_max = s.err_final = c * std::pow(s.dt, p);
    points.push_back(s);
  }
  return points;
}

// An exact power law gives its exponent (to rounding in the logarithms, 1e-12) and no note.
TEST(ConvergenceOrders, APowerLawGivesItsExponent) {
  const std::vector<ConvergenceOrder> orders = convergence_orders(sequence("rk4", 3e5, 4.0));
  ASSERT_EQ(orders.size(), 1u);
  ASSERT_TRUE(orders[0].order_max.has_value());
  EXPECT_NEAR(*orders[0].order_max, 4.0, 1e-12);
  ASSERT_TRUE(orders[0].order_final.has_value());
  EXPECT_NEAR(*orders[0].order_final, 4.0, 1e-12);
  EXPECT_EQ(orders[0].theory, 4);
  EXPECT_EQ(orders[0].note, "");
}

// An error that stays where it is (fast mass-spring's on jelly_drop.json: 0.33 to 0.32 from
// 1 ms to 62.5 µs) is not an order: the note says the scheme does not converge to the
// reference, whatever the mean of its local ratios.
TEST(ConvergenceOrders, AnErrorThatDoesNotFallWithTheStepIsSaidSo) {
  const std::vector<ConvergenceOrder> orders =
      convergence_orders(sequence("fast-mass-spring", 0.4, 0.03));
  ASSERT_EQ(orders.size(), 1u);
  ASSERT_TRUE(orders[0].order_max.has_value());
  EXPECT_NEAR(*orders[0].order_max, 0.03, 1e-12);
  EXPECT_NE(orders[0].note.find("does not fall with h (order 0.03)"), std::string::npos)
      << orders[0].note;
}

}  // namespace
}  // namespace ressort::compare
