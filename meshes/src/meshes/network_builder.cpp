#include "meshes/network_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "meshes/edge_key.hpp"
#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"
#include "ressort/meshes/mesh_error.hpp"

namespace ressort::meshes::detail {

void SpringList::add(int i, int j, SpringKind kind) {
  if (i == j) return;
  ends.emplace_back(std::min(i, j), std::max(i, j));
  kinds.push_back(kind);
}

void SpringList::unique() {
  // The candidates by pair, then by position in the list: the first of each run is the one kept.
  const std::size_t m = ends.size();
  std::vector<std::uint32_t> order(m);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return ends[a] != ends[b] ? ends[a] < ends[b] : a < b;
  });
  std::vector<char> keep(m, 0);
  for (std::size_t r = 0; r < m; ++r)
    if (r == 0 || ends[order[r]] != ends[order[r - 1]]) keep[order[r]] = 1;
  order = {};
  std::size_t kept = 0;
  for (std::size_t s = 0; s < m; ++s) {
    if (!keep[s]) continue;
    ends[kept] = ends[s];
    kinds[kept] = kinds[s];
    ++kept;
  }
  ends.resize(kept);
  kinds.resize(kept);
  unique_count_ = kept;
  sorted_ = {};
}

bool SpringList::has(int i, int j) const {
  if (sorted_.size() != unique_count_) {
    sorted_.reserve(unique_count_);
    for (std::size_t s = 0; s < unique_count_; ++s)
      sorted_.push_back(edge_key(ends[s].first, ends[s].second));
    std::sort(sorted_.begin(), sorted_.end());
  }
  return std::binary_search(sorted_.begin(), sorted_.end(), edge_key(i, j));
}

namespace {

/// The options of a spring kind, or null when the kind is not built.
const SpringKindOptions* kind_options(const NetworkOptions& options, SpringKind kind) {
  const auto& o = kind == SpringKind::structural ? options.structural
                  : kind == SpringKind::shear    ? options.shear
                                                 : options.bending;
  return o ? &*o : nullptr;
}

}  // namespace

void validate_options(const NetworkOptions& options, std::string_view name) {
  for (const SpringKind kind : {SpringKind::structural, SpringKind::shear, SpringKind::bending}) {
    const SpringKindOptions* o = kind_options(options, kind);
    if (o == nullptr) continue;
    const std::string what = std::string(spring_kind_name(kind)) + " springs";
    const bool has_k = o->stiffness != 0.0, has_e = o->modulus != 0.0;
    if (has_k == has_e) {
      fail(name, 0, what + " need exactly one of a stiffness (N/m) and a modulus (Pa)");
    }
    if (!(o->stiffness >= 0.0) || !std::isfinite(o->stiffness)) {
      fail(name, 0, what + ": stiffness must be > 0 N/m, got " + number(o->stiffness));
    }
    if (!(o->modulus >= 0.0) || !std::isfinite(o->modulus)) {
      fail(name, 0, what + ": modulus must be > 0 Pa, got " + number(o->modulus));
    }
    if (!(o->damping >= 0.0) || !std::isfinite(o->damping)) {
      fail(name, 0, what + ": damping must be >= 0 N·s/m, got " + number(o->damping));
    }
  }
  const MassOptions& mass = options.mass;
  if (mass.total && (!(*mass.total > 0.0) || !std::isfinite(*mass.total))) {
    fail(name, 0, "total mass must be > 0 kg, got " + number(*mass.total));
  }
  if (mass.density && (!(*mass.density > 0.0) || !std::isfinite(*mass.density))) {
    fail(name, 0, "density must be > 0, got " + number(*mass.density));
  }
  if (mass.total && mass.density) fail(name, 0, "give a total mass or a density, not both");
  if (!(options.thickness > 0.0) || !std::isfinite(options.thickness)) {
    fail(name, 0, "thickness must be > 0 m, got " + number(options.thickness));
  }
  if (options.lattice_resolution < 1 || options.lattice_resolution > 128) {
    fail(name, 0,
         "lattice resolution must be 1 to 128 cells, got " +
             std::to_string(options.lattice_resolution));
  }
  const Placement& p = options.import.placement;
  if (!(p.scale > 0.0) || !std::isfinite(p.scale) || !(p.units > 0.0) || !std::isfinite(p.units)) {
    fail(name, 0, "scale and units must be > 0");
  }
}

void finish_network(Network& network, SpringList& springs, const Eigen::VectorXd& lumped,
                    double measure, double modulus_volume, const NetworkOptions& options,
                    const std::map<std::string, std::vector<int>>& groups, std::string_view name) {
  Model& model = network.model;
  const auto n = static_cast<int>(network.rest.cols());

  // Masses: lumped weights scaled to the total.
  const double total = options.mass.total     ? *options.mass.total
                       : options.mass.density ? *options.mass.density * measure
                                              : 1.0;
  model.mass = lumped * (total / lumped.sum());

  // Springs of the enabled kinds; the mesh is the rest shape. Reserved: grown by doubling, the
  // springs (32 bytes each) took up to 1.5 times their size while the last copy was made.
  springs.unique();
  int counts[3] = {0, 0, 0};
  for (const SpringKind kind : springs.kinds) ++counts[static_cast<int>(kind)];
  std::size_t enabled = 0;
  for (const SpringKind kind : {SpringKind::structural, SpringKind::shear, SpringKind::bending})
    if (kind_options(options, kind) != nullptr) enabled += counts[static_cast<int>(kind)];
  model.springs.reserve(model.springs.size() + enabled);
  network.kinds.reserve(network.kinds.size() + enabled);
  for (std::size_t s = 0; s < springs.ends.size(); ++s) {
    const SpringKindOptions* o = kind_options(options, springs.kinds[s]);
    if (o == nullptr) continue;
    const auto [i, j] = springs.ends[s];
    Spring spring;
    spring.i = i;
    spring.j = j;
    spring.rest_length = (network.rest.col(j) - network.rest.col(i)).norm();
    // k_e = E V / (n L²): a strain ε along every spring of the kind stores Σ ½ k_e (ε L_e)² =
    // ½ E ε² V, the energy of a bar of modulus E and volume V.
    spring.stiffness = o->modulus > 0.0 ? o->modulus * modulus_volume /
                                              (counts[static_cast<int>(springs.kinds[s])] *
                                               spring.rest_length * spring.rest_length)
                                        : o->stiffness;
    spring.damping = o->damping;
    model.springs.push_back(spring);
    network.kinds.push_back(springs.kinds[s]);
  }

  // Pins.
  const PinOptions& pins = options.pins;
  if (pins.indices.empty() && pins.boxes.empty() && pins.nearest.empty() && pins.groups.empty()) {
    return;
  }
  model.pinned.assign(static_cast<std::size_t>(n), false);
  // The rule's list and position go with the message, so a scene can point at the rule.
  const auto fail_pin = [&](const char* rule, std::size_t k, const std::string& problem,
                            const std::string& fix) {
    try {
      fail(name, 0, problem, fix);
    } catch (const meshes::MeshError& e) {
      throw PinError(e.what(), rule, k);
    }
  };
  for (std::size_t k = 0; k < pins.indices.size(); ++k) {
    const int i = pins.indices[k];
    if (i < 0 || i >= n) {
      fail_pin("indices", k,
               "pin index " + std::to_string(i) + " is out of range, the network has " +
                   std::to_string(n) + " particles",
               "indices count from 0, as `ressort info` numbers them");
    }
    model.pinned[static_cast<std::size_t>(i)] = true;
  }
  for (std::size_t k = 0; k < pins.boxes.size(); ++k) {
    const Eigen::AlignedBox3d& box = pins.boxes[k];
    int inside = 0;
    for (int i = 0; i < n; ++i) {
      if (box.contains(network.rest.col(i))) {
        model.pinned[static_cast<std::size_t>(i)] = true;
        ++inside;
      }
    }
    if (inside == 0) {
      fail_pin("boxes", k,
               "pin box [" + number(box.min().x()) + ", " + number(box.min().y()) + ", " +
                   number(box.min().z()) + "] to [" + number(box.max().x()) + ", " +
                   number(box.max().y()) + ", " + number(box.max().z()) + "] contains no particle",
               "boxes are in scene coordinates (m), after the mesh placement");
    }
  }
  for (const Eigen::Vector3d& point : pins.nearest) {
    Eigen::Index nearest = 0;
    (network.rest.colwise() - point).colwise().squaredNorm().minCoeff(&nearest);
    model.pinned[static_cast<std::size_t>(nearest)] = true;
  }
  for (std::size_t k = 0; k < pins.groups.size(); ++k) {
    const std::string& group = pins.groups[k];
    const auto it = groups.find(group);
    if (it == groups.end()) {
      std::string names;
      for (const auto& [g, members] : groups) names += (names.empty() ? "" : ", ") + g;
      fail_pin("groups", k, "no group named '" + excerpt(group) + "'",
               names.empty() ? "the file has no named groups" : "the groups are: " + names);
    }
    for (const int i : it->second) model.pinned[static_cast<std::size_t>(i)] = true;
  }
}

}  // namespace ressort::meshes::detail
