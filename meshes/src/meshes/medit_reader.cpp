// Medit / INRIA ".mesh" ASCII (the libMeshb format that TetGen -g, fTetWild and Gmsh write):
// "MeshVersionFormatted 1", "Dimension 3", then sections "<Keyword> <count>" followed by count
// records; Vertices are "x y z ref", Tetrahedra "i j k l ref" with 1-based indices, and "End"
// closes the file. assimp 5.2 takes any ".mesh" for an Ogre mesh and calls it invalid, so these
// are read here, as tet jellies.
#include <array>
#include <string_view>

#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"
#include "meshes/tet_readers.hpp"
#include "meshes/token_reader.hpp"

namespace ressort::meshes::detail {

namespace {

/// Tokens per record of the sections that are skipped (the element's vertices and its ref).
int record_tokens(std::string_view keyword) {
  static const std::pair<std::string_view, int> sections[] = {
      {"Edges", 3},         {"Triangles", 4}, {"Quadrilaterals", 5},   {"Hexahedra", 9},
      {"Prisms", 7},        {"Corners", 1},   {"RequiredVertices", 1}, {"Ridges", 1},
      {"RequiredEdges", 1}, {"Normals", 3},   {"Tangents", 3}};
  for (const auto& [name, tokens] : sections)
    if (name == keyword) return tokens;
  return 0;
}

}  // namespace

TetMesh read_medit(const std::filesystem::path& file) {
  TokenReader in(file, '#');
  if (in.next("MeshVersionFormatted") != "MeshVersionFormatted") {
    in.fail("is not a Medit mesh (it does not start with MeshVersionFormatted)",
            "a .mesh file is read as a Medit tet mesh; Ogre meshes are not read");
  }
  in.integer("the format version", 1, 4);
  TetMesh mesh;
  bool have_vertices = false;
  while (!in.done()) {
    const std::string keyword(in.next("a section keyword"));
    if (keyword == "End") break;
    if (keyword == "Dimension") {
      in.integer("the dimension", 3, 3);
    } else if (keyword == "Vertices") {
      const long long n = in.count("the number of vertices", 4);
      mesh.nodes.resize(3, n);
      for (long long i = 0; i < n; ++i) {
        for (int r = 0; r < 3; ++r) mesh.nodes(r, i) = in.real("a vertex coordinate");
        in.next("a vertex reference");
      }
      have_vertices = true;
    } else if (keyword == "Tetrahedra") {
      if (!have_vertices) in.fail("has Tetrahedra before Vertices", "write the vertices first");
      const long long n = in.count("the number of tetrahedra", 5);
      mesh.tets.reserve(static_cast<std::size_t>(n));
      for (long long t = 0; t < n; ++t) {
        std::array<int, 4> tet{};
        for (int& v : tet)
          v = static_cast<int>(in.integer("a vertex number", 1, mesh.nodes.cols()) - 1);
        in.next("a tetrahedron reference");
        mesh.tets.push_back(tet);
      }
    } else if (const int tokens = record_tokens(keyword); tokens > 0) {
      const long long n = in.count("the number of records", static_cast<std::size_t>(tokens));
      for (long long k = 0; k < n * tokens; ++k) in.next("a record");
      if (keyword != "Corners" && keyword != "RequiredVertices" && keyword != "Ridges" &&
          keyword != "RequiredEdges" && keyword != "Normals" && keyword != "Tangents")
        mesh.dropped_elements += static_cast<int>(n);
    } else {
      in.fail("has the unknown section '" + excerpt(keyword) + "'",
              "Vertices, Tetrahedra and the usual element sections are read");
    }
  }
  return mesh;
}

}  // namespace ressort::meshes::detail
