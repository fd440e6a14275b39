#include "ressort/compare/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace ressort::compare {

ErrorNorm make_error_norm(const Model& model, const State& initial,
                          const std::vector<Eigen::Matrix3Xd>& reference) {
  ErrorNorm norm;
  const int n = model.size();
  if (n > 0) {
    const double d = (initial.x.rowwise().maxCoeff() - initial.x.rowwise().minCoeff()).norm();
    norm.diagonal = d > 0.0 ? d : 1.0;
  }
  for (int i = 0; i < n; ++i)
    if (!model.is_pinned(i)) norm.particles.push_back(i);
  if (norm.particles.empty())
    for (int i = 0; i < n; ++i) norm.particles.push_back(i);
  double farthest = -1.0;
  for (int i : norm.particles) {
    double d = 0.0;
    for (const Eigen::Matrix3Xd& x : reference)
      d = std::max(d, (x.col(i) - initial.x.col(i)).norm());
    if (d > farthest) {
      farthest = d;
      norm.tracked = i;
    }
  }
  return norm;
}

double rms_distance(const ErrorNorm& norm, const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  double sum = 0.0;
  for (int i : norm.particles) sum += (a.col(i) - b.col(i)).squaredNorm();
  return norm.particles.empty()
             ? 0.0
             : std::sqrt(sum / static_cast<double>(norm.particles.size())) / norm.diagonal;
}

FrameMetrics measure(const Model& model, const ErrorNorm& norm, const Eigen::Matrix3Xd& x,
                     const Eigen::Matrix3Xd& reference, double t, double energy) {
  FrameMetrics f;
  f.t = t;
  f.rms_error = rms_distance(norm, x, reference);
  for (int i : norm.particles)
    f.max_error = std::max(f.max_error, (x.col(i) - reference.col(i)).norm() / norm.diagonal);
  f.com = (x * model.mass) / model.mass.sum();
  f.tracked = x.col(norm.tracked);
  f.energy = energy;
  return f;
}

}  // namespace ressort::compare
