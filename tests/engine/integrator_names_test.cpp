#include <gtest/gtest.h>

#include <set>
#include <string>

#include "ressort/integrator.hpp"

namespace ressort {

TEST(IntegratorNames, EveryNameRoundTripsAndIsUnique) {
  std::set<std::string> names;
  for (Integrator i : all_integrators()) {
    const std::string_view name = integrator_name(i);
    EXPECT_EQ(integrator_from_name(name), i) << name;
    names.emplace(name);
  }
  EXPECT_EQ(names, (std::set<std::string>{"explicit-euler", "semi-implicit-euler", "stormer-verlet",
                                          "leapfrog", "taylor2", "midpoint", "heun", "rk4",
                                          "implicit-euler", "fast-mass-spring"}));
}

TEST(IntegratorNames, UnknownNameIsRejected) {
  EXPECT_FALSE(integrator_from_name("euler"));
  EXPECT_FALSE(integrator_from_name(""));
  EXPECT_FALSE(integrator_from_name("RK4"));
}

TEST(IntegratorNames, OrdersAreThoseOfPhysicsMd) {
  EXPECT_EQ(integrator_order(Integrator::explicit_euler), 1);
  EXPECT_EQ(integrator_order(Integrator::semi_implicit_euler), 1);
  EXPECT_EQ(integrator_order(Integrator::implicit_euler), 1);
  EXPECT_EQ(integrator_order(Integrator::stormer_verlet), 2);
  EXPECT_EQ(integrator_order(Integrator::leapfrog), 2);
  EXPECT_EQ(integrator_order(Integrator::taylor2), 2);
  EXPECT_EQ(integrator_order(Integrator::midpoint), 2);
  EXPECT_EQ(integrator_order(Integrator::heun), 2);
  EXPECT_EQ(integrator_order(Integrator::rk4), 4);
  EXPECT_EQ(integrator_order(Integrator::fast_mass_spring), 1);  // backward Euler's
}

}  // namespace ressort
