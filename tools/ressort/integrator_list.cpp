#include "integrator_list.hpp"

#include <sstream>
#include <stdexcept>

namespace ressort::cli {

std::vector<Integrator> parse_integrator_list(const std::string& list) {
  if (list.empty() || list == "all") {
    const auto all = all_integrators();
    return {all.begin(), all.end()};
  }
  std::vector<Integrator> out;
  std::stringstream stream(list);
  for (std::string name; std::getline(stream, name, ',');) {
    const auto integrator = integrator_from_name(name);
    if (!integrator) {
      std::string names;
      for (const Integrator i : all_integrators())
        names += (names.empty() ? "" : ", ") + std::string(integrator_name(i));
      throw std::invalid_argument("--integrators: unknown integrator \"" + name +
                                  "\" (one of: " + names + ", or all)");
    }
    out.push_back(*integrator);
  }
  if (out.empty())
    throw std::invalid_argument("--integrators: the list is empty (e.g. rk4,leapfrog)");
  return out;
}

}  // namespace ressort::cli
