// OFF (Princeton shape benchmark, https://shape.cs.princeton.edu/benchmark/documentation/
// off_format.html): "[ST][C][N]OFF", then "<vertices> <faces> <edges>", one vertex per line
// (x y z, then normals, colours or texture coordinates that are skipped), one face per line
// ("n i1 ... in", then an optional colour). '#' starts a comment. Read here rather than by assimp
// 5.2, which clamps an out-of-range index (100,000,000) silently and crashes on short files.
#include <limits>

#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"
#include "meshes/polygon_mesh.hpp"
#include "meshes/token_reader.hpp"

namespace ressort::meshes::detail {

PolygonMesh read_off(const std::filesystem::path& file) {
  TokenReader in(file, '#');
  const std::string keyword(in.next("OFF"));
  const std::size_t off = keyword.size() >= 3 ? keyword.size() - 3 : 0;
  if (keyword.size() < 3 || keyword.compare(off, 3, "OFF") != 0 ||
      keyword.substr(0, off).find_first_not_of("STCN") != std::string::npos) {
    if (keyword.find("OFF") != std::string::npos) {
      in.fail("is a '" + excerpt(keyword) + "' file, which is not read (4-D or n-D vertices)",
              "save it as a plain OFF file");
    }
    in.fail("is not an OFF file (it does not start with \"OFF\")");
  }
  if (in.peek() == "BINARY") in.fail("is a binary OFF file", "save it as ASCII OFF");
  const long long vertices = in.count("the number of vertices", 3);
  const long long faces = in.count("the number of faces", 1);
  in.integer("the number of edges", 0, std::numeric_limits<long long>::max());

  PolygonMesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(vertices));
  for (long long v = 0; v < vertices; ++v) {
    const std::size_t line = in.line();
    Eigen::Vector3d p;
    for (int r = 0; r < 3; ++r) p[r] = in.real("a vertex coordinate");
    // Extra values (normals, colours, texture coordinates) on the vertex's line.
    if (!in.done() && in.line() == line) in.rest_of_line();
    mesh.positions.push_back(p);
  }
  for (long long f = 0; f < faces; ++f) {
    const std::size_t line = in.line();
    const long long n =
        in.integer("the number of corners of a face", 1, static_cast<long long>(max_face_corners));
    for (long long c = 0; c < n; ++c) {
      const long long index = in.integer("a vertex index", 0, vertices - 1);
      mesh.corners.push_back(static_cast<unsigned>(index));
    }
    mesh.arity.push_back(static_cast<unsigned>(n));
    if (!in.done() && in.line() == line) in.rest_of_line();  // a face colour
  }
  return mesh;
}

}  // namespace ressort::meshes::detail
