// PLY (Turk 1994; http://paulbourke.net/dataformats/ply/): a text header ("ply", "format ...",
// "element <name> <count>", "property <type> <name>", "property list <count type> <item type>
// <name>", "end_header") and then the elements in ASCII or binary. Read here rather than by
// assimp 5.2, which crashes (SIGSEGV, an ai_assert in its triangulation) or hangs when a count
// exceeds the data or the file is cut short (meshes/README.md, "Bad files"): every count is
// checked against the bytes or tokens present before anything is allocated.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "meshes/input_limits.hpp"
#include "meshes/mesh_file.hpp"
#include "meshes/polygon_mesh.hpp"
#include "meshes/token_reader.hpp"

namespace ressort::meshes::detail {

namespace {

enum class Encoding { ascii, little, big };

/// A scalar type of the format, with its size in bytes (0: unknown type).
struct Type {
  char kind = 'i';  ///< 'i' signed integer, 'u' unsigned integer, 'f' floating point
  int bytes = 0;
};

Type type_of(std::string_view name) {
  static const std::pair<std::string_view, Type> types[] = {
      {"char", {'i', 1}},  {"int8", {'i', 1}},    {"uchar", {'u', 1}},  {"uint8", {'u', 1}},
      {"short", {'i', 2}}, {"int16", {'i', 2}},   {"ushort", {'u', 2}}, {"uint16", {'u', 2}},
      {"int", {'i', 4}},   {"int32", {'i', 4}},   {"uint", {'u', 4}},   {"uint32", {'u', 4}},
      {"float", {'f', 4}}, {"float32", {'f', 4}}, {"double", {'f', 8}}, {"float64", {'f', 8}}};
  for (const auto& [n, t] : types)
    if (n == name) return t;
  return {};
}

struct Property {
  std::string name;
  Type type;        ///< the value type (of the items, for a list)
  Type count_type;  ///< the list's count type; bytes 0: not a list
  bool list() const { return count_type.bytes > 0; }
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
  std::size_t line = 0;  ///< header line of its "element" statement
};

/// The words of one header line.
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

/// Reads values of the body, binary or ASCII, with the position for messages.
class Body {
 public:
  Body(std::string name, Encoding encoding, std::string_view bytes,
       const std::filesystem::path& file, std::size_t header_lines)
      : name_(std::move(name)), encoding_(encoding), bytes_(bytes) {
    if (encoding_ == Encoding::ascii) {
      tokens_.emplace(file, '\0');
      tokens_->skip_to_after_line(header_lines);
    }
  }

  /// Fails unless `count` elements of at least `min_bytes` each (binary) or `min_values`
  /// values each (ASCII) fit in what is left of the file.
  void check_room(const Element& e, std::size_t min_bytes, std::size_t min_values) const {
    const std::size_t room = encoding_ == Encoding::ascii
                                 ? tokens_left() / std::max<std::size_t>(min_values, 1)
                                 : (bytes_.size() - pos_) / std::max<std::size_t>(min_bytes, 1);
    if (e.count > room) {
      fail(name_, e.line,
           "declares " + std::to_string(e.count) + " " + e.name +
               " element(s), but the rest of the file holds at most " + std::to_string(room),
           "the file is truncated or its header is wrong");
    }
  }

  /// The next value of type `t`, as a double.
  double value(Type t, std::string_view what) {
    if (encoding_ == Encoding::ascii) {
      if (t.kind == 'f') return tokens_->real(what);
      return static_cast<double>(tokens_->integer(what,
                                                  std::numeric_limits<std::int64_t>::min() / 2,
                                                  std::numeric_limits<std::int64_t>::max() / 2));
    }
    if (bytes_.size() - pos_ < static_cast<std::size_t>(t.bytes)) {
      fail(name_, 0,
           "ends early, at byte " + std::to_string(pos_) + ", expected " + std::string(what),
           "the file is truncated");
    }
    std::array<unsigned char, 8> b{};
    std::memcpy(b.data(), bytes_.data() + pos_, static_cast<std::size_t>(t.bytes));
    pos_ += static_cast<std::size_t>(t.bytes);
    const bool swap = (encoding_ == Encoding::big) == (std::endian::native == std::endian::little);
    if (swap) std::reverse(b.begin(), b.begin() + t.bytes);
    switch (t.kind * 16 + t.bytes) {
      case 'i' * 16 + 1:
        return static_cast<std::int8_t>(b[0]);
      case 'u' * 16 + 1:
        return b[0];
      case 'i' * 16 + 2:
        return as<std::int16_t>(b);
      case 'u' * 16 + 2:
        return as<std::uint16_t>(b);
      case 'i' * 16 + 4:
        return as<std::int32_t>(b);
      case 'u' * 16 + 4:
        return as<std::uint32_t>(b);
      case 'f' * 16 + 4:
        return static_cast<double>(as<float>(b));
      default:
        return as<double>(b);
    }
  }

  /// The line of the next ASCII value (0 for binary files).
  std::size_t line() const { return tokens_ ? tokens_->line() : 0; }

 private:
  template <class T>
  static double as(const std::array<unsigned char, 8>& b) {
    T v;
    std::memcpy(&v, b.data(), sizeof v);
    return static_cast<double>(v);
  }
  std::size_t tokens_left() const { return tokens_ ? tokens_->remaining() : 0; }

  std::string name_;
  Encoding encoding_;
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::optional<TokenReader> tokens_;
};

}  // namespace

PolygonMesh read_ply(const std::filesystem::path& file) {
  const std::string name = display_name(file);
  check_readable(file);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  check_file_size(name, text.size());

  // Header: lines up to "end_header".
  std::size_t pos = 0, line = 0;
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  bool ended = false, has_format = false;
  while (pos < text.size() && !ended) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    std::string header(text, pos, end - pos);
    pos = end + 1;
    ++line;
    if (!header.empty() && header.back() == '\r') header.pop_back();
    if (header.size() > max_line_bytes) fail(name, line, "has a header line longer than 64 KiB");
    const std::vector<std::string> w = words(header);
    if (line == 1) {
      if (w.size() != 1 || w[0] != "ply")
        fail(name, 1, "is not a PLY file (its first line is not \"ply\")");
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() < 2) fail(name, line, "has a format line without a format");
      if (w[1] == "ascii")
        encoding = Encoding::ascii;
      else if (w[1] == "binary_little_endian")
        encoding = Encoding::little;
      else if (w[1] == "binary_big_endian")
        encoding = Encoding::big;
      else
        fail(name, line, "has the unknown format '" + excerpt(w[1]) + "'",
             "ascii, binary_little_endian or binary_big_endian");
      has_format = true;
    } else if (w[0] == "element") {
      long long count = 0;
      if (w.size() != 3 || !parse_integer(w[2], count) || count < 0 ||
          count > std::numeric_limits<int>::max()) {
        fail(name, line, "expected \"element <name> <count>\" with a count of 0 to 2147483647");
      }
      elements.push_back({w[1], static_cast<std::size_t>(count), {}, line});
    } else if (w[0] == "property") {
      if (elements.empty()) fail(name, line, "has a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        p = {w[4], type_of(w[3]), type_of(w[2])};
        if (p.count_type.bytes == 0 || p.count_type.kind == 'f')
          fail(name, line, "has a list with the count type '" + excerpt(w[2]) + "'",
               "an integer type such as uchar");
      } else if (w.size() == 3) {
        p = {w[2], type_of(w[1]), {}};
      } else {
        fail(name, line,
             "expected \"property <type> <name>\" or \"property list <count type> <type> <name>\"");
      }
      if (p.type.bytes == 0)
        fail(name, line, "has the unknown property type '" + excerpt(w[w.size() - 2]) + "'");
      elements.back().properties.push_back(p);
    } else if (w[0] == "end_header") {
      ended = true;
    } else {
      fail(name, line, "has the unknown header keyword '" + excerpt(w[0]) + "'");
    }
  }
  if (!ended) fail(name, line, "ends in its header (no end_header line)", "the file is truncated");
  if (!has_format) fail(name, line, "has no format line", "add \"format ascii 1.0\" after \"ply\"");

  Body body(name, encoding, std::string_view(text).substr(pos), file, line);
  PolygonMesh mesh;
  bool have_vertices = false;
  for (const Element& e : elements) {
    std::size_t min_bytes = 0, min_values = 0;
    int x = -1, y = -1, z = -1, indices = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      min_bytes += static_cast<std::size_t>(p.list() ? p.count_type.bytes : p.type.bytes);
      ++min_values;
      const int i = static_cast<int>(k);
      if (!p.list() && p.name == "x") x = i;
      if (!p.list() && p.name == "y") y = i;
      if (!p.list() && p.name == "z") z = i;
      if (p.list() && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = i;
    }
    body.check_room(e, min_bytes, min_values);
    const bool vertices = e.name == "vertex", faces = e.name == "face";
    if (vertices && (x < 0 || y < 0 || z < 0))
      fail(name, e.line, "has a vertex element without x, y and z properties");
    if (faces && indices < 0)
      fail(name, e.line, "has a face element without a vertex_indices list");
    if (vertices) {
      mesh.positions.reserve(e.count);
      have_vertices = true;
    }
    for (std::size_t item = 0; item < e.count; ++item) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& prop = e.properties[k];
        const int i = static_cast<int>(k);
        if (!prop.list()) {
          const std::size_t at = body.line();
          const double v =
              body.value(prop.type, "a value of " + e.name + " " + std::to_string(item));
          if (vertices && (i == x || i == y || i == z)) {
            if (!std::isfinite(v))
              fail(name, at,
                   "vertex " + std::to_string(item) +
                       " has a coordinate that is not a finite number",
                   "give finite coordinates");
            p[i == x ? 0 : i == y ? 1 : 2] = v;
          }
          continue;
        }
        const std::size_t at = body.line();
        const double n = body.value(prop.count_type, "the size of a list");
        if (n < 0 || n > static_cast<double>(max_face_corners)) {
          fail(name, at,
               e.name + " " + std::to_string(item) + " has a list of " + number(n) +
                   " items, more than the " + std::to_string(max_face_corners) +
                   " allowed (or negative)",
               "split large polygons into smaller ones");
        }
        for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) {
          const std::size_t at_index = body.line();
          const double v =
              body.value(prop.type, "an index of " + e.name + " " + std::to_string(item));
          if (!(faces && i == indices)) continue;
          if (!have_vertices)
            fail(name, e.line, "has its face element before its vertex element",
                 "write the vertices first");
          if (!(v >= 0 && v < static_cast<double>(mesh.positions.size())) || v != std::floor(v)) {
            fail(name, at_index,
                 "face " + std::to_string(item) + " uses vertex " + number(v) + ", out of range (" +
                     std::to_string(mesh.positions.size()) + " vertices)",
                 "fix the face's vertex indices, which count from 0");
          }
          mesh.corners.push_back(static_cast<unsigned>(v));
        }
        if (faces && i == indices) mesh.arity.push_back(static_cast<unsigned>(n));
      }
      if (vertices) mesh.positions.push_back(p);
    }
  }
  return mesh;
}

}  // namespace ressort::meshes::detail
