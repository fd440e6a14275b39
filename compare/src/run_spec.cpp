#include "ressort/compare/run_spec.hpp"

#include <algorithm>

#include "text.hpp"

namespace ressort::compare {

namespace {

/// Splits at commas; empty elements are kept (and rejected by the callers).
std::vector<std::string> split(std::string_view list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = list.find(',', start);
    out.emplace_back(list.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string integrator_names() {
  std::string names;
  for (Integrator i : all_integrators()) names += std::string(integrator_name(i)) + ", ";
  return names + std::string(kImplicitPredictedName);
}

}  // namespace

std::string RunSpec::engine_name() const {
  return engine == Engine::ressort ? "ressort" : "bullet";
}

std::string RunSpec::scheme_name() const {
  if (engine == Engine::bullet) return std::string(bullet_mode_name(bullet));
  if (integrator == Integrator::implicit_euler &&
      linearization == ImplicitLinearization::predicted_position) {
    return std::string(kImplicitPredictedName);
  }
  return std::string(integrator_name(integrator));
}

std::optional<std::vector<RunSpec>> parse_integrator_list(std::string_view list,
                                                          std::string& error) {
  std::vector<RunSpec> runs;
  for (const std::string& name : split(list)) {
    RunSpec r;
    if (name == kImplicitPredictedName) {
      r.integrator = Integrator::implicit_euler;
      r.linearization = ImplicitLinearization::predicted_position;
    } else if (const auto i = integrator_from_name(name)) {
      r.integrator = *i;
    } else {
      error = detail::format(
          "--integrators: unknown integrator \"%s\" in \"%.*s\" (a comma-separated list of: "
          "%s)",
          name.c_str(), static_cast<int>(list.size()), list.data(), integrator_names().c_str());
      return std::nullopt;
    }
    if (std::any_of(runs.begin(), runs.end(), [&](const RunSpec& o) { return o.id() == r.id(); })) {
      error = detail::format("--integrators: \"%s\" is listed twice in \"%.*s\"", name.c_str(),
                             static_cast<int>(list.size()), list.data());
      return std::nullopt;
    }
    runs.push_back(r);
  }
  return runs;
}

std::optional<std::vector<RunSpec>> parse_bullet_list(std::string_view list, std::string& error) {
  std::vector<RunSpec> runs;
  if (list == "none") return runs;
  for (const std::string& name : split(list)) {
    const auto mode = bullet_mode_from_name(name);
    if (!mode) {
      error = detail::format(
          "--bullet: unknown mode \"%s\" in \"%.*s\" (a comma-separated list of: "
          "deformable-implicit, deformable-explicit, classic; or none)",
          name.c_str(), static_cast<int>(list.size()), list.data());
      return std::nullopt;
    }
    RunSpec r;
    r.engine = Engine::bullet;
    r.bullet = *mode;
    if (std::any_of(runs.begin(), runs.end(), [&](const RunSpec& o) { return o.id() == r.id(); })) {
      error = detail::format("--bullet: \"%s\" is listed twice in \"%.*s\"", name.c_str(),
                             static_cast<int>(list.size()), list.data());
      return std::nullopt;
    }
    runs.push_back(r);
  }
  return runs;
}

}  // namespace ressort::compare
