// Legacy VTK (https://vtk.org/wp-content/uploads/2015/04/file-formats.pdf): line 1
// "# vtk DataFile Version x.y", line 2 a title, line 3 ASCII or BINARY, then
// "DATASET UNSTRUCTURED_GRID", POINTS, CELLS and CELL_TYPES. Point and cell data after them are
// not needed and not read.
#include <limits>

#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"
#include "meshes/tet_readers.hpp"
#include "meshes/token_reader.hpp"

namespace ressort::meshes::detail {

namespace {

constexpr long long big = std::numeric_limits<int>::max();
constexpr long long vtk_tetra = 10;            // VTK_TETRA
constexpr long long vtk_quadratic_tetra = 24;  // VTK_QUADRATIC_TETRA (corners first)

}  // namespace

TetMesh read_vtk(const std::filesystem::path& file) {
  TokenReader in(file, '\0');
  if (in.line_text(1).rfind("# vtk DataFile Version", 0) != 0) {
    detail::fail(in.name(), 1,
                 "is not a legacy VTK file (its first line is not \"# vtk DataFile Version ...\")");
  }
  const std::string_view encoding = in.line_text(3);
  if (encoding.rfind("BINARY", 0) == 0) {
    detail::fail(in.name(), 3, "is a binary VTK file", "save it as ASCII");
  }
  if (encoding.rfind("ASCII", 0) != 0) {
    detail::fail(in.name(), 3, "expected ASCII or BINARY, got '" + excerpt(encoding) + "'");
  }
  in.skip_to_after_line(3);
  if (in.next("DATASET") != "DATASET") in.fail("expected DATASET UNSTRUCTURED_GRID");
  const std::string type(in.next("a dataset type"));
  if (type != "UNSTRUCTURED_GRID") {
    in.fail("dataset " + type + " has no cells to read", "give an UNSTRUCTURED_GRID");
  }

  TetMesh mesh;
  std::vector<std::vector<long long>> cells;
  std::vector<std::size_t> cell_lines;  // where each cell starts, for messages
  std::vector<long long> types;
  bool have_points = false;
  while (!in.done() && (!have_points || cells.empty() || types.empty())) {
    const std::string keyword(in.next("a section keyword"));
    if (keyword == "POINTS") {
      const long long n = in.count("the number of points", 3);
      in.next("the point data type");
      mesh.nodes.resize(3, n);
      for (long long i = 0; i < n; ++i) {
        for (int r = 0; r < 3; ++r) mesh.nodes(r, i) = in.real("a point coordinate");
      }
      have_points = true;
    } else if (keyword == "CELLS") {
      const long long n = in.count("the number of cells", 1);
      in.integer("the cell list size", 0, std::numeric_limits<long long>::max());
      if (in.peek() == "OFFSETS") {
        // VTK 5.x layout: n offsets, then the connectivity they index.
        in.next("OFFSETS");
        in.next("the offset type");
        std::vector<long long> offsets;
        for (long long i = 0; i < n; ++i) offsets.push_back(in.integer("an offset", 0, big));
        if (in.next("CONNECTIVITY") != "CONNECTIVITY") in.fail("expected CONNECTIVITY");
        in.next("the connectivity type");
        const long long total = offsets.empty() ? 0 : offsets.back();
        std::vector<long long> ids;
        for (long long i = 0; i < total; ++i) ids.push_back(in.integer("a point index", 0, big));
        const std::size_t at = in.line();
        for (std::size_t c = 0; c + 1 < offsets.size(); ++c) {
          cell_lines.push_back(at);
          if (offsets[c + 1] < offsets[c]) in.fail("offsets must not decrease");
          cells.emplace_back(ids.begin() + offsets[c], ids.begin() + offsets[c + 1]);
        }
      } else {
        // Classic layout: each cell is its point count followed by the points. The list size
        // in the header is not trusted (bullet3's single_tet.vtk writes 1 where 5 is meant).
        for (long long c = 0; c < n; ++c) {
          cell_lines.push_back(in.line());
          const long long k = in.integer("a cell's point count", 1, 1000);
          std::vector<long long> cell;
          for (long long i = 0; i < k; ++i) cell.push_back(in.integer("a point index", 0, big));
          cells.push_back(std::move(cell));
        }
      }
    } else if (keyword == "CELL_TYPES") {
      const long long n = in.count("the number of cell types", 1);
      for (long long i = 0; i < n; ++i) types.push_back(in.integer("a cell type", 0, 1000));
    } else {
      in.fail("unexpected '" + excerpt(keyword) +
              "' before POINTS, CELLS and CELL_TYPES were read");
    }
  }
  if (!have_points) in.fail("has no POINTS");
  if (types.size() != cells.size()) {
    in.fail(std::to_string(cells.size()) + " cells but " + std::to_string(types.size()) +
            " cell types");
  }
  const long long n = mesh.nodes.cols();
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::size_t needed = types[c] == vtk_tetra ? 4 : types[c] == vtk_quadratic_tetra ? 10 : 0;
    if (needed == 0) {
      ++mesh.dropped_elements;
      continue;
    }
    if (cells[c].size() != needed) {
      detail::fail(in.name(), cell_lines[c],
                   "cell " + std::to_string(c) + " of type " + std::to_string(types[c]) + " has " +
                       std::to_string(cells[c].size()) + " points, expected " +
                       std::to_string(needed));
    }
    std::array<int, 4> tet{};
    for (std::size_t k = 0; k < 4; ++k) {
      if (cells[c][k] >= n) {
        detail::fail(in.name(), cell_lines[c],
                     "cell " + std::to_string(c) + " uses point " + std::to_string(cells[c][k]) +
                         ", out of range (" + std::to_string(n) + " points)");
      }
      tet[k] = static_cast<int>(cells[c][k]);
    }
    mesh.tets.push_back(tet);
  }
  return mesh;
}

}  // namespace ressort::meshes::detail
