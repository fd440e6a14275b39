// The tet-mesh readers on small files written here: each format's layout, numbering bases and
// higher-order tets, unknown sections skipped, and every malformed case refused with the file
// name and the line.
#include <gtest/gtest.h>

#include "mesh_test_support.hpp"
#include "ressort/meshes/tet_mesh.hpp"

namespace {

using mesh_test::error_of;
using mesh_test::TempDir;
using ressort::meshes::read_tet_mesh;
using ressort::meshes::TetMesh;

const char* unit_nodes = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

TEST(TetGen, ReadsOneBasedFilesWithAttributesAndMarkers) {
  TempDir dir;
  dir.write("t.node", "# comment\n4 3 1 1\n1 0 0 0 9 1\n2 1 0 0 9 1\n3 0 1 0 9 1\n4 0 0 1 9 0\n");
  dir.write("t.ele", "1 4 1\n1 1 2 3 4 7  # region 7\n");
  const TetMesh m = read_tet_mesh(dir.path() / "t.ele");
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.tets[0], (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(m.nodes(0, 1), 1.0);
}

TEST(TetGen, RefusesOutOfRangeNodesAndTruncatedFiles) {
  TempDir dir;
  dir.write("t.node", "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n");
  dir.write("t.ele", "1 4 0\n0 0 1 2 4\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(dir.path() / "t.node"); }),
            "t.ele:2: a node number 4 is out of range [0, 3]");
  dir.write("t.ele", "2 4 0\n0 0 1 2 3\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(dir.path() / "t.node"); }),
            "t.ele:1: the number of tetrahedra is 2, but the rest of the file holds at most 1 (the "
            "file is truncated or the count is wrong)");
  std::filesystem::remove(dir.path() / "t.node");
  EXPECT_NE(error_of([&] { read_tet_mesh(dir.path() / "t.ele"); }).find("t.node: no such file"),
            std::string::npos);
}

TEST(Gmsh, Reads22SkippingUnknownSectionsAndOtherElements) {
  TempDir dir;
  const auto file = dir.write(
      "t.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"body\"\n$EndPhysicalNames\n"
      "$Nodes\n5\n10 0 0 0\n20 1 0 0\n30 0 1 0\n40 0 0 1\n50 1 1 1\n$EndNodes\n"
      "$Elements\n3\n1 15 2 0 1 10\n2 4 2 1 1 10 20 30 40\n3 2 2 0 1 20 30 50\n$EndElements\n"
      "$Junk\nanything at all\n$EndJunk\n");
  const TetMesh m = read_tet_mesh(file);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.tets[0], (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(m.dropped_elements, 2);  // the point (type 15) and the triangle (type 2)
}

TEST(Gmsh, Reads41WithEntityBlocksAndTenNodeTets) {
  TempDir dir;
  const auto file = dir.write(
      "t.msh",
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 0 1\n1 0 0 0 1 1 1 0 0\n$EndEntities\n"
      "$Nodes\n1 10 1 10\n3 1 0 10\n1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n.5 0 0\n.5 .5 0\n0 .5 0\n0 0 .5\n0 .5 .5\n.5 0 .5\n$EndNodes\n"
      "$Elements\n1 1 1 1\n3 1 11 1\n1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n");
  const TetMesh m = read_tet_mesh(file);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.tets[0], (std::array<int, 4>{0, 1, 2, 3}));  // the corners of the 10-node tet
  EXPECT_EQ(m.nodes.cols(), 10);
}

TEST(Gmsh, RefusesBinaryOtherVersionsUnknownTagsAndMissingEnds) {
  TempDir dir;
  const auto binary = dir.write("b.msh", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(binary); }),
            "b.msh:2: is a binary Gmsh file (save it as ASCII: gmsh -save -format msh41)");
  const auto v40 = dir.write("v.msh", "$MeshFormat\n4.0 0 8\n$EndMeshFormat\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(v40); }),
            "v.msh:2: Gmsh format version 4.0 is not supported (save it as version 2.2 or 4.1)");
  const auto tag =
      dir.write("u.msh", std::string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 ") +
                             "0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n$Elements\n1\n1 4 0 1 2 "
                             "3 9\n$EndElements\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(tag); }), "u.msh:13: node tag 9 is not in $Nodes");
  const auto end = dir.write("e.msh", "$MeshFormat\n2.2 0 8\n$Nodes\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(end); }),
            "e.msh:3: expected $EndMeshFormat, got '$Nodes'");
  const auto nan =
      dir.write("n.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 nan 0 0\n$EndNodes\n");
  EXPECT_EQ(
      error_of([&] { read_tet_mesh(nan); }),
      "n.msh:6: a node coordinate is not a finite number, got 'nan' (give finite coordinates)");
  const auto none = dir.write("z.msh",
                              "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 "
                              "0\n$EndNodes\n$Elements\n0\n$EndElements\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(none); }),
            "z.msh: has no tetrahedra (0 elements of other types) (a jelly needs a volume mesh of "
            "4- or 10-node tetrahedra)");
}

TEST(Vtk, ReadsClassicAndOffsetsLayouts) {
  TempDir dir;
  const std::string head = "# vtk DataFile Version 2.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  const auto classic = dir.write("c.vtk", head + "POINTS 4 float\n" + unit_nodes +
                                              "CELLS 2 9\n4 0 1 2 3\n3 0 1 2\nCELL_TYPES 2\n10\n5\n"
                                              "POINT_DATA 4\nSCALARS s float\n");
  TetMesh m = read_tet_mesh(classic);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.dropped_elements, 1);  // the triangle (type 5)
  const auto offsets =
      dir.write("o.vtk", head + "POINTS 4 double\n" + unit_nodes +
                             "CELLS 2 4\nOFFSETS vtktypeint64\n0 4\n"
                             "CONNECTIVITY vtktypeint64\n0 1 2 3\nCELL_TYPES 1\n10\n");
  m = read_tet_mesh(offsets);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.tets[0], (std::array<int, 4>{0, 1, 2, 3}));
}

TEST(Vtk, RefusesBinaryOtherDatasetsAndBadCells) {
  TempDir dir;
  const auto binary =
      dir.write("b.vtk", "# vtk DataFile Version 2.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(binary); }),
            "b.vtk:3: is a binary VTK file (save it as ASCII)");
  const auto poly = dir.write("p.vtk", "# vtk DataFile Version 2.0\nt\nASCII\nDATASET POLYDATA\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(poly); }),
            "p.vtk:4: dataset POLYDATA has no cells to read (give an UNSTRUCTURED_GRID)");
  const auto range =
      dir.write("r.vtk", std::string("# vtk DataFile Version 2.0\nt\nASCII\nDATASET ") +
                             "UNSTRUCTURED_GRID\nPOINTS 4 float\n" + unit_nodes +
                             "CELLS 1 5\n4 0 1 2 7\nCELL_TYPES 1\n10\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(range); }),
            "r.vtk:11: cell 0 uses point 7, out of range (4 points)");
  const auto header = dir.write("h.vtk", "hello\n");
  EXPECT_EQ(error_of([&] { read_tet_mesh(header); }),
            "h.vtk:1: is not a legacy VTK file (its first line is not \"# vtk DataFile Version "
            "...\")");
}

}  // namespace
