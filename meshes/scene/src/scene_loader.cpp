#include "ressort/scene/scene_loader.hpp"

#include "ressort/meshes/body_def.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "json_file.hpp"
#include "json_node.hpp"
#include "mesh_section.hpp"
#include "overrides.hpp"
#include "ressort/definition.hpp"
#include "ressort/integrator.hpp"

namespace ressort::scene {

namespace {

using detail::Json;
using detail::JsonNode;

/// "explicit-euler, semi-implicit-euler, ...": every name the "integrator" key accepts.
std::string integrator_names() {
  std::string names;
  for (const Integrator integrator : all_integrators()) {
    names += (names.empty() ? "" : ", ") + std::string(integrator_name(integrator));
  }
  return names;
}

// The JSON is read for types and shapes only; every rule on the values (masses > 0, stiffness
// > 0, indices in range, pins listed once, μd ≤ μs, ...) is the engine's: check_body,
// check_collider and check_settings (ressort/definition.hpp), whose paths are this format's
// JSON pointers. So a rule is written once, and a scene says exactly what World::add_body would.

/// Throws the engine validator's finding as a SceneError: "<file>: <pointer>: <problem> ...".
void refuse(std::string_view file, const std::string& prefix, const DefinitionIssue& issue) {
  DefinitionIssue at = issue;
  at.path = prefix + issue.path;
  throw SceneError(std::string(file) + ": " + at.message());
}

/// An integer index as written (whether it names a particle is the validator's question).
int raw_index(const JsonNode& node, std::string_view fix) {
  const double d = node.number(fix);
  if (d != std::floor(d)) node.fail("must be an integer particle index", fix);
  // Beyond int it cannot name a particle; say so here, where the value is still exact.
  if (!(std::abs(d) < 2147483647.0)) node.fail("particle index out of range", fix);
  return static_cast<int>(d);
}

/// "particles": positions, velocities and masses.
void read_particles(const JsonNode& root, BodyDef& def) {
  const JsonNode particles =
      root.member("particles", "an array of particles {\"position\": [x, y, z], \"mass\": m}");
  const std::size_t n = particles.expect_array("an array of particles", 1);
  const auto count = static_cast<Eigen::Index>(n);
  def.masses.resize(count);
  def.positions.resize(3, count);
  def.velocities.setZero(3, count);
  for (std::size_t i = 0; i < n; ++i) {
    const JsonNode particle = particles.element(i);
    const auto col = static_cast<Eigen::Index>(i);
    particle.expect_object({"position", "velocity", "mass"},
                           "a particle {\"position\": [x, y, z], \"mass\": m}");
    def.positions.col(col) =
        particle.member("position", "position [x, y, z] in m").vector3("position [x, y, z] in m");
    if (const auto velocity = particle.optional_member("velocity")) {
      def.velocities.col(col) = velocity->vector3("velocity [vx, vy, vz] in m/s, default 0");
    }
    def.masses[col] = particle.member("mass", "mass in kg, > 0").number("mass in kg, > 0");
  }
}

/// "pins": indices of particles that never move.
void read_pins(const JsonNode& root, BodyDef& def) {
  const auto pins = root.optional_member("pins");
  if (!pins) return;
  const std::size_t n = pins->expect_array("an array of the indices of the pinned particles");
  for (std::size_t k = 0; k < n; ++k) {
    def.pins.push_back(raw_index(pins->element(k), "index of a pinned particle"));
  }
}

/// "springs": Hooke springs with axial damping; rest length defaults to the initial distance
/// (filled in once the ends are known to be valid: `defaulted` lists those springs).
void read_springs(const JsonNode& root, BodyDef& def, std::vector<std::size_t>& defaulted) {
  const auto springs = root.optional_member("springs");
  if (!springs) return;
  const std::size_t n =
      springs->expect_array("an array of springs {\"particles\": [i, j], \"stiffness\": k}");
  def.springs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const JsonNode node = springs->element(k);
    node.expect_object({"particles", "stiffness", "rest_length", "damping"},
                       "a spring {\"particles\": [i, j], \"stiffness\": k}");
    constexpr std::string_view ends_fix = "the indices [i, j] of the two particles it joins";
    const JsonNode ends = node.member("particles", ends_fix);
    if (ends.expect_array(ends_fix) != 2) {
      ends.fail("must be an array of 2 particle indices", ends_fix);
    }
    Spring spring;
    spring.i = raw_index(ends.element(0), ends_fix);
    spring.j = raw_index(ends.element(1), ends_fix);
    constexpr std::string_view k_fix = "spring stiffness k in N/m, > 0, e.g. 100";
    spring.stiffness = node.member("stiffness", k_fix).number(k_fix);
    if (const auto rest = node.optional_member("rest_length")) {
      spring.rest_length = rest->number(
          "rest length L0 in m, >= 0; omit it to use the initial "
          "distance");
    } else {
      defaulted.push_back(k);
    }
    if (const auto damping = node.optional_member("damping")) {
      spring.damping = damping->number("axial damping c in N·s/m, >= 0, default 0");
    }
    def.springs.push_back(spring);
  }
}

/// "forces": each term is built only when its key is present; gravity is the world's.
void read_forces(const JsonNode& root, BodyDef& def, std::optional<Eigen::Vector3d>& gravity) {
  const auto forces = root.optional_member("forces");
  if (!forces) return;
  forces->expect_object({"gravity", "viscous_drag", "gravitation", "constant"},
                        "an object of force terms, each optional");
  if (const auto g = forces->optional_member("gravity")) {
    constexpr std::string_view fix =
        "gravity acceleration [gx, gy, gz] in m/s², e.g. [0, -9.81, 0]";
    g->expect_object({"acceleration"}, fix);
    gravity = g->member("acceleration", fix).vector3(fix);
  }
  if (const auto drag = forces->optional_member("viscous_drag")) {
    constexpr std::string_view fix =
        "drag coefficient ν in N·s/m, >= 0: force -ν v on each particle";
    drag->expect_object({"coefficient"}, fix);
    def.viscous_drag = drag->member("coefficient", fix).number(fix);
  }
  if (const auto gravitation = forces->optional_member("gravitation")) {
    gravitation->expect_object({"constant", "softening"}, "pairwise gravitation {\"constant\": G}");
    Gravitation term;
    if (const auto g = gravitation->optional_member("constant")) {
      term.constant = g->number("gravitational constant G in N·m²/kg², > 0, default 6.674e-11");
    }
    if (const auto eps = gravitation->optional_member("softening")) {
      term.softening = eps->number("Plummer softening length in m, >= 0, default 0");
    }
    def.gravitation = term;
  }
  if (const auto constant = forces->optional_member("constant")) {
    constexpr std::string_view fix =
        "a constant force {\"particle\": i, \"force\": [fx, fy, fz] in N}";
    const std::size_t n = constant->expect_array("an array of constant forces");
    for (std::size_t k = 0; k < n; ++k) {
      const JsonNode node = constant->element(k);
      node.expect_object({"particle", "force"}, fix);
      ConstantForce load;
      load.particle = raw_index(node.member("particle", fix), fix);
      load.force = node.member("force", fix).vector3("force [fx, fy, fz] in N");
      def.constant_forces.push_back(load);
    }
  }
}

/// Degrees to radians: scene files give angles in degrees, as the course does.
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

/// A unit vector; a zero vector cannot give a direction.
Eigen::Vector3d direction(const JsonNode& node, std::string_view fix) {
  const Eigen::Vector3d v = node.vector3(fix);
  if (v.norm() == 0.0) node.fail("must not be the zero vector", fix);
  return v.normalized();
}

/// The shape of one collider: exactly one of "plane", "incline", "sphere", "box", "capsule".
decltype(Collider::shape) read_shape(const JsonNode& node) {
  constexpr std::string_view shapes = "one of plane, incline, sphere, box, capsule";
  std::optional<JsonNode> found;
  std::string kind;
  for (const char* key : {"plane", "incline", "sphere", "box", "capsule"}) {
    if (auto member = node.optional_member(key)) {
      if (found)
        node.fail("has two shapes, " + kind + " and " + key, "give one shape per collider");
      found = member;
      kind = key;
    }
  }
  if (!found) node.fail("has no shape", shapes);
  const JsonNode& shape = *found;
  if (kind == "plane") {
    constexpr std::string_view fix =
        "a plane {\"normal\": [nx, ny, nz], \"point\": [x, y, z] in m}";
    shape.expect_object({"normal", "point"}, fix);
    const Eigen::Vector3d n = direction(shape.member("normal", fix), "outward normal [nx, ny, nz]");
    const auto point = shape.optional_member("point");
    return plane_through(point ? point->vector3("a point of the plane in m, default the origin")
                               : Eigen::Vector3d::Zero(),
                         n);
  }
  if (kind == "incline") {
    constexpr std::string_view fix =
        "an incline {\"angle_deg\": α} rising towards -x about the z axis, through \"point\"";
    shape.expect_object({"angle_deg", "point"}, fix);
    const JsonNode angle = shape.member("angle_deg", fix);
    const double a = angle.number("slope angle in degrees, in [0, 90), e.g. 20");
    if (!(a >= 0.0 && a < 90.0)) angle.fail("must be in [0, 90) degrees", "e.g. 20");
    Plane p = incline(radians(a));
    if (const auto point = shape.optional_member("point")) {
      p = plane_through(point->vector3("a point of the incline in m, default the origin"),
                        p.normal);
    }
    return p;
  }
  if (kind == "sphere") {
    constexpr std::string_view fix = "a sphere {\"center\": [x, y, z] in m, \"radius\": r in m}";
    shape.expect_object({"center", "radius"}, fix);
    return Sphere{shape.member("center", fix).vector3("centre [x, y, z] in m"),
                  shape.member("radius", fix).number("radius in m, > 0")};
  }
  if (kind == "box") {
    constexpr std::string_view fix =
        "a box {\"center\": [x, y, z], \"half_extents\": [hx, hy, hz] in m, \"rotation\": "
        "{\"axis\": [ax, ay, az], \"angle_deg\": θ}}";
    shape.expect_object({"center", "half_extents", "rotation"}, fix);
    Box box;
    box.center = shape.member("center", fix).vector3("centre [x, y, z] in m");
    const JsonNode half = shape.member("half_extents", fix);
    box.half_extents = half.vector3("half extents [hx, hy, hz] in m, each > 0");
    if (const auto rotation = shape.optional_member("rotation")) {
      constexpr std::string_view rfix = "a rotation {\"axis\": [ax, ay, az], \"angle_deg\": θ}";
      rotation->expect_object({"axis", "angle_deg"}, rfix);
      const Eigen::Vector3d axis = direction(rotation->member("axis", rfix), "rotation axis");
      const double angle = rotation->member("angle_deg", rfix).number("rotation angle in degrees");
      box.rotation = Eigen::AngleAxisd(radians(angle), axis).toRotationMatrix();
    }
    return box;
  }
  constexpr std::string_view fix =
      "a capsule {\"a\": [x, y, z], \"b\": [x, y, z] in m, \"radius\": r in m}";
  shape.expect_object({"a", "b", "radius"}, fix);
  return Capsule{shape.member("a", fix).vector3("segment end a in m"),
                 shape.member("b", fix).vector3("segment end b in m"),
                 shape.member("radius", fix).number("radius in m, > 0")};
}

/// "colliders": supports with Coulomb friction (μd ≤ μs) and restitution; absent = no contact.
void read_colliders(const JsonNode& root, Scene& scene, std::string_view file) {
  const auto colliders = root.optional_member("colliders");
  if (!colliders) return;
  const std::size_t n = colliders->expect_array(
      "an array of colliders {\"plane\": {...}, \"static_friction\": μs, \"dynamic_friction\": "
      "μd}");
  for (std::size_t k = 0; k < n; ++k) {
    const JsonNode node = colliders->element(k);
    node.expect_object({"plane", "incline", "sphere", "box", "capsule", "static_friction",
                        "dynamic_friction", "restitution", "velocity"},
                       "a collider: one shape plus optional friction, restitution, velocity");
    Collider c;
    c.shape = read_shape(node);
    if (const auto mu = node.optional_member("static_friction")) {
      c.surface.static_friction = mu->number("static friction coefficient μs, >= 0, default 0");
    }
    if (const auto mu = node.optional_member("dynamic_friction")) {
      c.surface.dynamic_friction = mu->number("dynamic friction coefficient μd, >= 0, default 0");
    }
    if (const auto e = node.optional_member("restitution")) {
      c.surface.restitution = e->number("restitution e in [0, 1], default 0");
    }
    if (const auto v = node.optional_member("velocity")) {
      c.velocity = v->vector3("collider velocity [vx, vy, vz] in m/s, default 0");
    }
    if (const auto bad = check_collider(c)) refuse(file, node.pointer(), *bad);
    scene.model.colliders.push_back(std::move(c));
  }
}

/// "solver" (implicit Euler's CG) and "guard" (blow-up checks); defaults are WorldSettings'.
void read_settings(const JsonNode& root, WorldSettings& settings) {
  constexpr std::int64_t kAny = 1LL << 40;  // the range is check_settings'
  if (const auto solver = root.optional_member("solver")) {
    solver->expect_object({"tolerance", "max_iterations"}, "implicit-euler's CG settings");
    if (const auto tolerance = solver->optional_member("tolerance")) {
      settings.solver.tolerance =
          tolerance->number("CG relative residual tolerance, > 0, e.g. 1e-10");
    }
    if (const auto iterations = solver->optional_member("max_iterations")) {
      constexpr std::string_view fix = "CG iteration cap per step, e.g. 1000";
      const std::int64_t cap = iterations->integer(-kAny, kAny, fix);
      if (cap > 1'000'000'000) iterations->fail("must be <= 1000000000", fix);
      settings.solver.max_iterations = static_cast<int>(cap);
    }
  }
  if (const auto guard = root.optional_member("guard")) {
    guard->expect_object({"enabled", "max_coordinate", "energy_factor"}, "blow-up guard settings");
    if (const auto enabled = guard->optional_member("enabled")) {
      settings.guard.enabled = enabled->boolean("true to check every step for blow-up");
    }
    if (const auto max = guard->optional_member("max_coordinate")) {
      settings.guard.max_coordinate = max->number("largest |coordinate| in m, > 0, e.g. 1e10");
    }
    if (const auto factor = guard->optional_member("energy_factor")) {
      settings.guard.energy_factor =
          factor->number("allowed energy growth factor, e.g. 10; <= 0 turns the check off");
    }
  }
}

/// A scene's body definition from a mesh network (its particles, pins and springs).
BodyDef mesh_body(const Model& model, const State& initial) {
  BodyDef def;
  def.positions = initial.x;
  def.velocities = initial.v;
  def.masses = model.mass;
  def.springs = model.springs;
  for (int i = 0; i < model.size(); ++i)
    if (model.is_pinned(i)) def.pins.push_back(i);
  return def;
}

/// The whole scene from a validated-as-we-go document.
Scene read_scene(const JsonNode& root, const std::filesystem::path& file,
                 std::string_view file_name) {
  root.expect_object({"$schema", "name", "integrator", "dt", "duration", "frame_rate", "particles",
                      "pins", "springs", "mesh", "forces", "colliders", "solver", "guard"},
                     "a scene is an object; see meshes/scene/README.md");
  Scene scene;
  scene.source = file;
  if (const auto schema = root.optional_member("$schema"))
    schema->string("the schema's path or URL");
  const auto name = root.optional_member("name");
  scene.name = name ? name->string("the scene's name") : file.stem().string();

  const std::string names = integrator_names();
  const JsonNode integrator = root.member("integrator", "one of: " + names);
  const auto scheme = integrator_from_name(integrator.string("one of: " + names));
  if (!scheme) integrator.fail("unknown integrator", "one of: " + names);
  scene.settings.integrator = *scheme;

  constexpr std::string_view dt_fix = "time step h in s, > 0, e.g. 1e-3";
  constexpr std::string_view duration_fix = "simulated time in s, > 0, e.g. 2";
  constexpr std::string_view rate_fix = "output frames per simulated second, > 0, e.g. 100";
  const JsonNode dt = root.member("dt", dt_fix);
  const JsonNode duration = root.member("duration", duration_fix);
  scene.settings.dt = dt.number(dt_fix);
  if (const auto bad = check_settings(scene.settings)) refuse(file_name, "", *bad);
  scene.duration = duration.positive(duration_fix);
  scene.frame_rate = root.member("frame_rate", rate_fix).positive(rate_fix);
  // A run takes round(duration / dt) steps: at least one, and few enough to count in an int64.
  const double steps = std::round(scene.duration / scene.settings.dt);
  if (!(steps >= 1)) {
    duration.fail("is less than half a step of dt = " + detail::render(scene.settings.dt) + " s",
                  "make the duration at least dt");
  }
  if (!(steps <= 1e12)) {
    dt.fail("gives more than 1e12 steps over the duration",
            "use a larger dt or a shorter duration");
  }

  // The body: the mesh's network, or the particles, pins and springs of the file; then the
  // force terms; checked by the engine's validator before anything is built from it.
  BodyDef def;
  std::vector<std::size_t> defaulted_rest;
  if (const auto mesh = root.optional_member("mesh")) {
    detail::read_mesh(root, *mesh, file, scene);  // particles, pins, springs: the mesh's
    def = mesh_body(scene.model, scene.initial);
  } else {
    read_particles(root, def);
    read_pins(root, def);
    read_springs(root, def, defaulted_rest);
  }
  std::optional<Eigen::Vector3d> gravity;
  read_forces(root, def, gravity);
  if (const auto bad = check_body(def)) refuse(file_name, "", *bad);
  for (const std::size_t k : defaulted_rest) {
    Spring& s = def.springs[k];
    s.rest_length = (def.positions.col(s.j) - def.positions.col(s.i)).norm();
  }
  scene.model = to_model(def);
  scene.model.gravity = gravity;
  scene.initial = initial_state(def);
  // The one body: its surface (a mesh's triangles and embedding) for drawing and contact.
  if (scene.mesh) {
    const BodyDef surface = meshes::body_def(*scene.mesh);
    def.triangles = surface.triangles;
    def.embedding = surface.embedding;
  }
  scene.bodies.push_back(SceneBody{scene.name, def, scene.mesh, 0});

  read_colliders(root, scene, file_name);
  read_settings(root, scene.settings);
  if (const auto bad = check_settings(scene.settings)) refuse(file_name, "", *bad);
  return scene;
}

}  // namespace

Scene load_scene(const std::filesystem::path& file, std::span<const std::string> overrides) {
  // Messages name the file by its file name, as a user sees it in a listing.
  const std::string name = file.filename().string();
  Json doc = detail::read_json_file(file, name);
  detail::apply_overrides(doc, overrides, name);
  return read_scene(JsonNode(doc, "", name), file, name);
}

}  // namespace ressort::scene
