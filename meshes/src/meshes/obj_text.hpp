#pragma once
/// \file
/// What the text of an OBJ file tells that assimp does not: the line of a problem (assimp
/// reports none) and the file's own vertex order (assimp renumbers vertices by face corner).

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ressort::meshes::detail {

/// A problem found on one line.
struct ObjProblem {
  std::size_t line = 0;  ///< line number, from 1
  std::string problem;   ///< what is wrong there
  std::string fix;       ///< how to fix it, when the problem is not the file's content
};

/// The first line of an OBJ file beyond the limits of input_limits.hpp (a line longer than
/// max_line_bytes, a face of more than max_face_corners corners, a number longer than
/// max_number_chars), or nothing. Checked before assimp reads the file: assimp 5.2 hangs on them.
std::optional<ObjProblem> obj_limit_problem(const std::filesystem::path& file);

/// The first problem in an OBJ file, or nothing if none is found:
/// a face, line or point index that is not an integer, is 0, or is out of range (OBJ counts
/// vertices from 1; negative indices count back from the last vertex read), or a vertex with a
/// coordinate that is NaN, infinite or overflows a double.
std::optional<ObjProblem> diagnose_obj(const std::filesystem::path& file);

/// The positions of the `v` lines, in file order (missing coordinates read as 0), in file units.
std::vector<Eigen::Vector3d> obj_vertex_positions(const std::filesystem::path& file);

}  // namespace ressort::meshes::detail
