#include "ressort/meshes/frame_export.hpp"

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace ressort::meshes {

std::optional<ExportFormat> export_format_from_name(std::string_view name) {
  if (name == "obj") return ExportFormat::obj;
  if (name == "ply") return ExportFormat::ply;
  if (name == "glb" || name == "gltf") return ExportFormat::glb;
  return std::nullopt;
}

std::string_view export_extension(ExportFormat format) {
  switch (format) {
    case ExportFormat::obj:
      return ".obj";
    case ExportFormat::ply:
      return ".ply";
    case ExportFormat::glb:
      return ".glb";
  }
  return ".obj";
}

namespace {

/// assimp's exporter id: OBJ without a material file (a frame sequence needs none), binary
/// PLY, binary glTF 2 (one file; text glTF would write a .bin beside it that the renaming of a
/// partial file would orphan).
const char* format_id(ExportFormat format) {
  switch (format) {
    case ExportFormat::obj:
      return "objnomtl";
    case ExportFormat::ply:
      return "plyb";
    case ExportFormat::glb:
      return "glb2";
  }
  return "objnomtl";
}

}  // namespace

FrameExporter::FrameExporter(std::filesystem::path dir, std::string stem, ExportFormat format,
                             std::vector<std::array<int, 3>> triangles, int first_frame)
    : dir_(std::move(dir)),
      stem_(std::move(stem)),
      format_(format),
      triangles_(std::move(triangles)),
      frames_(first_frame) {
  // Frames are written in order, so those past the checkpoint are the run from first_frame on.
  for (int k = first_frame; std::filesystem::remove(path(k)); ++k) {
  }
}

std::filesystem::path FrameExporter::path(int frame) const {
  char number[16];
  std::snprintf(number, sizeof number, "_%06d", frame);
  return dir_ / (stem_ + number + std::string(export_extension(format_)));
}

std::filesystem::path FrameExporter::write(const Eigen::Matrix3Xd& positions) {
  // One mesh, one default material (exporters expect one), one root node. aiScene's destructor
  // frees what is allocated here.
  aiScene scene;
  scene.mRootNode = new aiNode("ressort");
  scene.mRootNode->mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  auto* mesh = new aiMesh();
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh* [1] { mesh };
  mesh->mMaterialIndex = 0;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(positions.cols());
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  for (Eigen::Index v = 0; v < positions.cols(); ++v) {
    mesh->mVertices[v] =
        aiVector3D(static_cast<ai_real>(positions(0, v)), static_cast<ai_real>(positions(1, v)),
                   static_cast<ai_real>(positions(2, v)));
  }
  mesh->mNumFaces = static_cast<unsigned>(triangles_.size());
  mesh->mFaces = new aiFace[mesh->mNumFaces];
  for (std::size_t f = 0; f < triangles_.size(); ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int c = 0; c < 3; ++c)
      face.mIndices[c] = static_cast<unsigned>(triangles_[f][static_cast<std::size_t>(c)]);
  }

  const std::filesystem::path path = this->path(frames_);
  const std::filesystem::path partial = path.string() + ".partial";
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, format_id(format_), partial.string()) != aiReturn_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + exporter.GetErrorString());
  }
  std::filesystem::rename(partial, path);
  ++frames_;
  return path;
}

}  // namespace ressort::meshes
