// Surface import through assimp. assimp enters the build in this target only (README.md,
// "Conventions" 7: one target per outside dependency); no assimp type appears in a public header.
#include "ressort/meshes/import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <set>

#include "meshes/mesh_file.hpp"
#include "meshes/obj_text.hpp"
#include "meshes/polygon_mesh.hpp"
#include "meshes/weld.hpp"

namespace ressort::meshes {

namespace {

using detail::fail;

/// Coordinates beyond this (m, after placement) are taken for a units mistake, not a body.
constexpr double max_coordinate = 1e6;
/// A body whose bounding-box diagonal is below this (m) is taken for a units mistake.
constexpr double min_diagonal = 1e-6;
/// A triangle is degenerate when 2·area ≤ this · (longest edge)²: its smallest angle is below
/// about 1e-7 rad, which float coordinates (relative precision 6e-8) cannot resolve anyway.
constexpr double degenerate_ratio = 1e-7;

/// One placement of a mesh in the scene: the mesh, the node that references it and the
/// node's accumulated transform.
struct MeshInstance {
  unsigned mesh = 0;
  std::string node_name;
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
};

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d matrix;
  matrix << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2,
      m.d3, m.d4;
  return Eigen::Affine3d(matrix);
}

/// Every mesh instance below `node`, depth first, in the file's node order.
void collect_instances(const aiNode* node, const Eigen::Affine3d& parent,
                       std::vector<MeshInstance>& out) {
  const Eigen::Affine3d transform = parent * to_eigen(node->mTransformation);
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    out.push_back({node->mMeshes[k], node->mName.C_Str(), transform});
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    collect_instances(node->mChildren[c], transform, out);
  }
}

/// The faces of one mesh before triangulation: arity and corner indices, flat.
struct SourceFaces {
  std::vector<unsigned> arity;
  std::vector<unsigned> corners;
};

SourceFaces source_faces(const aiMesh& mesh) {
  SourceFaces faces;
  faces.arity.reserve(mesh.mNumFaces);
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    faces.arity.push_back(face.mNumIndices);
    faces.corners.insert(faces.corners.end(), face.mIndices, face.mIndices + face.mNumIndices);
  }
  return faces;
}

/// For each quad of `source`, the indices of its two triangles among `mesh`'s triangulated
/// faces, or nothing for the whole mesh if the correspondence cannot be checked. assimp's
/// triangulation keeps the face order (a triangle stays one face, a quad becomes two, an n-gon
/// n − 2), so walking both lists together pairs them; a quad counts only if both of its
/// triangles use its four corners and nothing else, and the face totals must agree.
std::vector<std::pair<std::array<unsigned, 4>, std::array<unsigned, 2>>> match_quads(
    const SourceFaces& source, const aiMesh& mesh) {
  std::vector<std::pair<std::array<unsigned, 4>, std::array<unsigned, 2>>> quads;
  std::size_t expected = 0;
  for (const unsigned a : source.arity) expected += a <= 3 ? 1 : a - 2;
  if (expected != mesh.mNumFaces) return {};
  std::size_t out = 0, offset = 0;
  for (const unsigned a : source.arity) {
    const unsigned* c = source.corners.data() + offset;
    offset += a;
    if (a != 4) {
      out += a <= 3 ? 1 : a - 2;
      continue;
    }
    const auto within = [&](const aiFace& t) {
      if (t.mNumIndices != 3) return false;
      for (unsigned k = 0; k < 3; ++k) {
        if (std::find(c, c + 4, t.mIndices[k]) == c + 4) return false;
      }
      return true;
    };
    if (!within(mesh.mFaces[out]) || !within(mesh.mFaces[out + 1])) return {};
    quads.push_back(
        {{c[0], c[1], c[2], c[3]}, {static_cast<unsigned>(out), static_cast<unsigned>(out + 1)}});
    out += 2;
  }
  return quads;
}

/// True if the file starts with a UTF-16 byte-order mark.
bool is_utf16(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char bom[2] = {0, 0};
  in.read(reinterpret_cast<char*>(bom), 2);
  return in.gcount() == 2 &&
         ((bom[0] == 0xFE && bom[1] == 0xFF) || (bom[0] == 0xFF && bom[1] == 0xFE));
}

bool is_obj(const std::filesystem::path& file) { return detail::lower_extension(file) == ".obj"; }

/// A scene of one mesh holding `polygons` fan-triangulated (corner 0 with each later edge), as
/// assimp's triangulation would give it for convex polygons: a quad becomes two triangles on its
/// corners, so the quads are recognized as for any other file. Vertices are stored in single
/// precision like assimp's; the import takes the exact ones from `polygons`.
std::unique_ptr<aiScene> triangulated_scene(const detail::PolygonMesh& polygons) {
  auto scene = std::make_unique<aiScene>();
  auto mesh = std::make_unique<aiMesh>();
  mesh->mNumVertices = static_cast<unsigned>(polygons.positions.size());
  mesh->mVertices = new aiVector3D[mesh->mNumVertices];
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    const Eigen::Vector3d& p = polygons.positions[v];
    mesh->mVertices[v] =
        aiVector3D(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
  }
  std::size_t faces = 0;
  for (const unsigned a : polygons.arity) faces += a <= 3 ? 1 : a - 2;
  mesh->mNumFaces = static_cast<unsigned>(faces);
  mesh->mFaces = new aiFace[faces];
  std::size_t out = 0, offset = 0;
  const auto add = [&](std::initializer_list<unsigned> corners) {
    aiFace& face = mesh->mFaces[out++];
    face.mNumIndices = static_cast<unsigned>(corners.size());
    face.mIndices = new unsigned[corners.size()];
    std::copy(corners.begin(), corners.end(), face.mIndices);
  };
  for (const unsigned a : polygons.arity) {
    const unsigned* c = polygons.corners.data() + offset;
    offset += a;
    if (a == 1) add({c[0]});
    if (a == 2) add({c[0], c[1]});
    for (unsigned k = 1; k + 1 < a; ++k) add({c[0], c[k], c[k + 1]});
  }
  scene->mRootNode = new aiNode();
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { mesh.release() };
  return scene;
}

/// Fails with the OBJ line of the first problem, if the file is an OBJ file and one is found.
void fail_at_obj_line(const std::filesystem::path& file, const std::string& name,
                      std::string_view fix) {
  if (!is_obj(file)) return;
  if (const auto problem = detail::diagnose_obj(file))
    fail(name, problem->line, problem->problem, fix);
}

/// A triangle before welding: corner vertices (global input indices) and where it came from.
struct RawTriangle {
  std::array<int, 3> corners;
  int instance;
};

/// Renumbers the particles of an OBJ surface in the order of the file's `v` lines (the numbers
/// a user sees in a modeller, from 0), instead of assimp's order of face corners: each particle
/// takes the smallest index of a `v` line within `tolerance` of it (m; the weld distance, or
/// 1e-6 of the diagonal, since assimp parses coordinates in single precision), and that line's
/// coordinates in double precision. Welded and unused vertices close up the numbering;
/// particles no line matches keep their order and position, at the end.
void follow_obj_vertex_order(const std::filesystem::path& file, const Eigen::Affine3d& placement,
                             double tolerance, Surface& surface) {
  const std::vector<Eigen::Vector3d> lines = detail::obj_vertex_positions(file);
  const auto n = static_cast<int>(surface.positions.cols());
  Eigen::Matrix3Xd all(3, n + static_cast<Eigen::Index>(lines.size()));
  all.leftCols(n) = surface.positions;
  for (std::size_t v = 0; v < lines.size(); ++v)
    all.col(n + static_cast<Eigen::Index>(v)) = placement * lines[v];
  // Welding particles first and then the file's vertices groups each line with the particle it
  // lies on (particles are farther apart than the tolerance, so each founds its own group).
  const detail::Weld weld = detail::weld_positions(all, tolerance);
  std::vector<int> key(static_cast<std::size_t>(n), std::numeric_limits<int>::max());
  std::vector<int> owner(weld.first_input.size(), -1);
  for (int p = 0; p < n; ++p)
    owner[static_cast<std::size_t>(weld.particle_of[static_cast<std::size_t>(p)])] = p;
  for (std::size_t v = 0; v < lines.size(); ++v) {
    const int p =
        owner[static_cast<std::size_t>(weld.particle_of[static_cast<std::size_t>(n) + v])];
    if (p >= 0)
      key[static_cast<std::size_t>(p)] =
          std::min(key[static_cast<std::size_t>(p)], static_cast<int>(v));
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
  });
  std::vector<int> rank(static_cast<std::size_t>(n));
  Eigen::Matrix3Xd positions(3, n);
  for (int r = 0; r < n; ++r) {
    const auto p = static_cast<std::size_t>(order[static_cast<std::size_t>(r)]);
    rank[p] = r;
    // The file's own digits, read in double precision, instead of assimp's single precision.
    positions.col(r) = key[p] < static_cast<int>(lines.size())
                           ? Eigen::Vector3d(placement * lines[static_cast<std::size_t>(key[p])])
                           : Eigen::Vector3d(surface.positions.col(static_cast<Eigen::Index>(p)));
  }
  surface.positions = positions;
  for (auto& t : surface.triangles)
    for (int& v : t) v = rank[static_cast<std::size_t>(v)];
  for (auto& q : surface.quads)
    for (int& v : q) v = rank[static_cast<std::size_t>(v)];
}

/// Reads `file` through assimp into `importer`, triangulated, with each mesh's faces before
/// triangulation in `sources`.
const aiScene* read_with_assimp(Assimp::Importer& importer, const std::filesystem::path& file,
                                const std::string& name, std::vector<SourceFaces>& sources) {
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  if (scene == nullptr) {
    const std::string error = importer.GetErrorString();
    fail_at_obj_line(file, name, "fix that line; assimp says: " + error);
    if (is_utf16(file)) {
      fail(name, 0, "is UTF-16 encoded; assimp reads ASCII and UTF-8 text only",
           "save it as UTF-8");
    }
    fail(name, 0, "assimp cannot read it: " + error, "check the file opens in a 3-D viewer");
  }
  if (scene->mNumMeshes == 0) {
    if (is_utf16(file)) {
      fail(name, 0, "is UTF-16 encoded, and assimp read no mesh from it", "save it as UTF-8");
    }
    fail(name, 0, "contains no mesh", "give a file with faces");
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    sources.push_back(source_faces(*scene->mMeshes[m]));
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
  if (scene == nullptr) {
    fail(name, 0, std::string("assimp cannot triangulate it: ") + importer.GetErrorString());
  }
  return scene;
}

}  // namespace

Surface import_surface(const std::filesystem::path& file, const ImportOptions& options) {
  const std::string name = detail::display_name(file);
  detail::check_readable(file);
  if (!(options.weld_tolerance >= 0.0) || !std::isfinite(options.weld_tolerance)) {
    fail(name, 0, "weld tolerance must be >= 0, got " + detail::number(options.weld_tolerance),
         "a fraction of the bounding-box diagonal, e.g. 1e-6");
  }

  // PLY and OFF: the project's own checked readers (assimp 5.2 crashes on malformed ones).
  // Everything else: read by assimp without triangulation first, so the quads of the file can be
  // recognized afterwards, and without JoinIdenticalVertices: it merges corners closer than its
  // own fixed epsilon, which would override a weld tolerance below it. The weld by position
  // below does all the merging.
  Assimp::Importer importer;
  std::optional<detail::PolygonMesh> polygons;
  std::unique_ptr<aiScene> own_scene;
  std::vector<SourceFaces> sources;
  const aiScene* scene = nullptr;
  if (detail::is_polygon_file(file)) {
    polygons = detail::read_polygon_file(file);
    sources.push_back({polygons->arity, polygons->corners});
    own_scene = triangulated_scene(*polygons);
    scene = own_scene.get();
  } else {
    if (is_obj(file)) {
      if (const auto problem = detail::obj_limit_problem(file))
        fail(name, problem->line, problem->problem, problem->fix);
    }
    scene = read_with_assimp(importer, file, name, sources);
  }
  // Positions in double precision where the reader has them (PLY, OFF; OBJ below).
  const auto vertex = [&](const aiMesh& mesh, unsigned v) {
    if (polygons) return polygons->positions[v];
    const aiVector3D& p = mesh.mVertices[v];
    return Eigen::Vector3d(p.x, p.y, p.z);
  };

  // Every mesh instance, in node order; meshes no node references come last, untransformed.
  std::vector<MeshInstance> instances;
  collect_instances(scene->mRootNode, Eigen::Affine3d::Identity(), instances);
  {
    std::vector<char> referenced(scene->mNumMeshes, 0);
    for (const MeshInstance& i : instances) referenced[i.mesh] = 1;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      if (!referenced[m]) instances.push_back({m, "", Eigen::Affine3d::Identity()});
    }
  }

  // Merge: triangles of every instance over one list of input vertices (only those a triangle
  // uses, numbered by first use). Points and lines are dropped and counted.
  Surface surface;
  ImportReport& report = surface.report;
  report.meshes = static_cast<int>(instances.size());
  const Eigen::Affine3d placement = placement_transform(options.placement);
  // The input vertices go straight into their matrix, sized for every vertex of every instance
  // (an OBJ's assimp mesh has one per face corner, all used) and cut to those used below: no
  // vector of them beside it (6 MB each for a 256² quad cloth).
  std::size_t file_vertices = 0, file_faces = 0;
  for (const MeshInstance& instance : instances) {
    file_vertices += scene->mMeshes[instance.mesh]->mNumVertices;
    file_faces += scene->mMeshes[instance.mesh]->mNumFaces;
  }
  Eigen::Matrix3Xd positions(3, static_cast<Eigen::Index>(file_vertices));
  Eigen::Index inputs = 0;
  std::vector<RawTriangle> raw;
  raw.reserve(file_faces);
  std::vector<std::pair<std::array<int, 4>, std::array<std::size_t, 2>>> raw_quads;
  file_vertices = 0;
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const MeshInstance& instance = instances[k];
    const aiMesh& mesh = *scene->mMeshes[instance.mesh];
    report.input_vertices += static_cast<int>(mesh.mNumVertices);
    file_vertices += mesh.mNumVertices;
    const Eigen::Affine3d map = placement * instance.transform;
    std::vector<int> global(mesh.mNumVertices, -1);
    std::vector<std::size_t> raw_of_face(mesh.mNumFaces, 0);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 1) ++report.dropped_points;
      if (face.mNumIndices == 2) ++report.dropped_lines;
      if (face.mNumIndices != 3) continue;
      RawTriangle t{{0, 0, 0}, static_cast<int>(k)};
      for (unsigned c = 0; c < 3; ++c) {
        const unsigned v = face.mIndices[c];
        if (v >= mesh.mNumVertices) {
          fail(name, 0,
               "face " + std::to_string(f) + " of mesh '" + mesh.mName.C_Str() +
                   "' has vertex index " + std::to_string(v) + ", out of range (" +
                   std::to_string(mesh.mNumVertices) + " vertices)");
        }
        if (global[v] < 0) {
          global[v] = static_cast<int>(inputs);
          positions.col(inputs++) = map * vertex(mesh, v);
        }
        t.corners[c] = global[v];
      }
      raw_of_face[f] = raw.size();
      raw.push_back(t);
    }
    for (const auto& [corners, faces] : match_quads(sources[instance.mesh], mesh)) {
      std::array<int, 4> q{};
      for (int c = 0; c < 4; ++c)
        q[static_cast<std::size_t>(c)] = global[corners[static_cast<std::size_t>(c)]];
      raw_quads.push_back({q, {raw_of_face[faces[0]], raw_of_face[faces[1]]}});
    }
  }
  // What is kept of the file's scene: its meshes' names (for the groups). The rest is freed
  // before the weld and the checks, so that assimp's copy of a large mesh (22 MB for a 256²
  // quad cloth) is not held beside ours (engine/README.md §16, memory).
  std::vector<std::string> mesh_names;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    mesh_names.emplace_back(scene->mMeshes[m]->mName.C_Str());
  scene = nullptr;
  importer.FreeScene();
  own_scene.reset();
  polygons.reset();
  sources = {};
  if (raw.empty()) {
    if (report.dropped_lines + report.dropped_points > 0) {
      fail(name, 0,
           "has no faces, only " + std::to_string(report.dropped_lines) + " lines and " +
               std::to_string(report.dropped_points) + " points",
           "a cloth or jelly needs triangles or polygons");
    }
    fail(name, 0,
         "has no faces (" + std::to_string(file_vertices) +
             " vertices: " + (file_vertices > 0 ? "a point cloud" : "nothing") + ")",
         "a cloth or jelly needs triangles or polygons");
  }

  // Coordinates: finite and of a sensible size.
  if (inputs < positions.cols()) positions.conservativeResize(3, inputs);
  for (Eigen::Index i = 0; i < inputs; ++i) {
    if (!positions.col(i).allFinite()) {
      fail_at_obj_line(file, name, "give finite coordinates");
      fail(name, 0, "a vertex has a coordinate that is not a finite number (NaN or infinite)",
           "give finite coordinates");
    }
  }
  const Eigen::Vector3d lo = positions.rowwise().minCoeff();
  const Eigen::Vector3d hi = positions.rowwise().maxCoeff();
  const double reach = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  const double diagonal = (hi - lo).norm();
  if (reach > max_coordinate) {
    fail(name, 0, "absurd size: coordinates reach " + detail::number(reach) + " m, beyond 1e6 m",
         "check the units and scale options");
  }
  if (diagonal < min_diagonal) {
    fail(name, 0,
         "absurd size: the bounding-box diagonal is " + detail::number(diagonal) +
             " m, under 1 micrometre",
         "check the units and scale options");
  }

  // Weld by position, then map triangles and quads onto the particles.
  report.weld_distance = options.weld_tolerance * diagonal;
  detail::Weld weld = detail::weld_positions(positions, report.weld_distance);
  report.welded = static_cast<int>(inputs) - static_cast<int>(weld.first_input.size());
  const auto particle = [&](int v) { return weld.particle_of[static_cast<std::size_t>(v)]; };

  // Degenerate and duplicate triangles: refused unless the caller asks to drop them.
  std::vector<char> keep(raw.size(), 1);
  std::size_t first_degenerate = raw.size(), first_duplicate = raw.size();
  std::string degenerate_why;
  bool weld_can_help = false;  // a degenerate or duplicate triangle made by welding apart corners
  // The other triangles by their sorted particles, then by position: in each run of the same
  // three particles all but the first are duplicates (a std::set of them took a 48-byte node a
  // triangle, 6 MB for a 256² quad cloth).
  struct Corners {
    std::array<int, 3> sorted;
    std::uint32_t triangle;
    bool operator<(const Corners& o) const {
      return sorted != o.sorted ? sorted < o.sorted : triangle < o.triangle;
    }
  };
  std::vector<Corners> faces;
  faces.reserve(raw.size());
  for (std::size_t t = 0; t < raw.size(); ++t) {
    std::array<int, 3> p{};
    for (int c = 0; c < 3; ++c)
      p[static_cast<std::size_t>(c)] = particle(raw[t].corners[static_cast<std::size_t>(c)]);
    const Eigen::Vector3d a = positions.col(weld.first_input[static_cast<std::size_t>(p[0])]);
    const Eigen::Vector3d b = positions.col(weld.first_input[static_cast<std::size_t>(p[1])]);
    const Eigen::Vector3d c = positions.col(weld.first_input[static_cast<std::size_t>(p[2])]);
    std::string why;
    if (p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
      why = "has a zero-length edge (two corners are one point after welding at " +
            detail::number(report.weld_distance) + " m)";
      // A lower tolerance parts the corners only if the file puts them apart.
      for (std::size_t e = 0; e < 3; ++e) {
        const std::size_t f = (e + 1) % 3;
        const auto& k = raw[t].corners;
        if (p[e] == p[f] && positions.col(k[e]) != positions.col(k[f])) weld_can_help = true;
      }
    } else {
      const double longest =
          std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      if ((b - a).cross(c - a).norm() <= degenerate_ratio * longest) why = "has zero area";
    }
    if (!why.empty()) {
      keep[t] = 0;
      ++report.dropped_degenerate;
      if (first_degenerate == raw.size()) {
        first_degenerate = t;
        degenerate_why = why + " near (" + detail::number(a.x()) + ", " + detail::number(a.y()) +
                         ", " + detail::number(a.z()) + ")";
      }
      continue;
    }
    std::array<int, 3> sorted = p;
    std::sort(sorted.begin(), sorted.end());
    faces.push_back({sorted, static_cast<std::uint32_t>(t)});
  }
  std::sort(faces.begin(), faces.end());
  for (std::size_t r = 1; r < faces.size(); ++r) {
    if (faces[r].sorted != faces[r - 1].sorted) continue;
    const std::size_t t = faces[r].triangle;
    const auto& k = raw[t].corners;
    for (int c = 0; c < 3; ++c) {
      const int v = k[static_cast<std::size_t>(c)];
      const int founder = weld.first_input[static_cast<std::size_t>(particle(v))];
      if (positions.col(v) != positions.col(founder)) weld_can_help = true;
    }
    keep[t] = 0;
    ++report.dropped_duplicate;
    first_duplicate = std::min(first_duplicate, t);
  }
  faces = {};
  if (!options.drop_degenerate) {
    // Lowering the weld tolerance is advice only when welding made the bad triangles.
    const std::string fix =
        std::string("drop them with drop_degenerate (--drop-degenerate)") +
        (weld_can_help ? ", or lower the weld tolerance" : ", or remove them from the file");
    if (report.dropped_degenerate > 0) {
      fail(name, 0,
           std::to_string(report.dropped_degenerate) +
               " degenerate triangle(s); the first, triangle " + std::to_string(first_degenerate) +
               ", " + degenerate_why,
           fix);
    }
    if (report.dropped_duplicate > 0) {
      fail(name, 0,
           std::to_string(report.dropped_duplicate) +
               " duplicate triangle(s) on the same three vertices as an earlier one; the first is "
               "triangle " +
               std::to_string(first_duplicate),
           fix);
    }
  }

  // Number the particles the kept triangles use, in order of first use.
  std::vector<int> kept_index(raw.size(), -1);
  std::vector<int> index(weld.first_input.size(), -1);
  std::vector<int> founders;
  for (std::size_t t = 0; t < raw.size(); ++t) {
    if (!keep[t]) continue;
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      const int p = particle(raw[t].corners[static_cast<std::size_t>(c)]);
      int& i = index[static_cast<std::size_t>(p)];
      if (i < 0) {
        i = static_cast<int>(founders.size());
        founders.push_back(weld.first_input[static_cast<std::size_t>(p)]);
      }
      tri[static_cast<std::size_t>(c)] = i;
    }
    kept_index[t] = static_cast<int>(surface.triangles.size());
    surface.triangles.push_back(tri);
  }
  if (surface.triangles.empty()) fail(name, 0, "has no face left after dropping degenerate ones");
  report.unreferenced = report.input_vertices - static_cast<int>(founders.size()) - report.welded;
  surface.positions.resize(3, static_cast<Eigen::Index>(founders.size()));
  for (std::size_t i = 0; i < founders.size(); ++i) {
    surface.positions.col(static_cast<Eigen::Index>(i)) = positions.col(founders[i]);
  }
  for (const auto& [corners, halves] : raw_quads) {
    if (!keep[halves[0]] || !keep[halves[1]]) continue;
    std::array<int, 4> q{};
    for (int c = 0; c < 4; ++c) {
      q[static_cast<std::size_t>(c)] =
          index[static_cast<std::size_t>(particle(corners[static_cast<std::size_t>(c)]))];
    }
    surface.quads.push_back(q);
    surface.quad_triangles.push_back({kept_index[halves[0]], kept_index[halves[1]]});
  }
  // What the groups need of the raw triangles: the instance of each kept one. The rest of the
  // merge is freed before the OBJ renumbering, which holds its own arrays.
  std::vector<int> kept_instance;
  kept_instance.reserve(surface.triangles.size());
  for (std::size_t t = 0; t < raw.size(); ++t)
    if (keep[t]) kept_instance.push_back(raw[t].instance);
  positions = {};
  weld = {};
  raw = {};
  raw_quads = {};
  keep = {};
  kept_index = {};
  index = {};
  founders = {};

  if (is_obj(file)) {
    follow_obj_vertex_order(file, placement, std::max(report.weld_distance, 1e-6 * diagonal),
                            surface);
  }

  // Groups: the vertices of each named mesh and node, merged by name, in file order.
  std::map<std::string, std::set<int>> by_name;
  std::vector<std::string> order;
  const auto add = [&](const std::string& group, const std::array<int, 3>& tri) {
    if (group.empty()) return;
    auto [it, inserted] = by_name.try_emplace(group);
    if (inserted) order.push_back(group);
    it->second.insert(tri.begin(), tri.end());
  };
  for (std::size_t kept = 0; kept < kept_instance.size(); ++kept) {
    const MeshInstance& instance = instances[static_cast<std::size_t>(kept_instance[kept])];
    const std::string& mesh_name = mesh_names[instance.mesh];
    add(mesh_name, surface.triangles[kept]);
    if (instance.node_name != mesh_name) add(instance.node_name, surface.triangles[kept]);
  }
  for (const std::string& group : order) {
    const auto& vertices = by_name[group];
    surface.groups.push_back({group, std::vector<int>(vertices.begin(), vertices.end())});
  }
  return surface;
}

}  // namespace ressort::meshes
