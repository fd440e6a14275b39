#include "sidecar.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "renderer.hpp"

namespace ressort::playground {

void write_sidecar(const std::filesystem::path& file, int width, int height,
                   const Eigen::Matrix4f& view_projection,
                   const std::vector<std::vector<float>>& positions) {
  std::ofstream out(file);
  out << std::setprecision(9);  // a float's 9 significant digits: read back bit for bit
  out << "viewport " << width << ' ' << height << '\n';
  out << "background";
  for (float c : background_rgb) out << ' ' << std::lround(c * 255.0f);
  out << "\nview_projection";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out << ' ' << view_projection(r, c);
  }
  std::size_t n = 0;
  for (const auto& body : positions) n += body.size() / 3;
  out << "\nvertices " << n << '\n';
  for (const auto& body : positions) {
    for (std::size_t i = 0; i + 2 < body.size(); i += 3) {
      out << body[i] << ' ' << body[i + 1] << ' ' << body[i + 2] << '\n';
    }
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace ressort::playground
