#pragma once
// Networks for the comparison tests, built in code, and the scene files they stand in for.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ressort/model.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/state.hpp"

namespace ressort::test {

/// Whether any of `lines` (a mapping's notes, a report's lines) contains `word`.
inline bool mentions(const std::vector<std::string>& lines, const std::string& word) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(word) != std::string::npos; });
}

/// A shipped scene, or nothing (with a GTest skip message from the caller) if the file does not
/// exist yet.
inline std::optional<scene::Scene> shipped_scene(const std::string& file) {
  const std::filesystem::path path = std::filesystem::path(RESSORT_SCENES_DIR) / file;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return scene::load_scene(path);
}

/// The hanging cloth of the issue built in code: an n×n grid (1 m square, n = 32 by default) in
/// the x–y plane, hanging down from its top row, the two top corners pinned, total mass 1 kg,
/// structural and shear springs (k N/m, c N·s/m) at their rest lengths, optionally bending
/// springs of stiffness kb two nodes apart; gravity −9.81 m/s² along y. Starts at rest.
struct Cloth {
  Model model;
  State start;
  explicit Cloth(int n = 32, double k = 1000.0, double c = 0.0, double kb = 0.0) {
    const double a = 1.0 / (n - 1);
    model.mass = Eigen::VectorXd::Constant(n * n, 1.0 / (n * n));
    model.pinned.assign(static_cast<std::size_t>(n * n), false);
    model.pinned[0] = model.pinned[static_cast<std::size_t>(n - 1)] = true;
    model.gravity = Eigen::Vector3d(0, -9.81, 0);
    start.x.resize(3, n * n);
    start.v = Eigen::Matrix3Xd::Zero(3, n * n);
    for (int r = 0; r < n; ++r)
      for (int col = 0; col < n; ++col)
        start.x.col(r * n + col) = Eigen::Vector3d(a * col, -a * r, 0);
    const auto spring = [&](int i, int j, double stiffness) {
      model.springs.push_back({i, j, (start.x.col(j) - start.x.col(i)).norm(), stiffness, c});
    };
    for (int r = 0; r < n; ++r) {
      for (int col = 0; col < n; ++col) {
        const int i = r * n + col;
        if (col + 1 < n) spring(i, i + 1, k);
        if (r + 1 < n) spring(i, i + n, k);
        if (col + 1 < n && r + 1 < n) spring(i, i + n + 1, k);
        if (col > 0 && r + 1 < n) spring(i, i + n - 1, k);
        if (kb > 0.0 && col + 2 < n) spring(i, i + 2, kb);
        if (kb > 0.0 && r + 2 < n) spring(i, i + 2 * n, kb);
      }
    }
  }
};

}  // namespace ressort::test
