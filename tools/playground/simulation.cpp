#include "simulation.hpp"

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "input_log.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/stability.hpp"

namespace ressort::playground {
namespace {

constexpr std::size_t energy_samples = 600;  // 10 s at 60 frames per second
constexpr std::size_t event_lines = 12;

bool is_scene_file(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

/// A bare mesh becomes a scene of its own: the scene loader then does the import, the checks and
/// the messages exactly as for a scene's "mesh" section. A cloth of 1 kg with the hanging cloth's
/// springs, implicit Euler (stable whatever the mesh's edge lengths), falling onto a floor
/// 0.25 m below it (placed after a first load has given the mesh's bounds).
scene::Scene load_mesh_scene(const std::filesystem::path& mesh,
                             const std::vector<std::string>& sets) {
  if (!std::filesystem::exists(mesh)) {
    throw scene::SceneError(mesh.string() + ": no such file");
  }
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("ressort-playground-" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(file);
    // JSON strings need their backslashes and quotes escaped; a path rarely has either.
    std::string path = std::filesystem::absolute(mesh).string();
    std::string escaped;
    for (char c : path) {
      if (c == '\\' || c == '"') escaped += '\\';
      escaped += c;
    }
    out << R"({"name": ")" << mesh.stem().string() << R"(", "integrator": "implicit-euler",)"
        << R"( "dt": 0.004166666666666667, "duration": 10, "frame_rate": 60,)"
        << R"( "mesh": {"file": ")" << escaped << R"(", "mass": {"total": 1.0},)"
        << R"( "springs": {"structural": {"stiffness": 1000, "damping": 0.05},)"
        << R"( "shear": {"stiffness": 1000, "damping": 0.05},)"
        << R"( "bending": {"stiffness": 100, "damping": 0.05}}},)"
        << R"( "forces": {"gravity": {"acceleration": [0, -9.81, 0]}}})";
  }
  struct Remove {
    std::filesystem::path file;
    ~Remove() {
      std::error_code ignored;
      std::filesystem::remove(file, ignored);
    }
  } remove{file};
  // A problem is the mesh's, not the temporary file's: name the mesh in the message.
  auto load_as_mesh = [&](const std::vector<std::string>& overrides) {
    try {
      return scene::load_scene(file, overrides);
    } catch (const scene::SceneError& e) {
      std::string what = e.what();
      const std::string temporary = file.filename().string();
      for (auto at = what.find(temporary); at != std::string::npos; at = what.find(temporary)) {
        what.replace(at, temporary.size(), mesh.filename().string());
      }
      throw scene::SceneError(what);
    }
  };
  const scene::Scene bare = load_as_mesh(sets);
  const double floor = bare.initial.x.row(1).minCoeff() - 0.25;
  std::vector<std::string> with_floor = sets;
  with_floor.insert(with_floor.begin(),
                    "/colliders=[{\"plane\": {\"normal\": [0, 1, 0], \"point\": [0, " +
                        std::to_string(floor) +
                        ", 0]}, \"static_friction\": 0.5, \"dynamic_friction\": 0.4}]");
  scene::Scene scene = load_as_mesh(with_floor);
  scene.source = mesh;
  return scene;
}

scene::Scene load(const std::filesystem::path& file, const std::vector<std::string>& sets) {
  if (is_scene_file(file)) return scene::load_scene(file, sets);
  return load_mesh_scene(file, sets);
}

WorldSettings settings_of(const scene::Scene& scene, const Params& p) {
  WorldSettings settings = scene.settings;
  settings.integrator = p.integrator;
  settings.dt = p.dt;
  settings.max_substeps = p.max_substeps;
  settings.policy = p.reset_on_blow_up ? BlowUpPolicy::reset_body : BlowUpPolicy::refuse;
  return settings;
}

/// The world a game builds (engine/README.md §12): the scene's gravity and colliders and one
/// body per scene body, with its surface. scene::make_world would give a scene of one body
/// without collisions the study world of its network, which has no surface to draw or grab.
World make_game_world(const scene::Scene& scene, const WorldSettings& settings) {
  World world(settings, scene.model.gravity);
  for (const Collider& c : scene.model.colliders) world.add_collider(c);
  for (std::size_t k = 0; k < scene.bodies.size(); ++k) world.add_body(scene::body_def(scene, k));
  return world;
}

}  // namespace

Simulation::Simulation(const std::filesystem::path& file, const std::vector<std::string>& sets)
    : scene_(load(file, sets)), world_(make_game_world(scene_, scene_.settings)) {
  params_.integrator = scene_.settings.integrator;
  params_.dt = scene_.settings.dt;
  params_.max_substeps = scene_.settings.max_substeps;
  params_.gravity_on = scene_.model.gravity.has_value();
  if (scene_.model.gravity) params_.gravity = *scene_.model.gravity;
  params_.drag = scene_.model.viscous_drag;
  // A game's policy: a blow-up resets the body instead of freezing the world.
  world_.set_policy(BlowUpPolicy::reset_body);
  update_warning();
}

void Simulation::set_params(const Params& next) {
  if (next == params_) return;
  const Params old = params_;
  params_ = next;
  if (recorder_) recorder_->line(params_line(next));
  if (next.integrator != old.integrator) world_.set_integrator(next.integrator);
  if (next.dt != old.dt) world_.set_dt(next.dt);
  if (next.max_substeps != old.max_substeps) world_.set_max_substeps(next.max_substeps);
  if (next.reset_on_blow_up != old.reset_on_blow_up) {
    world_.set_policy(next.reset_on_blow_up ? BlowUpPolicy::reset_body : BlowUpPolicy::refuse);
  }
  for (BodyId body : world_.bodies()) {
    if (next.stiffness_scale != old.stiffness_scale) {
      world_.set_stiffness_scale(body, next.stiffness_scale);
    }
    if (next.damping_scale != old.damping_scale) {
      world_.set_damping_scale(body, next.damping_scale);
    }
    if (next.drag != old.drag) world_.set_drag(body, next.drag);
  }
  if (next.gravity_on != old.gravity_on || next.gravity != old.gravity) {
    world_.set_gravity(next.gravity_on ? std::optional(next.gravity) : std::nullopt);
  }
  if (next.wind_on != old.wind_on || next.wind != old.wind ||
      next.wind_density != old.wind_density) {
    world_.set_wind(next.wind_on ? std::optional(Wind{next.wind, next.wind_density})
                                 : std::nullopt);
  }
  if (next.integrator != old.integrator || next.dt != old.dt ||
      next.stiffness_scale != old.stiffness_scale || next.damping_scale != old.damping_scale ||
      next.drag != old.drag) {
    update_warning();
  }
}

void Simulation::apply_all() {
  for (BodyId body : world_.bodies()) {
    if (params_.stiffness_scale != 1.0) world_.set_stiffness_scale(body, params_.stiffness_scale);
    if (params_.damping_scale != 1.0) world_.set_damping_scale(body, params_.damping_scale);
    if (params_.drag != world_.model(body).viscous_drag) world_.set_drag(body, params_.drag);
  }
  const std::optional<Eigen::Vector3d> gravity =
      params_.gravity_on ? std::optional(params_.gravity) : std::nullopt;
  if (gravity != scene_.model.gravity) world_.set_gravity(gravity);
  if (params_.wind_on) world_.set_wind(Wind{params_.wind, params_.wind_density});
}

void Simulation::reset() {
  if (recorder_) recorder_->line("reset");
  world_ = make_game_world(scene_, settings_of(scene_, params_));
  apply_all();
  frames_ = 0;
  energy_.clear();
  events_.push_back({0, "reset: world rebuilt from the scene with the panel's values"});
  if (events_.size() > event_lines) events_.pop_front();
}

void Simulation::frame(double frame_dt) {
  if (paused) return;
  if (recorder_) recorder_->line("frame " + hex(frame_dt));
  ++played_;
  const FrameReport& report = world_.step(frame_dt);
  if (frame_dt > 0.0) {
    constexpr double weight = 1.0 / 60.0;  // exponential average over about a second of frames
    dropped_fraction_ += weight * (report.dropped_time / frame_dt - dropped_fraction_);
  }
  record_after_step();
}

void Simulation::single_step() {
  if (recorder_) recorder_->line("step");
  ++played_;
  world_.step();
  record_after_step();
}

void Simulation::record_after_step() {
  ++frames_;
  for (const BodyEvent& event : world_.events()) {
    events_.push_back(
        {frames_, (event.reset ? "body reset: " : "refused: ") + event.status.message()});
    if (events_.size() > event_lines) events_.pop_front();
  }
  double energy = 0.0;
  for (BodyId body : world_.bodies()) energy += world_.energy(body).total();
  energy_.push_back(static_cast<float>(energy));
  if (energy_.size() > energy_samples) energy_.erase(energy_.begin());
}

std::optional<SurfaceHit> Simulation::grab(const Ray& ray, double stiffness, double damping) {
  if (recorder_) {
    std::string line = "grab";
    for (const Eigen::Vector3d* v : {&ray.origin, &ray.direction}) {
      for (int k = 0; k < 3; ++k) line += ' ' + hex((*v)[k]);
    }
    recorder_->line(line + ' ' + hex(stiffness) + ' ' + hex(damping));
  }
  return world_.grab(ray, stiffness, damping);
}

void Simulation::move_grab(const Eigen::Vector3d& target) {
  if (recorder_)
    recorder_->line("move " + hex(target.x()) + ' ' + hex(target.y()) + ' ' + hex(target.z()));
  world_.move_grab(target);
}

void Simulation::release() {
  if (recorder_) recorder_->line("release");
  world_.release();
}

std::string Simulation::refusal() const {
  const StepStatus& status = world_.status();
  return status.ok() ? std::string() : status.message();
}

Eigen::AlignedBox3d Simulation::initial_bounds() const {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < scene_.initial.x.cols(); ++i) box.extend(scene_.initial.x.col(i));
  return box;
}

/// The warning `ressort run` prints (tools/ressort/run_command.cpp), for the panel's values: the
/// scene's network with its springs scaled as the panel scales them, linearized at the initial
/// state (engine/README.md §6.1).
void Simulation::update_warning() {
  warning_.clear();
  Model model = scene_.model;
  if (model.springs.empty() && !model.gravitation) return;
  for (Spring& spring : model.springs) {
    spring.stiffness *= params_.stiffness_scale;
    spring.damping *= params_.damping_scale;
  }
  model.viscous_drag = params_.drag;
  const double omega = estimate_omega_max(model, scene_.initial.x).power_iteration;
  const std::optional<double> limit =
      damped_stable_step(model, scene_.initial.x, params_.integrator, omega);
  char line[256];
  if (!limit) {
    std::snprintf(line, sizeof line, "%s is unstable at every h on these springs",
                  std::string(integrator_name(params_.integrator)).c_str());
    warning_ = line;
  } else if (!std::isinf(*limit) && params_.dt > *limit) {
    std::snprintf(line, sizeof line,
                  "h = %.3g s exceeds the largest stable step of %s, %.3g s (omega_max = %.3g "
                  "rad/s): use h < %.3g s or implicit-euler",
                  params_.dt, std::string(integrator_name(params_.integrator)).c_str(), *limit,
                  omega, 0.9 * *limit);
    warning_ = line;
  }
}

}  // namespace ressort::playground
