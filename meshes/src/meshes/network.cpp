#include "ressort/meshes/network.hpp"

#include <algorithm>

namespace ressort::meshes {

std::string_view spring_kind_name(SpringKind kind) {
  switch (kind) {
    case SpringKind::structural:
      return "structural";
    case SpringKind::shear:
      return "shear";
    case SpringKind::bending:
      return "bending";
  }
  return "structural";
}

int Network::spring_count(SpringKind kind) const {
  return static_cast<int>(std::count(kinds.begin(), kinds.end(), kind));
}

Eigen::Matrix3Xd Network::surface_positions(const Eigen::Matrix3Xd& x) const {
  return x * embedding.transpose();
}

}  // namespace ressort::meshes
