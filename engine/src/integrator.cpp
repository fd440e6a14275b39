#include "ressort/integrator.hpp"

#include <array>

namespace ressort {

namespace {
struct Entry {
  Integrator integrator;
  std::string_view name;
  int order;
};
constexpr std::array<Entry, 10> kTable{{
    {Integrator::explicit_euler, "explicit-euler", 1},
    {Integrator::semi_implicit_euler, "semi-implicit-euler", 1},
    {Integrator::stormer_verlet, "stormer-verlet", 2},
    {Integrator::leapfrog, "leapfrog", 2},
    {Integrator::taylor2, "taylor2", 2},
    {Integrator::midpoint, "midpoint", 2},
    {Integrator::heun, "heun", 2},
    {Integrator::rk4, "rk4", 4},
    {Integrator::implicit_euler, "implicit-euler", 1},
    {Integrator::fast_mass_spring, "fast-mass-spring", 1},
}};
constexpr std::array<Integrator, 10> kAll{
    Integrator::explicit_euler, Integrator::semi_implicit_euler,
    Integrator::stormer_verlet, Integrator::leapfrog,
    Integrator::taylor2,        Integrator::midpoint,
    Integrator::heun,           Integrator::rk4,
    Integrator::implicit_euler, Integrator::fast_mass_spring};
}  // namespace

std::string_view integrator_name(Integrator integrator) {
  return kTable[static_cast<std::size_t>(integrator)].name;
}

std::optional<Integrator> integrator_from_name(std::string_view name) {
  for (const Entry& e : kTable)
    if (e.name == name) return e.integrator;
  return std::nullopt;
}

std::span<const Integrator> all_integrators() { return kAll; }

int integrator_order(Integrator integrator) {
  return kTable[static_cast<std::size_t>(integrator)].order;
}

bool integrator_is_implicit(Integrator integrator) {
  return integrator == Integrator::implicit_euler || integrator == Integrator::fast_mass_spring;
}

}  // namespace ressort
