#include "ressort/compare/intersections.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace ressort::compare {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t,
                                                        CGAL::Box_intersection_d::ID_EXPLICIT>;
struct Triangle {
  Kernel::Triangle_3 shape;
  std::size_t mesh;
  std::array<int, 3> corners;
};
}  // namespace

std::int64_t intersecting_triangle_pairs(std::span<const SurfaceMesh> meshes) {
  std::vector<Triangle> triangles;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Eigen::Matrix3Xd& x = meshes[m].vertices;
    auto point = [&](int v) { return Kernel::Point_3(x(0, v), x(1, v), x(2, v)); };
    for (const auto& t : meshes[m].triangles)
      triangles.push_back({Kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2])), m, t});
  }
  std::vector<Box> boxes;
  boxes.reserve(triangles.size());
  for (std::size_t k = 0; k < triangles.size(); ++k)
    boxes.emplace_back(triangles[k].shape.bbox(), k);

  std::int64_t count = 0;
  auto test = [&](const Box& a, const Box& b) {
    const Triangle& s = triangles[a.handle()];
    const Triangle& t = triangles[b.handle()];
    if (s.mesh == t.mesh) {
      for (int i : s.corners)
        if (std::find(t.corners.begin(), t.corners.end(), i) != t.corners.end()) return;
    }
    if (CGAL::do_intersect(s.shape, t.shape)) ++count;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  return count;
}

}  // namespace ressort::compare
