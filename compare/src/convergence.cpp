#include "ressort/compare/convergence.hpp"

#include <algorithm>
#include <cmath>

#include "ressort/integrator.hpp"
#include "text.hpp"

namespace ressort::compare {

std::optional<int> theoretical_order(const std::string& integrator) {
  if (integrator.rfind("bullet:", 0) == 0 || integrator == kImplicitPredictedName) return 1;
  if (const auto i = integrator_from_name(integrator)) return integrator_order(*i);
  return std::nullopt;
}

std::vector<ConvergenceOrder> convergence_orders(const std::vector<SweepPoint>& points) {
  std::vector<std::string> names;
  for (const SweepPoint& p : points)
    if (std::find(names.begin(), names.end(), p.integrator) == names.end())
      names.push_back(p.integrator);

  std::vector<ConvergenceOrder> orders;
  for (const std::string& name : names) {
    ConvergenceOrder o;
    o.integrator = name;
    o.theory = theoretical_order(name).value_or(0);
    std::vector<const SweepPoint*> measured;
    for (const SweepPoint& p : points)
      if (p.integrator == name && is_measured(p)) measured.push_back(&p);
    std::sort(measured.begin(), measured.end(),
              [](const SweepPoint* a, const SweepPoint* b) { return a->dt > b->dt; });
    const auto halves = [](const SweepPoint* a, const SweepPoint* b) {
      return std::abs(a->dt / 2.0 - b->dt) <= 1e-9 * b->dt;
    };
    // The finest chain of consecutive halvings that has enough of them.
    std::size_t end = measured.size(), best_begin = 0, best_end = 0;
    while (end > 0) {
      std::size_t begin = end - 1;
      while (begin > 0 && halves(measured[begin - 1], measured[begin])) --begin;
      if (end - begin > static_cast<std::size_t>(kOrderHalvings)) {
        best_begin = end - kOrderHalvings - 1;
        best_end = end;
        break;
      }
      end = begin;
    }
    if (best_end == 0) {
      std::size_t longest = 0;
      for (std::size_t b = 0, e = 0; b < measured.size(); b = e) {
        for (e = b + 1; e < measured.size() && halves(measured[e - 1], measured[e]); ++e) {
        }
        longest = std::max(longest, e - b - 1);
      }
      o.halvings = static_cast<int>(longest);
      o.note = detail::format(
          "fewer than %d consecutive halvings measured (%zu): the other points are unstable or "
          "below the reference's accuracy or at round-off",
          kOrderHalvings, longest);
      orders.push_back(o);
      continue;
    }
    double final_sum = 0.0, max_sum = 0.0, lowest = INFINITY, highest = -INFINITY;
    bool final_ok = true;
    for (std::size_t k = best_begin; k + 1 < best_end; ++k) {
      const SweepPoint& a = *measured[k];
      const SweepPoint& b = *measured[k + 1];
      const double local = std::log2(*a.err_max / *b.err_max);
      max_sum += local;
      lowest = std::min(lowest, local);
      highest = std::max(highest, local);
      if (*a.err_final > 0.0 && *b.err_final > 0.0) {
        final_sum += std::log2(*a.err_final / *b.err_final);
      } else {
        final_ok = false;
      }
    }
    o.halvings = kOrderHalvings;
    o.order_max = max_sum / kOrderHalvings;
    if (final_ok) o.order_final = final_sum / kOrderHalvings;
    o.dt_max = measured[best_begin]->dt;
    o.dt_min = measured[best_end - 1]->dt;
    // Local orders that disagree by more than half an order: the coarsest pairs are outside the
    // asymptotic regime (typically a step near the stability limit). The mean is still
    // reported; a sweep with more halvings measures the order.
    if (highest - lowest > 0.5)
      o.note = detail::format(
          "local orders from %.2f to %.2f: not yet asymptotic at the coarsest steps (add "
          "halvings)",
          lowest, highest);
    // An error that does not fall with h: the scheme does not converge to the reference's
    // solution. Fast mass-spring on a scene with spring damping is the known case: its damping
    // is isotropic, another equation (engine/README.md §3.11; jelly_drop: err_max 0.32 at every
    // step from 1 ms to 62.5 µs).
    if (*o.order_max < 0.5)
      o.note = detail::format(
          "the error does not fall with h (order %.2f): this scheme does not converge to the "
          "reference's solution (fast-mass-spring damps springs isotropically, engine/README.md "
          "§3.11)",
          *o.order_max);
    orders.push_back(o);
  }
  return orders;
}

}  // namespace ressort::compare
