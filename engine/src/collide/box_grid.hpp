#pragma once
// Broad phase: a uniform grid over axis-aligned boxes, stored as a sorted list of (cell, box)
// entries — a spatial hash without hash collisions (Teschner et al. 2003, "Optimized spatial
// hashing for collision detection of deformable objects", with the hash replaced by the cell's
// exact 63-bit key). Rebuilt every step in O(n log n); its arrays keep their capacity, so after
// the first step it allocates nothing unless the boxes cover more cells than before.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace ressort::collide {

/// An axis-aligned box, m.
struct Aabb {
  Eigen::Vector3d lo, hi;
  bool overlaps(const Aabb& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
};

class BoxGrid {
 public:
  /// Cells of side `cell` (m, > 0) over `boxes`; box k is entered in every cell it overlaps.
  void build(const std::vector<Aabb>& boxes, double cell) {
    inv_cell_ = 1.0 / cell;
    entries_.clear();
    lo_.resize(boxes.size());
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const Cell lo = cell_of(boxes[k].lo), hi = cell_of(boxes[k].hi);
      lo_[k] = lo;
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
          for (std::int64_t l = lo[2]; l <= hi[2]; ++l)
            entries_.push_back({key({i, j, l}), static_cast<std::uint32_t>(k)});
    }
    std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
      return a.key != b.key ? a.key < b.key : a.box < b.box;
    });
  }

  /// Calls f(k) once for each entered box k that overlaps `box`: in the cell where their overlap
  /// starts (its lowest corner's cell, the larger of the two boxes' lowest cells), so that a
  /// pair found through several shared cells is reported once.
  template <class F>
  void query(const Aabb& box, const std::vector<Aabb>& boxes, F&& f) const {
    const Cell lo = cell_of(box.lo), hi = cell_of(box.hi);
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t l = lo[2]; l <= hi[2]; ++l) {
          const std::uint64_t here = key({i, j, l});
          auto it = std::lower_bound(entries_.begin(), entries_.end(), here,
                                     [](const Entry& e, std::uint64_t k) { return e.key < k; });
          for (; it != entries_.end() && it->key == here; ++it) {
            const Cell& other = lo_[it->box];
            if (std::max(lo[0], other[0]) != i || std::max(lo[1], other[1]) != j ||
                std::max(lo[2], other[2]) != l)
              continue;
            if (!box.overlaps(boxes[it->box])) continue;
            f(it->box);
          }
        }
  }

 private:
  using Cell = std::array<std::int64_t, 3>;
  struct Entry {
    std::uint64_t key;
    std::uint32_t box;
  };
  // Cell coordinates clamped to ±2^20 cells: far cells merge into the border ones, which only
  // adds candidates (the overlap test still decides), never loses one.
  Cell cell_of(const Eigen::Vector3d& x) const {
    Cell c{};
    for (int k = 0; k < 3; ++k) {
      const double v = std::floor(x[k] * inv_cell_);
      c[static_cast<std::size_t>(k)] =
          static_cast<std::int64_t>(std::clamp(v, -double(kRange), double(kRange - 1)));
    }
    return c;
  }
  static std::uint64_t key(const Cell& c) {
    auto bits = [](std::int64_t v) { return static_cast<std::uint64_t>(v + kRange); };
    return bits(c[0]) << 42 | bits(c[1]) << 21 | bits(c[2]);
  }
  static constexpr std::int64_t kRange = std::int64_t{1} << 20;
  double inv_cell_ = 1.0;
  std::vector<Entry> entries_;
  std::vector<Cell> lo_;  // each box's lowest cell
};

}  // namespace ressort::collide
