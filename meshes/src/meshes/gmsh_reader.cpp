// Gmsh MSH ASCII, versions 2.2 and 4.1 (https://gmsh.info/doc/texinfo/gmsh.html, "MSH file
// format"). Only $MeshFormat, $Nodes and $Elements are read; every other $Section (physical
// names, entities, or non-standard ones such as IPC's $Surface) is skipped to its $End line.
#include <limits>
#include <unordered_map>

#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"
#include "meshes/tet_readers.hpp"
#include "meshes/token_reader.hpp"

namespace ressort::meshes::detail {

namespace {

constexpr long long big = std::numeric_limits<int>::max();
constexpr long long tet4 = 4;    // Gmsh element type: 4-node tetrahedron
constexpr long long tet10 = 11;  // Gmsh element type: 10-node tetrahedron (corners first)

/// Node tags → 0-based node indices.
struct NodeTags {
  std::unordered_map<long long, int> index;
  int at(const TokenReader& in, std::size_t line, std::string_view token) const {
    long long tag = 0;
    if (!parse_integer(token, tag)) {
      detail::fail(in.name(), line, "expected a node tag, got '" + excerpt(token) + "'");
    }
    const auto it = index.find(tag);
    if (it == index.end()) {
      detail::fail(in.name(), line, "node tag " + std::to_string(tag) + " is not in $Nodes");
    }
    return it->second;
  }
};

/// Expects `$End<section>` next.
void expect_end(TokenReader& in, std::string_view section) {
  const std::string end = "$End" + std::string(section);
  if (in.peek() != end) in.fail("expected " + end + ", got '" + excerpt(in.peek()) + "'");
  in.next(end);
}

/// One element line: appends a tet (its 4 corners) or counts a dropped element.
void add_element(const TokenReader& in, std::size_t line, long long type,
                 const std::vector<std::string_view>& nodes, const NodeTags& tags, TetMesh& mesh) {
  if (type != tet4 && type != tet10) {
    ++mesh.dropped_elements;
    return;
  }
  const std::size_t needed = type == tet4 ? 4 : 10;
  if (nodes.size() != needed) {
    detail::fail(in.name(), line,
                 "a tetrahedron of type " + std::to_string(type) + " needs " +
                     std::to_string(needed) + " node tags, got " + std::to_string(nodes.size()));
  }
  std::array<int, 4> tet{};
  for (std::size_t k = 0; k < 4; ++k) tet[k] = tags.at(in, line, nodes[k]);
  mesh.tets.push_back(tet);
}

void read_nodes_22(TokenReader& in, TetMesh& mesh, NodeTags& tags) {
  const long long n = in.count("the number of nodes", 4);
  mesh.nodes.resize(3, n);
  for (long long i = 0; i < n; ++i) {
    const long long tag = in.integer("a node tag", 1, std::numeric_limits<long long>::max());
    if (!tags.index.emplace(tag, static_cast<int>(i)).second)
      in.fail("node tag " + std::to_string(tag) + " appears twice");
    for (int r = 0; r < 3; ++r) mesh.nodes(r, i) = in.real("a node coordinate");
  }
}

void read_elements_22(TokenReader& in, TetMesh& mesh, const NodeTags& tags) {
  const long long n = in.count("the number of elements", 3);
  for (long long e = 0; e < n; ++e) {
    const std::size_t at = in.line();
    std::vector<std::string_view> line = in.rest_of_line();
    long long type = 0, ntags = 0;
    if (line.size() < 3 || !parse_integer(line[1], type) || !parse_integer(line[2], ntags) ||
        ntags < 0 || line.size() < 3 + static_cast<std::size_t>(ntags)) {
      detail::fail(in.name(), at, "malformed element line",
                   "expected: tag type ntags tags... nodes...");
    }
    line.erase(line.begin(), line.begin() + 3 + ntags);
    add_element(in, at, type, line, tags, mesh);
  }
}

void read_nodes_41(TokenReader& in, TetMesh& mesh, NodeTags& tags) {
  const long long blocks = in.count("the number of node blocks", 4);
  const long long n = in.count("the number of nodes", 4);
  in.integer("the smallest node tag", 0, std::numeric_limits<long long>::max());
  in.integer("the largest node tag", 0, std::numeric_limits<long long>::max());
  mesh.nodes.resize(3, n);
  long long filled = 0;
  for (long long b = 0; b < blocks; ++b) {
    const long long dim = in.integer("an entity dimension", 0, 3);
    in.integer("an entity tag", std::numeric_limits<int>::min(), big);
    const long long parametric = in.integer("the parametric flag", 0, 1);
    const long long count = in.integer("the nodes in the block", 0, n - filled);
    for (long long k = 0; k < count; ++k) {
      const long long tag = in.integer("a node tag", 1, std::numeric_limits<long long>::max());
      if (!tags.index.emplace(tag, static_cast<int>(filled + k)).second)
        in.fail("node tag " + std::to_string(tag) + " appears twice");
    }
    for (long long k = 0; k < count; ++k) {
      for (int r = 0; r < 3; ++r) mesh.nodes(r, filled + k) = in.real("a node coordinate");
      for (long long u = 0; u < (parametric ? dim : 0); ++u) in.real("a parametric coordinate");
    }
    filled += count;
  }
  if (filled != n)
    in.fail("the node blocks hold " + std::to_string(filled) + " nodes, the header says " +
            std::to_string(n));
}

void read_elements_41(TokenReader& in, TetMesh& mesh, const NodeTags& tags) {
  const long long blocks = in.count("the number of element blocks", 4);
  in.integer("the number of elements", 0, big);
  in.integer("the smallest element tag", 0, std::numeric_limits<long long>::max());
  in.integer("the largest element tag", 0, std::numeric_limits<long long>::max());
  for (long long b = 0; b < blocks; ++b) {
    in.integer("an entity dimension", 0, 3);
    in.integer("an entity tag", std::numeric_limits<int>::min(), big);
    const long long type = in.integer("an element type", 1, 1000);
    const long long count = in.count("the elements in the block", 2);
    for (long long e = 0; e < count; ++e) {
      const std::size_t at = in.line();
      std::vector<std::string_view> line = in.rest_of_line();
      if (line.empty()) in.fail("ends early, expected an element line", "the file is truncated");
      line.erase(line.begin());  // the element tag
      add_element(in, at, type, line, tags, mesh);
    }
  }
}

}  // namespace

TetMesh read_gmsh(const std::filesystem::path& file) {
  TokenReader in(file, '\0');
  TetMesh mesh;
  NodeTags tags;
  std::string version;
  bool have_nodes = false, have_elements = false;
  while (!in.done()) {
    const std::string section(in.next("a $Section"));
    if (section.empty() || section[0] != '$' || section.rfind("$End", 0) == 0) {
      in.fail("expected a $Section, got '" + excerpt(section) + "'");
    }
    const std::string body = section.substr(1);
    if (body == "MeshFormat") {
      const std::size_t at = in.line();
      version = std::string(in.next("the format version"));
      const long long binary = in.integer("the file type (0: ASCII)", 0, 1);
      in.next("the data size");
      if (binary != 0) {
        detail::fail(in.name(), at, "is a binary Gmsh file",
                     "save it as ASCII: gmsh -save -format msh41");
      }
      if (version != "2.2" && version != "4.1") {
        detail::fail(in.name(), at, "Gmsh format version " + version + " is not supported",
                     "save it as version 2.2 or 4.1");
      }
      expect_end(in, body);
    } else if (body == "Nodes" || body == "Elements") {
      if (version.empty()) in.fail("$" + body + " before $MeshFormat");
      if (body == "Elements" && !have_nodes) in.fail("$Elements before $Nodes");
      if (body == "Nodes") {
        (version == "2.2" ? read_nodes_22 : read_nodes_41)(in, mesh, tags);
        have_nodes = true;
      } else {
        (version == "2.2" ? read_elements_22 : read_elements_41)(in, mesh, tags);
        have_elements = true;
      }
      expect_end(in, body);
    } else {
      // Unknown section: skip to its end marker.
      const std::string end = "$End" + body;
      while (!in.done() && in.peek() != end) in.next(end);
      in.next(end);
    }
  }
  if (version.empty()) in.fail("has no $MeshFormat section", "is it a Gmsh .msh file?");
  if (!have_nodes || !have_elements) in.fail("has no $Nodes or no $Elements section");
  return mesh;
}

}  // namespace ressort::meshes::detail
