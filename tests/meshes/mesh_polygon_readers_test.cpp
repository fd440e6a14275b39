// The project's own PLY and OFF readers (meshes/README.md, "No file crashes or hangs the
// loader") and the Medit tet reader: good files give the same surface as the OBJ of the same
// cube; the bad ones are in the catalogue tests/bad_inputs/.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include "mesh_test_support.hpp"
#include "ressort/meshes/import.hpp"
#include "ressort/meshes/tet_mesh.hpp"

namespace {

using namespace ressort::meshes;
using mesh_test::TempDir;

// A unit cube: 8 corners (x slowest), 6 outward quads, 0-based.
const char* const cube_vertices = "0 0 0\n0 0 1\n0 1 0\n0 1 1\n1 0 0\n1 0 1\n1 1 0\n1 1 1\n";
const char* const cube_faces = "4 0 2 6 4\n4 1 5 7 3\n4 0 4 5 1\n4 2 3 7 6\n4 0 1 3 2\n4 4 6 7 5\n";
const char* const ply_header =
    "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 6\nproperty list uchar int vertex_indices\nend_header\n";

void expect_cube(const Surface& s) {
  EXPECT_EQ(s.positions.cols(), 8);
  EXPECT_EQ(s.triangles.size(), 12u);
  EXPECT_EQ(s.quads.size(), 6u);  // fan-triangulated quads are recognized as quads
  EXPECT_EQ(s.positions.rowwise().maxCoeff(), Eigen::Vector3d(1, 1, 1));
}

TEST(PolygonReaders, AsciiPly) {
  TempDir dir;
  expect_cube(
      import_surface(dir.write("c.ply", std::string("ply\nformat ascii 1.0\ncomment a cube\n") +
                                            ply_header + cube_vertices + cube_faces)));
}

/// The cube as binary PLY, little or big endian.
std::string binary_ply(bool big) {
  std::string out = std::string("ply\nformat ") +
                    (big ? "binary_big_endian" : "binary_little_endian") + " 1.0\n" + ply_header;
  const auto put = [&](const void* p, std::size_t n) {
    char b[4];
    std::memcpy(b, p, n);
    const bool swap = big == (std::endian::native == std::endian::little);
    for (std::size_t k = 0; k < n; ++k) out += b[swap ? n - 1 - k : k];
  };
  for (int v = 0; v < 8; ++v) {
    for (const int bit : {4, 2, 1}) {
      const float c = (v & bit) ? 1.0f : 0.0f;
      put(&c, 4);
    }
  }
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    out += '\4';
    for (const int i : f) put(&i, 4);
  }
  return out;
}

TEST(PolygonReaders, BinaryPlyBothEndians) {
  TempDir dir;
  expect_cube(import_surface(dir.write("le.ply", binary_ply(false))));
  expect_cube(import_surface(dir.write("be.ply", binary_ply(true))));
}

TEST(PolygonReaders, OffWithColoursAndComments) {
  TempDir dir;
  // COFF: a colour after each vertex; a face colour after each face; '#' comments.
  std::string vertices;
  for (const char* p = cube_vertices; *p != '\0'; ++p)
    vertices += *p == '\n' ? std::string(" 255 0 0 255\n") : std::string(1, *p);
  expect_cube(
      import_surface(dir.write("c.off", "COFF # a cube\n8 6 12\n" + vertices + cube_faces)));
}

TEST(PolygonReaders, PlyKeepsDoublePrecision) {
  TempDir dir;
  const Surface s =
      import_surface(dir.write("d.ply",
                               "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                               "property double y\nproperty double z\nelement face 1\n"
                               "property list uchar uint vertex_indices\nend_header\n"
                               "0.1000000000000001 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(s.positions(0, 0), 0.1000000000000001);
}

TEST(MeditReader, ReadsVerticesAndTetrahedra) {
  TempDir dir;
  const TetMesh m = read_tet_mesh(
      dir.write("t.mesh",
                "MeshVersionFormatted 1\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n"
                "0 0 1 1\nTriangles\n1\n1 2 3 0\nTetrahedra\n1\n1 2 3 4 0\nEnd\n"));
  EXPECT_EQ(m.nodes.cols(), 4);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.tets[0], (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(m.dropped_elements, 1);
  EXPECT_TRUE(is_tet_mesh_file("T.MESH"));
}

}  // namespace
