#include "input_log.hpp"

#include <sstream>
#include <stdexcept>

#include "simulation.hpp"

namespace ressort::playground {

std::string params_line(const Params& p) {
  std::ostringstream out;
  out << "params " << integrator_name(p.integrator) << ' ' << hex(p.dt) << ' ' << p.max_substeps
      << ' ' << hex(p.stiffness_scale) << ' ' << hex(p.damping_scale) << ' ' << hex(p.drag) << ' '
      << p.gravity_on;
  for (int k = 0; k < 3; ++k) out << ' ' << hex(p.gravity[k]);
  out << ' ' << p.wind_on;
  for (int k = 0; k < 3; ++k) out << ' ' << hex(p.wind[k]);
  out << ' ' << hex(p.wind_density) << ' ' << p.reset_on_blow_up;
  return out.str();
}

Params params_from_line(std::istringstream& in) {
  Params p;
  std::string name;
  in >> name;
  const std::optional<Integrator> integrator = integrator_from_name(name);
  if (!integrator) throw std::runtime_error("unknown integrator '" + name + "'");
  p.integrator = *integrator;
  p.dt = read_double(in);
  in >> p.max_substeps;
  p.stiffness_scale = read_double(in);
  p.damping_scale = read_double(in);
  p.drag = read_double(in);
  in >> p.gravity_on;
  p.gravity = read_vector(in);
  in >> p.wind_on;
  p.wind = read_vector(in);
  p.wind_density = read_double(in);
  in >> p.reset_on_blow_up;
  if (!in) throw std::runtime_error("incomplete params line");
  return p;
}

std::size_t replay_frame(Simulation& sim, const Recording& recording, std::size_t next) {
  while (next < recording.lines.size()) {
    const std::string& line = recording.lines[next++];
    std::istringstream in(line);
    std::string kind;
    in >> kind;
    try {
      if (kind == "frame") {
        sim.frame(read_double(in));
        return next;
      } else if (kind == "step") {
        sim.single_step();
        return next;
      } else if (kind == "grab") {
        Ray ray;
        ray.origin = read_vector(in);
        ray.direction = read_vector(in);
        const double k = read_double(in);
        sim.grab(ray, k, read_double(in));
      } else if (kind == "move") {
        sim.move_grab(read_vector(in));
      } else if (kind == "release") {
        sim.release();
      } else if (kind == "reset") {
        sim.reset();
      } else if (kind == "params") {
        sim.set_params(params_from_line(in));
      } else {
        throw RecordingError("unknown input '" + kind + "'");
      }
    } catch (const std::exception& e) {
      throw RecordingError("recording line '" + line + "': " + e.what());
    }
  }
  return next;
}

}  // namespace ressort::playground
