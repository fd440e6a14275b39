#pragma once
/// \file
/// Values that are each finite but whose energies or forces overflow a double (a rest length or
/// position of 1e308): refused before the run, since every output would then hold inf or NaN
/// whatever the blow-up guard's settings (issue 17).

#include <optional>
#include <string>

#include "ressort/body_def.hpp"

namespace ressort::scene::detail {

/// What overflows: the pointer below the body's ("/springs/3", "/particles/1/velocity"), the
/// problem and the fix.
struct Overflow {
  std::string where;    ///< JSON pointer relative to the body
  std::string problem;  ///< what overflows, with the values
  std::string fix;      ///< how to fix it
};

/// Largest initial coordinate (m): the blow-up guard stops every run beyond it
/// (README.md, "Blow-up guard").
constexpr double max_initial_coordinate = 1e10;

/// The first value of `def` whose start energy or force is not finite, or nothing. `mesh`: the
/// particles and springs come from a "mesh" section, so pointers name it.
std::optional<Overflow> find_overflow(const BodyDef& def, bool mesh);

}  // namespace ressort::scene::detail
