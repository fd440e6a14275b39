#include "frame_writer.hpp"

#include <fmt/format.h>

namespace ressort::cli {

FrameWriter::FrameWriter(const std::filesystem::path& dir, const std::filesystem::path& shown)
    : shown_(shown.empty() ? dir : shown),
      trajectory_(dir / "trajectory.csv", shown_ / "trajectory.csv"),
      energy_(dir / "energy.csv", shown_ / "energy.csv") {
  trajectory_.write("frame,t,particle,x,y,z,vx,vy,vz\n");
  energy_.write("t,kinetic,potential,total\n");
}

FrameWriter::FrameWriter(const std::filesystem::path& dir, const std::filesystem::path& shown,
                         std::int64_t frames, std::uint64_t trajectory_bytes,
                         std::uint64_t energy_bytes)
    : shown_(shown.empty() ? dir : shown),
      trajectory_(dir / "trajectory.csv", shown_ / "trajectory.csv",
                  PartialFile::Continue{trajectory_bytes}),
      energy_(dir / "energy.csv", shown_ / "energy.csv", PartialFile::Continue{energy_bytes}),
      frames_(frames) {}

void FrameWriter::write(const State& state, const Energy& energy) {
  // Rows formatted into a buffer handed over every 64 KiB: one write call per block instead of
  // one per number, and a frame of a large body never held whole (7.5 MB for 65,536 particles).
  constexpr std::size_t block = 64 * 1024;
  fmt::memory_buffer rows;
  for (Eigen::Index i = 0; i < state.x.cols(); ++i) {
    const auto x = state.x.col(i);
    const auto v = state.v.col(i);
    fmt::format_to(std::back_inserter(rows),
                   "{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", frames_,
                   state.t, i, x[0], x[1], x[2], v[0], v[1], v[2]);
    if (rows.size() >= block) {
      trajectory_.write({rows.data(), rows.size()});
      rows.clear();
    }
  }
  trajectory_.write({rows.data(), rows.size()});
  energy_.write(fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", state.t, energy.kinetic,
                            energy.potential(), energy.total()));
  ++frames_;
}

void FrameWriter::commit() {
  trajectory_.commit();
  energy_.commit();
}

std::filesystem::path write_bodies_csv(const std::filesystem::path& dir,
                                       const std::vector<BodySummary>& bodies,
                                       const std::filesystem::path& shown) {
  const std::filesystem::path path = (shown.empty() ? dir : shown) / "bodies.csv";
  PartialFile csv(dir / "bodies.csv", path);
  csv.write("body,name,first_particle,particles,springs,triangles,mass,kinetic,x,y,z\n");
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodySummary& b = bodies[k];
    // RFC 4180 quoting: a name may hold a comma or a quote.
    std::string name = "\"";
    for (const char c : b.name) name += c == '"' ? std::string("\"\"") : std::string(1, c);
    name += '"';
    csv.write(fmt::format("{},{},{},{},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", k, name,
                          b.first_particle, b.particles, b.springs, b.triangles, b.mass, b.kinetic,
                          b.centre.x(), b.centre.y(), b.centre.z()));
  }
  csv.commit();
  return path;
}

}  // namespace ressort::cli
