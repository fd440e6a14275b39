// Every kind of bad mesh file gets one clear message naming the file (and the line where it makes
// sense) — no crash, nothing returned.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mesh_test_support.hpp"
#include "ressort/meshes/import.hpp"
#include "ressort/meshes/load_network.hpp"

namespace {

using mesh_test::error_of;
using mesh_test::shared;
using mesh_test::TempDir;
using namespace ressort::meshes;

std::string import_error(const std::filesystem::path& file, ImportOptions options = {}) {
  return error_of([&] { import_surface(file, options); });
}

TEST(BadFiles, MissingEmptyDirectoryAndUnreadable) {
  TempDir dir;
  EXPECT_EQ(import_error(dir.path() / "nope.obj"),
            "nope.obj: no such file (check the path: " + (dir.path() / "nope.obj").string() + ")");
  EXPECT_EQ(import_error(dir.write("empty.obj", "")),
            "empty.obj: is empty (0 bytes) (give a mesh file with faces)");
  std::filesystem::create_directories(dir.path() / "folder.obj");
  EXPECT_EQ(import_error(dir.path() / "folder.obj"),
            "folder.obj: is a directory, not a mesh file (give the path of a mesh file)");
  const auto locked = dir.write("locked.obj", "v 0 0 0\n");
  ::chmod(locked.c_str(), 0);
  if (::geteuid() != 0) {  // root reads any file, so the case only exists for other users
    EXPECT_EQ(import_error(locked), "locked.obj: cannot be read (check its permissions)");
  }
}

TEST(BadFiles, NoFacesAndPointClouds) {
  TempDir dir;
  EXPECT_EQ(import_error(dir.write("cloud.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")),
            "cloud.obj: has no faces (3 vertices: a point cloud) (a cloth or jelly needs "
            "triangles or polygons)");
  EXPECT_EQ(import_error(dir.write("wire.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n")),
            "wire.obj: has no faces, only 2 lines and 0 points (a cloth or jelly needs triangles "
            "or polygons)");
  EXPECT_EQ(import_error(dir.write("none.stl", "solid x\nendsolid x\n")),
            "none.stl: has no faces (0 vertices: nothing) (a cloth or jelly needs triangles or "
            "polygons)");
}

TEST(BadFiles, OutOfRangeZeroNegativeAndNonNumericIndicesNameTheLine) {
  TempDir dir;
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(import_error(dir.write("range.obj", v + "f 1 2 7\n")),
            "range.obj:4: vertex index 7 is out of range, the file has 3 vertices (fix that line; "
            "assimp says: OBJ: vertex index out of range)");
  EXPECT_EQ(import_error(dir.write("negative.obj", v + "f 1 2 -4\n")),
            "negative.obj:4: relative vertex index -4 reaches before the first vertex (3 read so "
            "far) (fix that line; assimp says: OBJ: vertex index out of range)");
  EXPECT_EQ(import_error(dir.write("letters.obj", v + "f 1 2 x\n")),
            "letters.obj:4: corner 'x' does not start with a vertex index (fix that line; assimp "
            "says: OBJ: Invalid face index.)");
}

TEST(BadFiles, NonFiniteCoordinatesNameTheLine) {
  TempDir dir;
  EXPECT_EQ(import_error(dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")),
            "nan.obj:2: vertex 2 has coordinate 'nan', which is not a finite number (give finite "
            "coordinates)");
  EXPECT_EQ(import_error(dir.write("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1e400 0\nf 1 2 3\n")),
            "inf.obj:3: vertex 3 has coordinate '1e400', which is not a finite number (give "
            "finite coordinates)");
}

TEST(BadFiles, DegenerateTrianglesAndZeroLengthEdges) {
  TempDir dir;
  const std::string fix =
      " (drop them with drop_degenerate (--drop-degenerate), or lower the weld tolerance)";
  // Collinear corners: zero area, which no weld tolerance changes.
  const auto flat = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 1 2 3\n");
  EXPECT_EQ(import_error(flat),
            "flat.obj: 1 degenerate triangle(s); the first, triangle 1, has zero area near (0, 0, "
            "0) (drop them with drop_degenerate (--drop-degenerate), or remove them from the "
            "file)");
  // Two corners that weld into one: a zero-length edge.
  const auto weld =
      dir.write("weld.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1e-9 0\nf 1 2 3\nf 2 4 3\n");
  EXPECT_EQ(import_error(weld),
            "weld.obj: 1 degenerate triangle(s); the first, triangle 1, has a zero-length edge "
            "(two corners are one point after welding at 1.41421e-06 m) near (1, 0, 0)" +
                fix);
  // Asked for, they are dropped and counted.
  ImportOptions drop;
  drop.drop_degenerate = true;
  const Surface s = import_surface(weld, drop);
  EXPECT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.report.dropped_degenerate, 1);
}

TEST(BadFiles, DuplicateFaces) {
  TempDir dir;
  const auto file = dir.write("twice.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 1\n");
  EXPECT_EQ(import_error(file),
            "twice.obj: 1 duplicate triangle(s) on the same three vertices as an earlier one; the "
            "first is triangle 1 (drop them with drop_degenerate (--drop-degenerate), or remove "
            "them from the file)");
  // Made by welding two corners the file puts apart: then a lower tolerance is the advice.
  const auto welded =
      dir.write("welded.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1e-9 0\nf 1 2 3\nf 1 4 3\n");
  EXPECT_EQ(import_error(welded),
            "welded.obj: 1 duplicate triangle(s) on the same three vertices as an earlier one; the "
            "first is triangle 1 (drop them with drop_degenerate (--drop-degenerate), or lower "
            "the weld tolerance)");
}

TEST(BadFiles, AbsurdSizes) {
  TempDir dir;
  EXPECT_EQ(import_error(dir.write("huge.obj", "v 0 0 0\nv 1e7 0 0\nv 0 1 0\nf 1 2 3\n")),
            "huge.obj: absurd size: coordinates reach 1e+07 m, beyond 1e6 m (check the units and "
            "scale options)");
  EXPECT_EQ(import_error(dir.write("tiny.obj", "v 0 0 0\nv 1e-8 0 0\nv 0 1e-8 0\nf 1 2 3\n")),
            "tiny.obj: absurd size: the bounding-box diagonal is 1.41421e-08 m, under 1 "
            "micrometre (check the units and scale options)");
  // The same file in the right units is fine.
  ImportOptions mm;
  mm.placement.units = 1e-3;
  EXPECT_NO_THROW(
      import_surface(dir.write("mm.obj", "v 0 0 0\nv 1e6 0 0\nv 0 1e6 0\nf 1 2 3\n"), mm));
}

TEST(BadFiles, UnknownFormatAndTetMeshAsCloth) {
  TempDir dir;
  EXPECT_EQ(import_error(dir.write("notes.txt", "hello\n")),
            "notes.txt: assimp cannot read it: No suitable reader found for the file format of "
            "file \"" +
                (dir.path() / "notes.txt").string() + "\". (check the file opens in a 3-D viewer)");
  const auto tet = dir.write("t.vtk", "x\n");
  EXPECT_EQ(error_of([&] { load_network(tet, NetworkOptions{}); }),
            "t.vtk: is a tetrahedral mesh, which makes a jelly, not a cloth (choose jelly, or give "
            "a surface mesh for a cloth)");
}

TEST(BadFiles, SharedEdgeCasesFailWithTheirReason) {
  RESSORT_REQUIRE_SHARED_MESHES();
  EXPECT_EQ(import_error(shared("assimp/empty.obj")),
            "empty.obj: is empty (0 bytes) (give a mesh file with faces)");
  EXPECT_EQ(import_error(shared("assimp/malformed.obj")),
            "malformed.obj:23: vertex index 12 is out of range, the file has 8 vertices (fix that "
            "line; assimp says: OBJ: Invalid face index.)");
  EXPECT_EQ(import_error(shared("assimp/point_cloud.obj")),
            "point_cloud.obj: has no faces (3 vertices: a point cloud) (a cloth or jelly needs "
            "triangles or polygons)");
  EXPECT_EQ(
      import_error(shared("assimp/box_UTF16BE.obj")),
      "box_UTF16BE.obj: is UTF-16 encoded, and assimp read no mesh from it (save it as UTF-8)");
}

}  // namespace
