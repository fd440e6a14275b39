#pragma once
/// \file
/// "--integrators LIST": a comma-separated list of integrator names, or "all".

#include <string>
#include <vector>

#include "ressort/integrator.hpp"

namespace ressort::cli {

/// The integrators named in `list` ("rk4,leapfrog"; "all" or empty: every integrator), in the
/// order given. Throws std::invalid_argument with a one-line message for an unknown name.
std::vector<Integrator> parse_integrator_list(const std::string& list);

}  // namespace ressort::cli
