#include "checkpoint_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string_view>
#include <type_traits>

namespace ressort::cli {

namespace {

// The layout: magic, format version (u32), byte-order mark (u32), payload size (u64), the
// payload, FNV-1a of the payload (u64). Numbers are stored in the machine's byte order, as the
// bits they are (doubles included: a resumed run must continue from the very same bits); the
// mark refuses a file from a machine of the other order. The version changes with the payload.
constexpr std::string_view magic = "ressort checkpoint\n";
// 2: the frame export options; 3: the collision solver's pairs, and the bodies' collided flags.
constexpr std::uint32_t format_version = 3;
constexpr std::uint32_t byte_order_mark = 0x01020304;
constexpr std::size_t header_size = magic.size() + 4 + 4 + 8;

std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

/// Appends values as their bytes.
struct Writer {
  std::string bytes;
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put(const std::string& text) {
    put(static_cast<std::uint64_t>(text.size()));
    bytes.append(text);
  }
  void put(const Eigen::Matrix3Xd& m) {
    put(static_cast<std::uint64_t>(m.cols()));
    bytes.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * 3 * m.cols());
  }
  void put(const Eigen::VectorXd& v) {
    put(static_cast<std::uint64_t>(v.size()));
    bytes.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * v.size());
  }
  void put(const State& s) {
    put(s.x);
    put(s.v);
    put(s.t);
    put(s.step);
  }
};

/// Reads them back; a read past the end, or a count that cannot be, is a malformed file.
struct Reader {
  std::string_view bytes;
  [[noreturn]] static void malformed(const std::string& what) {
    throw CheckpointError("is malformed: " + what);
  }
  void take(void* to, std::size_t n, const char* what) {
    if (n > bytes.size()) malformed(fmt::format("it ends inside {}", what));
    if (n == 0) return;  // `to` may be null then (an empty matrix's data()): memcpy must not see it
    std::memcpy(to, bytes.data(), n);
    bytes.remove_prefix(n);
  }
  template <class T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    take(&value, sizeof value, what);
    return value;
  }
  std::uint64_t count(std::size_t item, const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > bytes.size() / item)
      malformed(fmt::format("{} announces more than the file holds", what));
    return n;
  }
  std::string text(const char* what) {
    std::string s(count(1, what), '\0');
    take(s.data(), s.size(), what);
    return s;
  }
  Eigen::Matrix3Xd matrix(const char* what) {
    Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(count(3 * sizeof(double), what)));
    take(m.data(), sizeof(double) * 3 * static_cast<std::size_t>(m.cols()), what);
    return m;
  }
  Eigen::VectorXd vector(const char* what) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(count(sizeof(double), what)));
    take(v.data(), sizeof(double) * static_cast<std::size_t>(v.size()), what);
    return v;
  }
  State state(const char* what) {
    State s;
    s.x = matrix(what);
    s.v = matrix(what);
    s.t = get<double>(what);
    s.step = get<std::int64_t>(what);
    return s;
  }
};

std::string payload(const RunCheckpoint& c) {
  Writer w;
  w.put(c.scene);
  w.put(c.scene_hash);
  w.put(static_cast<std::uint64_t>(c.overrides.size()));
  for (const std::string& o : c.overrides) w.put(o);
  w.put(static_cast<std::int64_t>(c.threads));
  w.put(static_cast<std::uint8_t>(c.until_equilibrium));
  w.put(c.tolerance);
  w.put(c.checkpoint_every);
  w.put(c.export_frames);
  w.put(c.export_format);
  w.put(c.run_id);
  const RunProgress& p = c.progress;
  w.put(p.steps);
  w.put(p.last_frame);
  w.put(p.frames);
  w.put(p.initial_energy);
  w.put(p.wall_seconds);
  w.put(p.checkpoints);
  w.put(p.trajectory_bytes);
  w.put(p.energy_bytes);
  const Checkpoint& k = c.world;
  w.put(static_cast<std::int64_t>(k.integrator));
  w.put(k.dt);
  w.put(k.time);
  w.put(k.step);
  w.put(k.time_base);
  w.put(k.step_base);
  w.put(k.accumulator);
  w.put(k.solver_stats.last_iterations);
  w.put(k.solver_stats.last_error);
  w.put(k.solver_stats.total_iterations);
  w.put(k.solver_stats.solves);
  w.put(k.solver_stats.unconverged);
  w.put(static_cast<std::uint64_t>(k.bodies.size()));
  for (const BodyCheckpoint& b : k.bodies) {
    w.put(b.state);
    w.put(static_cast<std::uint8_t>(b.previous.has_value()));
    if (b.previous) w.put(*b.previous);
    w.put(b.history);
    w.put(b.history_acceleration);
    w.put(b.warm_start);
    w.put(static_cast<std::uint64_t>(b.support_reactions.size()));
    for (const SupportReaction& s : b.support_reactions) {
      w.put(static_cast<std::int64_t>(s.particle));
      w.put(static_cast<std::int64_t>(s.collider));
      w.put(s.reaction);
    }
    w.put(b.guard_reference_energy);
    w.put(b.guard_energy_scale);
    w.put(static_cast<std::uint8_t>(b.rebase_guard));
    w.put(static_cast<std::uint64_t>(b.touched.size()));
    w.bytes.append(reinterpret_cast<const char*>(b.touched.data()), b.touched.size());
    w.put(static_cast<std::uint64_t>(b.collided.size()));
    w.bytes.append(reinterpret_cast<const char*>(b.collided.data()), b.collided.size());
    w.put(static_cast<std::int64_t>(b.contacts));
    w.put(b.force_evaluations);
  }
  const CollisionCheckpoint& col = k.collision;
  w.put(static_cast<std::uint64_t>(col.bodies.size()));
  for (const int b : col.bodies) w.put(static_cast<std::int64_t>(b));
  w.put(col.solves);
  w.put(static_cast<std::uint8_t>(col.candidates_valid));
  w.put(static_cast<std::uint64_t>(col.loose_boxes.size()));
  for (const std::array<double, 6>& box : col.loose_boxes) w.put(box);
  for (const std::vector<CollisionPair>* pairs : {&col.vertex_triangle, &col.edge_edge}) {
    w.put(static_cast<std::uint64_t>(pairs->size()));
    for (const CollisionPair& p : *pairs) {
      w.put(static_cast<std::int64_t>(p.primitives[0]));
      w.put(static_cast<std::int64_t>(p.primitives[1]));
      w.put(p.solve);
      w.put(p.normal);
      w.put(p.friction);
      w.put(p.recovery);
    }
  }
  const CollisionStats& cs = col.stats;
  for (const std::int64_t n :
       {cs.proximity, cs.contact_sweeps, cs.ccd, cs.ccd_passes, cs.zone_rounds, cs.zone_particles})
    w.put(n);
  return w.bytes;
}

RunCheckpoint parse(std::string_view bytes) {
  Reader r{bytes};
  RunCheckpoint c;
  c.scene = r.text("the scene path");
  c.scene_hash = r.get<std::uint64_t>("the scene hash");
  const std::uint64_t overrides = r.count(8, "the overrides");
  for (std::uint64_t k = 0; k < overrides; ++k) c.overrides.push_back(r.text("an override"));
  c.threads = static_cast<int>(r.get<std::int64_t>("the options"));
  c.until_equilibrium = r.get<std::uint8_t>("the options") != 0;
  c.tolerance = r.get<double>("the options");
  c.checkpoint_every = r.get<double>("the options");
  c.export_frames = r.text("the options");
  c.export_format = r.text("the options");
  c.run_id = r.text("the run id");
  RunProgress& p = c.progress;
  p.steps = r.get<std::int64_t>("the progress");
  p.last_frame = r.get<double>("the progress");
  p.frames = r.get<std::int64_t>("the progress");
  p.initial_energy = r.get<double>("the progress");
  p.wall_seconds = r.get<double>("the progress");
  p.checkpoints = r.get<std::int64_t>("the progress");
  p.trajectory_bytes = r.get<std::uint64_t>("the progress");
  p.energy_bytes = r.get<std::uint64_t>("the progress");
  Checkpoint& k = c.world;
  const auto integrator = r.get<std::int64_t>("the world");
  if (integrator < 0 || integrator > static_cast<std::int64_t>(Integrator::fast_mass_spring))
    Reader::malformed(fmt::format("integrator {} does not exist", integrator));
  k.integrator = static_cast<Integrator>(integrator);
  k.dt = r.get<double>("the world");
  k.time = r.get<double>("the world");
  k.step = r.get<std::int64_t>("the world");
  k.time_base = r.get<double>("the world");
  k.step_base = r.get<std::int64_t>("the world");
  k.accumulator = r.get<double>("the world");
  k.solver_stats.last_iterations = r.get<int>("the world");
  k.solver_stats.last_error = r.get<double>("the world");
  k.solver_stats.total_iterations = r.get<std::int64_t>("the world");
  k.solver_stats.solves = r.get<std::int64_t>("the world");
  k.solver_stats.unconverged = r.get<std::int64_t>("the world");
  const std::uint64_t bodies = r.count(1, "the bodies");
  for (std::uint64_t n = 0; n < bodies; ++n) {
    BodyCheckpoint& b = k.bodies.emplace_back();
    b.state = r.state("a body's state");
    if (r.get<std::uint8_t>("a body") != 0) b.previous = r.state("a body's previous state");
    b.history = r.matrix("a body's history");
    b.history_acceleration = r.matrix("a body's history");
    b.warm_start = r.vector("a body's warm start");
    const std::uint64_t supports = r.count(5 * 8, "a body's support reactions");
    for (std::uint64_t n = 0; n < supports; ++n) {
      SupportReaction& s = b.support_reactions.emplace_back();
      for (int* index : {&s.particle, &s.collider}) {
        const auto value = r.get<std::int64_t>("a body's support reactions");
        if (value < 0 || value > INT_MAX)
          Reader::malformed(fmt::format("support reaction {} names index {}", n, value));
        *index = static_cast<int>(value);
      }
      s.reaction = r.get<std::array<double, 3>>("a body's support reactions");
      if (!std::isfinite(s.reaction[0]) || !std::isfinite(s.reaction[1]) ||
          !std::isfinite(s.reaction[2]))
        Reader::malformed(fmt::format("support reaction {} is not finite", n));
    }
    b.guard_reference_energy = r.get<double>("a body's guard");
    b.guard_energy_scale = r.get<double>("a body's guard");
    b.rebase_guard = r.get<std::uint8_t>("a body's guard") != 0;
    b.touched.resize(r.count(1, "a body's contacts"));
    r.take(b.touched.data(), b.touched.size(), "a body's contacts");
    b.collided.resize(r.count(1, "a body's contacts"));
    r.take(b.collided.data(), b.collided.size(), "a body's contacts");
    b.contacts = static_cast<int>(r.get<std::int64_t>("a body's contacts"));
    b.force_evaluations = r.get<std::int64_t>("a body's counters");
  }
  // The collision solver's part: what the engine checks against the world (sizes, the
  // primitives' range) it refuses in restore(); what no world can hold is refused here.
  CollisionCheckpoint& col = k.collision;
  const std::uint64_t colliding = r.count(8, "the collisions");
  for (std::uint64_t n = 0; n < colliding; ++n) {
    const auto b = r.get<std::int64_t>("the collisions");
    if (b < 0 || static_cast<std::uint64_t>(b) >= bodies || (n > 0 && b <= col.bodies.back()))
      Reader::malformed(
          fmt::format("its collisions name body {} of {} (or out of order)", b, bodies));
    col.bodies.push_back(static_cast<int>(b));
  }
  col.solves = r.get<std::int64_t>("the collisions");
  if (col.solves < 0)
    Reader::malformed(fmt::format("its collision solve count {} is negative", col.solves));
  col.candidates_valid = r.get<std::uint8_t>("the collisions") != 0;
  const std::uint64_t boxes = r.count(6 * sizeof(double), "the collision boxes");
  for (std::uint64_t n = 0; n < boxes; ++n) {
    const auto box = r.get<std::array<double, 6>>("the collision boxes");
    for (int a = 0; a < 3; ++a) {
      const double lo = box[static_cast<std::size_t>(a)], hi = box[static_cast<std::size_t>(a + 3)];
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
        Reader::malformed(fmt::format("collision box {} is not finite or inside out", n));
    }
    col.loose_boxes.push_back(box);
  }
  for (std::vector<CollisionPair>* pairs : {&col.vertex_triangle, &col.edge_edge}) {
    const char* what = pairs == &col.vertex_triangle ? "the vertex-triangle collision pairs"
                                                     : "the edge-edge collision pairs";
    const std::uint64_t count = r.count(8 * 8, what);
    for (std::uint64_t n = 0; n < count; ++n) {
      CollisionPair& p = pairs->emplace_back();
      for (int& primitive : p.primitives) {
        const auto index = r.get<std::int64_t>(what);
        if (index < 0 || index > INT_MAX)
          Reader::malformed(fmt::format("{}: primitive {} does not exist", what, index));
        primitive = static_cast<int>(index);
      }
      p.solve = r.get<std::int64_t>(what);
      p.normal = r.get<double>(what);
      p.friction = r.get<std::array<double, 3>>(what);
      p.recovery = r.get<double>(what);
      if (p.solve < -1 || p.solve > col.solves)
        Reader::malformed(
            fmt::format("{}: solve {} is not of its {} solves", what, p.solve, col.solves));
      // Impulses, N·s: finite, and the normal and recovery ones never negative (λ ≥ 0).
      if (!std::isfinite(p.normal) || !std::isfinite(p.recovery) || p.normal < 0.0 ||
          p.recovery < 0.0 || !std::isfinite(p.friction[0]) || !std::isfinite(p.friction[1]) ||
          !std::isfinite(p.friction[2]))
        Reader::malformed(
            fmt::format("{}: pair {} has an impulse not finite or negative", what, n));
    }
  }
  if (!col.candidates_valid &&
      (!col.loose_boxes.empty() || !col.vertex_triangle.empty() || !col.edge_edge.empty()))
    Reader::malformed("it has collision pairs without current candidates");
  CollisionStats& cs = col.stats;
  for (std::int64_t* n : {&cs.proximity, &cs.contact_sweeps, &cs.ccd, &cs.ccd_passes,
                          &cs.zone_rounds, &cs.zone_particles})
    *n = r.get<std::int64_t>("the collision counters");
  if (!r.bytes.empty()) Reader::malformed(fmt::format("{} bytes after its end", r.bytes.size()));
  return c;
}

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int error) {
  throw std::runtime_error(fmt::format("{} {}: {}", what, path.string(), std::strerror(error)));
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const RunCheckpoint& checkpoint) {
  const std::string body = payload(checkpoint);
  Writer w;
  w.bytes.append(magic);
  w.put(format_version);
  w.put(byte_order_mark);
  w.put(static_cast<std::uint64_t>(body.size()));
  w.bytes.append(body);
  w.put(fnv1a(body));

  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail("cannot create", tmp, errno);
  const char* data = w.bytes.data();
  std::size_t left = w.bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      fail("cannot write", tmp, error);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // On disk before the rename makes it the checkpoint, and the rename on disk before the run
  // goes on: a power cut then leaves the previous checkpoint or this one, never a torn file.
  if (::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail("cannot write", tmp, error);
  }
  if (::close(fd) != 0) fail("cannot write", tmp, errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename into", path, errno);
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) fail("cannot open", dir, errno);
  const int synced = ::fsync(dir_fd);
  const int error = errno;
  ::close(dir_fd);
  if (synced != 0) fail("cannot write", dir, error);
}

RunCheckpoint read_checkpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("cannot be read: {}", std::strerror(errno)));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string_view all(bytes);
  const std::string_view start = all.substr(0, magic.size());
  if (start != magic.substr(0, start.size()))
    throw CheckpointError(
        "is not a ressort checkpoint (it does not start with \"ressort checkpoint\")");
  if (all.size() < header_size)
    throw CheckpointError(
        fmt::format("is truncated: {} bytes, shorter than its header", all.size()));
  std::uint32_t version = 0, order = 0;
  std::uint64_t size = 0;
  std::memcpy(&version, all.data() + magic.size(), 4);
  std::memcpy(&order, all.data() + magic.size() + 4, 4);
  std::memcpy(&size, all.data() + magic.size() + 8, 8);
  if (order != byte_order_mark)
    throw CheckpointError("was written on a machine of the other byte order");
  if (version != format_version)
    throw CheckpointError(fmt::format(
        "is of checkpoint format {}, this ressort reads format {}: run the scene again from the "
        "start",
        version, format_version));
  if (size > all.size() || all.size() - header_size < size + 8)
    throw CheckpointError(fmt::format("is truncated: {} bytes, its header announces {}", all.size(),
                                      header_size + size + 8));
  if (all.size() != header_size + size + 8)
    throw CheckpointError(
        fmt::format("is malformed: {} bytes after its end", all.size() - (header_size + size + 8)));
  const std::string_view body = all.substr(header_size, size);
  std::uint64_t sum = 0;
  std::memcpy(&sum, all.data() + header_size + size, 8);
  if (sum != fnv1a(body))
    throw CheckpointError("is corrupted: its checksum does not match its contents");
  return parse(body);
}

std::uint64_t inputs_hash(const std::vector<std::filesystem::path>& files) {
  std::string hashes;  // each file's hash, 8 bytes, in order: a change to any one changes it
  for (const std::filesystem::path& path : files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot read {}", path.string()));
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::uint64_t h = fnv1a(bytes);
    hashes.append(reinterpret_cast<const char*>(&h), sizeof h);
  }
  return fnv1a(hashes);
}

}  // namespace ressort::cli
