#include "meshes/weld.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace ressort::meshes::detail {

namespace {

/// Hash of a cell (or of an exact position's bits).
struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const std::int64_t v : c) {
      h ^= static_cast<std::uint64_t>(v);
      h *= 0x100000001b3ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

/// Cell → the last particle founded in it; the earlier ones are chained by Weld's `earlier`
/// (a vector of founders per cell was one more small block per particle).
using CellMap = std::unordered_map<std::array<std::int64_t, 3>, int, CellHash>;

/// The bits of a coordinate, with −0 folded onto +0 so they weld.
std::int64_t bits(double v) {
  v += 0.0;  // −0 + 0 = +0
  std::int64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

Weld weld_positions(const Eigen::Matrix3Xd& positions, double tolerance) {
  const auto n = static_cast<int>(positions.cols());
  Weld weld;
  weld.particle_of.resize(static_cast<std::size_t>(n));
  CellMap cells;
  cells.reserve(static_cast<std::size_t>(n));
  std::vector<int> earlier;  // per particle: the particle founded before it in its cell, or -1

  // A tolerance below the spacing of doubles at these coordinates is no tolerance (and cells
  // of that size would overflow the 64-bit cell indices): weld exact positions only.
  const double reach = n > 0 ? positions.cwiseAbs().maxCoeff() : 0.0;
  if (tolerance <= 0.0 || tolerance * 1e15 < reach) {
    for (int i = 0; i < n; ++i) {
      const auto p = positions.col(i);
      const auto [it, founded] = cells.try_emplace({bits(p.x()), bits(p.y()), bits(p.z())},
                                                   static_cast<int>(weld.first_input.size()));
      if (founded) weld.first_input.push_back(i);
      weld.particle_of[static_cast<std::size_t>(i)] = it->second;
    }
    return weld;
  }

  const double tol2 = tolerance * tolerance;
  for (int i = 0; i < n; ++i) {
    const auto p = positions.col(i);
    const std::array<std::int64_t, 3> cell = {
        static_cast<std::int64_t>(std::floor(p.x() / tolerance)),
        static_cast<std::int64_t>(std::floor(p.y() / tolerance)),
        static_cast<std::int64_t>(std::floor(p.z() / tolerance))};
    // A founder within the tolerance lies in this cell or one of its 26 neighbours; among them
    // the earliest founder wins, so the result does not depend on the hash order.
    int found = -1;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (it == cells.end()) continue;
          for (int particle = it->second; particle >= 0;
               particle = earlier[static_cast<std::size_t>(particle)]) {
            const int founder = weld.first_input[static_cast<std::size_t>(particle)];
            if ((positions.col(founder) - p).squaredNorm() <= tol2 &&
                (found < 0 || particle < found)) {
              found = particle;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(weld.first_input.size());
      weld.first_input.push_back(i);
      const auto it = cells.try_emplace(cell, -1).first;
      earlier.push_back(it->second);
      it->second = found;
    }
    weld.particle_of[static_cast<std::size_t>(i)] = found;
  }
  return weld;
}

}  // namespace ressort::meshes::detail
