#include "ressort/compare/failure_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "text.hpp"

namespace ressort::compare {

namespace {
double diagonal(const Eigen::Matrix3Xd& x) {
  return x.cols() > 0 ? (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm() : 0.0;
}

GuardSettings always_on(GuardSettings settings) {
  settings.enabled = true;
  return settings;
}
}  // namespace

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::ok:
      return "ok";
    case RunStatus::non_finite:
      return "non-finite";
    case RunStatus::out_of_bounds:
      return "out-of-bounds";
    case RunStatus::bbox_growth:
      return "bbox-growth";
    case RunStatus::energy_rise:
      return "energy-rise";
    case RunStatus::interrupted:
      return "interrupted";
  }
  return "?";
}

std::optional<RunStatus> run_status_from_name(std::string_view name) {
  for (const RunStatus s : {RunStatus::ok, RunStatus::non_finite, RunStatus::out_of_bounds,
                            RunStatus::bbox_growth, RunStatus::energy_rise, RunStatus::interrupted})
    if (name == run_status_name(s)) return s;
  return std::nullopt;
}

FailureMonitor::FailureMonitor(const Model& model, const State& initial, const GuardSettings& guard)
    : guard_(model, initial, always_on(guard)), initial_diagonal_(diagonal(initial.x)) {}

bool FailureMonitor::check(const Model& network, const State& s) {
  if (failed()) return false;
  const auto fail = [&](RunStatus code, const std::string& what) {
    status_ = code;
    message_ = detail::format("step %lld (t = %.6g s): %s", static_cast<long long>(s.step), s.t,
                              what.c_str());
    return false;
  };
  const GuardVerdict verdict = guard_.check(network, s);
  switch (verdict.outcome) {
    case StepOutcome::non_finite:
      return fail(
          RunStatus::non_finite,
          detail::format("particle %d has a non-finite position or velocity", verdict.particle));
    case StepOutcome::out_of_bounds:
      return fail(RunStatus::out_of_bounds,
                  detail::format("particle %d is beyond |x| = %g m", verdict.particle,
                                 guard_.settings().max_coordinate));
    case StepOutcome::energy_growth:
    case StepOutcome::ok:
      break;
  }
  // A clamped explosion is caught by its size before its energy.
  const double d = diagonal(s.x);
  if (d > 10.0 * std::max(initial_diagonal_, 1.0)) {
    return fail(
        RunStatus::bbox_growth,
        detail::format("bounding-box diagonal grew from %.3g m to %.3g m", initial_diagonal_, d));
  }
  if (verdict.outcome == StepOutcome::energy_growth) {
    return fail(RunStatus::energy_rise, detail::format("total energy rose from %.6g J to %.6g J",
                                                       guard_.reference_energy(), verdict.energy));
  }
  return true;
}

}  // namespace ressort::compare
