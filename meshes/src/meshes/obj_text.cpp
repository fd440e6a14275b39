#include "meshes/obj_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "meshes/input_limits.hpp"

namespace ressort::meshes::detail {

namespace {

/// The whitespace-separated words of `line`.
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

}  // namespace

std::optional<ObjProblem> obj_limit_problem(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t line = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++line;
    const std::string_view row(text.data() + start, end - start);
    start = end + 1;
    if (row.size() > max_line_bytes) {
      return ObjProblem{line,
                        "line is " + std::to_string(row.size()) + " bytes long, more than the " +
                            std::to_string(max_line_bytes) + " allowed",
                        "split it: one vertex or face per line"};
    }
    std::vector<std::string> w = words(std::string(row));
    if (w.empty()) continue;
    if ((w[0] == "f" || w[0] == "l" || w[0] == "p") && w.size() - 1 > max_face_corners) {
      return ObjProblem{line,
                        "face has " + std::to_string(w.size() - 1) + " corners, more than the " +
                            std::to_string(max_face_corners) + " allowed",
                        "split the polygon into smaller ones"};
    }
    if (w[0] != "v" && w[0] != "vt" && w[0] != "vn") continue;
    for (std::size_t k = 1; k < w.size(); ++k) {
      if (w[k].size() > max_number_chars) {
        return ObjProblem{line,
                          "a number is " + std::to_string(w[k].size()) + " characters long: '" +
                              excerpt(w[k]) + "'",
                          "a number has at most 64 characters"};
      }
    }
  }
  return std::nullopt;
}

std::optional<ObjProblem> diagnose_obj(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  // Positive indices may refer to vertices defined later (assimp checks against the total);
  // negative ones count back from the vertices read so far.
  long total = 0;
  for (const std::string& line : lines) total += line.rfind("v ", 0) == 0 ? 1 : 0;

  long seen = 0;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::vector<std::string> w = words(lines[n]);
    if (w.empty()) continue;
    const auto at = [&](std::string problem) { return ObjProblem{n + 1, std::move(problem), {}}; };
    if (w[0] == "v") {
      ++seen;
      for (std::size_t k = 1; k < w.size() && k <= 3; ++k) {
        const double value = std::strtod(w[k].c_str(), nullptr);
        if (!std::isfinite(value)) {
          return at("vertex " + std::to_string(seen) + " has coordinate '" + excerpt(w[k]) +
                    "', which is not a finite number");
        }
      }
    } else if (w[0] == "f" || w[0] == "l" || w[0] == "p") {
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string index = w[k].substr(0, w[k].find('/'));
        long value = 0;
        const auto [end, ec] = std::from_chars(index.data(), index.data() + index.size(), value);
        if (ec != std::errc() || end != index.data() + index.size()) {
          return at("corner '" + excerpt(w[k]) + "' does not start with a vertex index");
        }
        if (value == 0) return at("vertex index 0 is invalid (OBJ counts from 1)");
        if (value > total) {
          return at("vertex index " + std::to_string(value) + " is out of range, the file has " +
                    std::to_string(total) + " vertices");
        }
        if (value < 0 && -value > seen) {
          return at("relative vertex index " + std::to_string(value) +
                    " reaches before the first vertex (" + std::to_string(seen) + " read so far)");
        }
      }
    }
  }
  return std::nullopt;
}

std::vector<Eigen::Vector3d> obj_vertex_positions(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<Eigen::Vector3d> positions;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) != 0 && line.rfind("v\t", 0) != 0) continue;
    const std::vector<std::string> w = words(line);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (std::size_t k = 1; k < w.size() && k <= 3; ++k)
      p[static_cast<Eigen::Index>(k - 1)] = std::strtod(w[k].c_str(), nullptr);
    positions.push_back(p);
  }
  return positions;
}

}  // namespace ressort::meshes::detail
