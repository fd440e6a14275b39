#include "recording.hpp"

#include <cstdio>
#include <cstdlib>

namespace ressort::playground {

double read_double(std::istringstream& in) {
  std::string token;
  in >> token;
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);  // reads hexadecimal floats exactly
  if (token.empty() || *end != '\0') throw std::runtime_error("bad number '" + token + "'");
  return value;
}

Eigen::Vector3d read_vector(std::istringstream& in) {
  const double x = read_double(in), y = read_double(in), z = read_double(in);
  return {x, y, z};
}

std::string hex(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

std::uint64_t state_hash(const World& world) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      h ^= bytes[i];
      h *= 1099511628211ull;
    }
  };
  for (BodyId body : world.bodies()) {
    const State& s = world.state(body);
    mix(s.x.data(), sizeof(double) * static_cast<std::size_t>(s.x.size()));
    mix(s.v.data(), sizeof(double) * static_cast<std::size_t>(s.v.size()));
  }
  const std::int64_t steps = world.step_count();
  mix(&steps, sizeof steps);
  return h;
}

InputRecorder::InputRecorder(const std::filesystem::path& file, const std::string& header)
    : file_(file), out_(file) {
  out_ << header << '\n';
  if (!out_) throw std::runtime_error("cannot write " + file.string());
}

void InputRecorder::line(const std::string& text) { out_ << text << '\n'; }

void InputRecorder::finish(std::int64_t frames, std::uint64_t hash) {
  char text[64];
  std::snprintf(text, sizeof text, "end %lld %016llx", static_cast<long long>(frames),
                static_cast<unsigned long long>(hash));
  out_ << text << '\n';
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + file_.string());
}

Recording read_recording(const std::filesystem::path& file, const std::string& header) {
  std::ifstream in(file);
  if (!in) throw RecordingError(file.string() + ": cannot read the recording");
  std::string line;
  if (!std::getline(in, line) || line != header) {
    throw RecordingError(file.string() + ": not a recording (first line must be '" + header + "')");
  }
  Recording recording;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    if (recording.finished) {
      throw RecordingError(file.string() + ":" + std::to_string(number) +
                           ": input after the end line");
    }
    if (line.rfind("end ", 0) == 0) {
      long long frames = 0;
      unsigned long long hash = 0;
      if (std::sscanf(line.c_str(), "end %lld %llx", &frames, &hash) != 2) {
        throw RecordingError(file.string() + ":" + std::to_string(number) + ": bad end line '" +
                             line + "'");
      }
      recording.finished = true;
      recording.hash = hash;
      continue;
    }
    if (line.rfind("frame ", 0) == 0 || line == "step") ++recording.frames;
    recording.lines.push_back(line);
  }
  return recording;
}

}  // namespace ressort::playground
