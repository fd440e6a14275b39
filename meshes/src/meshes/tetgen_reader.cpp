// TetGen's .node/.ele pair (https://wias-berlin.de/software/tetgen/fformats.html): '#' starts a
// comment; the first node's number sets the numbering base (0 or 1) for both files.
#include <limits>

#include "meshes/mesh_file.hpp"
#include "meshes/tet_readers.hpp"
#include "meshes/token_reader.hpp"

namespace ressort::meshes::detail {

TetMesh read_tetgen(const std::filesystem::path& file) {
  std::filesystem::path node_file = file, ele_file = file;
  node_file.replace_extension(".node");
  ele_file.replace_extension(".ele");
  constexpr long long big = std::numeric_limits<int>::max();

  TetMesh mesh;
  TokenReader nodes(node_file, '#');
  const long long n = nodes.count("the number of points", 4);
  nodes.integer("the dimension", 3, 3);
  const long long attributes = nodes.integer("the number of point attributes", 0, 1000);
  const long long markers = nodes.integer("the boundary-marker flag", 0, 1);
  mesh.nodes.resize(3, n);
  long long base = 0;
  for (long long i = 0; i < n; ++i) {
    const long long id = nodes.integer("a point number", 0, big);
    if (i == 0) base = id;
    if (id != base + i)
      nodes.fail("point number " + std::to_string(id) + " out of order, expected " +
                 std::to_string(base + i));
    if (base > 1) nodes.fail("points must be numbered from 0 or 1");
    for (int r = 0; r < 3; ++r) mesh.nodes(r, i) = nodes.real("a coordinate");
    for (long long a = 0; a < attributes + markers; ++a) nodes.next("a point attribute");
  }

  TokenReader eles(ele_file, '#');
  const long long m = eles.count("the number of tetrahedra", 5);
  const long long per = eles.integer("the nodes per tetrahedron (4 or 10)", 4, 10);
  if (per != 4 && per != 10) eles.fail("nodes per tetrahedron must be 4 or 10");
  const long long region = eles.integer("the number of tetrahedron attributes", 0, 1000);
  mesh.tets.reserve(static_cast<std::size_t>(m));
  for (long long t = 0; t < m; ++t) {
    eles.integer("a tetrahedron number", 0, big);
    std::array<int, 4> tet{};
    for (long long k = 0; k < per; ++k) {
      const long long node = eles.integer("a node number", base, base + n - 1);
      if (k < 4) tet[static_cast<std::size_t>(k)] = static_cast<int>(node - base);
    }
    for (long long a = 0; a < region; ++a) eles.next("a tetrahedron attribute");
    mesh.tets.push_back(tet);
  }
  return mesh;
}

}  // namespace ressort::meshes::detail
