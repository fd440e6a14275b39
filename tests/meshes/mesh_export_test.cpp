// Frame export through assimp: OBJ (default), PLY and glTF binary re-import with the same vertex
// count and positions, and no partial file is left behind.
#include <gtest/gtest.h>

#include "mesh_test_support.hpp"
#include "ressort/meshes/frame_export.hpp"
#include "ressort/meshes/import.hpp"
#include "ressort/meshes/load_network.hpp"

namespace {

using mesh_test::models_dir;
using mesh_test::TempDir;
using namespace ressort::meshes;

/// Largest distance from each vertex of `a` to the nearest vertex of `b`, m.
double max_nearest_distance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    worst = std::max(worst, std::sqrt((b.colwise() - a.col(i)).colwise().squaredNorm().minCoeff()));
  }
  return worst;
}

TEST(Export, FramesReimportWithTheSameVerticesInEveryFormat) {
  NetworkOptions o;
  o.body = BodyKind::jelly;
  o.lattice_resolution = 3;
  o.structural = SpringKindOptions{100.0, 0.0, 0.0};
  const Network net = load_network(models_dir / "torus.obj", o);
  // A deformed state: the lattice sheared, so the surface is not the file's.
  Eigen::Matrix3Xd x = net.rest;
  x.row(0) += 0.3 * x.row(1);
  const Eigen::Matrix3Xd surface = net.surface_positions(x);
  const double size = (surface.rowwise().maxCoeff() - surface.rowwise().minCoeff()).norm();

  for (const ExportFormat format : {ExportFormat::obj, ExportFormat::ply, ExportFormat::glb}) {
    TempDir dir;
    FrameExporter exporter(dir.path(), "torus", format, net.triangles);
    const auto first = exporter.write(net.surface_positions(net.rest));
    const auto second = exporter.write(surface);
    EXPECT_EQ(first.filename().string(), "torus_000000" + std::string(export_extension(format)));
    EXPECT_EQ(second.filename().string(), "torus_000001" + std::string(export_extension(format)));
    EXPECT_EQ(exporter.frames(), 2);
    // Only the two frames: no .partial left.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 2);

    ImportOptions exact;
    exact.weld_tolerance = 0.0;
    const Surface back = import_surface(second, exact);
    EXPECT_EQ(back.positions.cols(), surface.cols()) << second;
    EXPECT_EQ(back.triangles.size(), net.triangles.size()) << second;
    // Files store single precision (relative 6e-8): every vertex within 1e-6 of the size.
    EXPECT_LT(max_nearest_distance(surface, back.positions), 1e-6 * size) << second;
    EXPECT_LT(max_nearest_distance(back.positions, surface), 1e-6 * size) << second;
  }
}

TEST(Export, FormatNames) {
  EXPECT_EQ(export_format_from_name("obj"), ExportFormat::obj);
  EXPECT_EQ(export_format_from_name("ply"), ExportFormat::ply);
  EXPECT_EQ(export_format_from_name("gltf"), ExportFormat::glb);
  EXPECT_FALSE(export_format_from_name("fbx"));
}

TEST(Export, UnwritableDirectoryThrows) {
  TempDir dir;
  FrameExporter exporter(dir.path() / "missing", "x", ExportFormat::obj, {{0, 1, 2}});
  EXPECT_THROW(exporter.write(Eigen::Matrix3Xd::Identity(3, 3)), std::runtime_error);
}

}  // namespace
