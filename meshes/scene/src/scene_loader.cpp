#include "ressort/scene/scene_loader.hpp"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>

#include "bodies_apart.hpp"
#include "body_section.hpp"
#include "json_file.hpp"
#include "json_node.hpp"
#include "overrides.hpp"
#include "ressort/collider.hpp"
#include "ressort/definition.hpp"
#include "ressort/integrator.hpp"

namespace ressort::scene {

namespace {

using detail::BodyForm;
using detail::BodyRead;
using detail::Json;
using detail::JsonNode;
using detail::read_body;
using detail::refuse;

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

/// A particle is inside a collider when it is farther in than this, m: a body placed exactly on a
/// surface (a jelly on its floor, a mesh vertex at y = 0 computed as −1e-17) is not.
constexpr double kInsideTolerance = 1e-9;

/// What start_outside() does with the particles inside a collider.
enum class Inside {
  refuse,      // the scene is bad input
  push_out,    // they are moved onto the surface
  still_there  // after the push-out: bad input too
};

/// The bodies' particles inside collider `c` (`node`) at t = 0 (engine/README.md §8.6): moved
/// onto its surface along its outward normal, or the scene is refused, naming the collider, the
/// body and how many particles.
void start_outside(const JsonNode& node, const Collider& c, Scene& scene, Inside what) {
  const bool push_out = what == Inside::push_out;
  for (const SceneBody& body : scene.bodies) {
    int inside = 0;
    double deepest = 0.0;
    for (int i = body.first_particle; i < body.first_particle + body.size(); ++i) {
      const SurfaceDistance d = surface_distance(c, scene.initial.x.col(i));
      if (!(d.distance < -kInsideTolerance)) continue;
      ++inside;
      deepest = std::max(deepest, -d.distance);
      if (!push_out) continue;
      const Eigen::Vector3d x = scene.initial.x.col(i) - d.distance * d.normal;
      scene.initial.x.col(i) = x;
    }
    if (inside == 0 || push_out) continue;
    const std::string problem =
        std::to_string(inside) + " of the " + std::to_string(body.size()) + " particles of body '" +
        body.name + "' " + (what == Inside::refuse ? "start" : "are still") +
        " inside this collider (the deepest " + detail::render(deepest) + " m below its surface)";
    if (what == Inside::refuse) {
      node.fail(problem,
                "move the body out of it (its particles' positions, or its mesh's translation), "
                "or set /push_out_of_colliders to true to move them onto its surface before the "
                "run");
    }
    node.fail(problem + " after being pushed out of the later colliders",
              "move the body out of the colliders where they overlap");
  }
}

/// "colliders": supports with Coulomb friction (μd ≤ μs) and restitution; absent = no contact.
/// Bodies must start outside them, or be pushed out ("push_out_of_colliders": true).
void read_colliders(const JsonNode& root, Scene& scene, std::string_view file) {
  const auto colliders = root.optional_member("colliders");
  if (!colliders) return;
  bool push_out = false;
  if (const auto p = root.optional_member("push_out_of_colliders")) {
    push_out = p->boolean(
        "true to move particles that start inside a collider onto its surface, default false");
  }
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
    start_outside(node, c, scene, push_out ? Inside::push_out : Inside::refuse);
    scene.model.colliders.push_back(std::move(c));
  }
  // A particle pushed out of one collider into an earlier one is refused: no surface point
  // outside both was found along the normals.
  if (push_out) {
    for (std::size_t k = 0; k < n; ++k)
      start_outside(colliders->element(k), scene.model.colliders[k], scene, Inside::still_there);
  }
}

/// "solver" (implicit Euler's CG, fast mass-spring's iterations) and "guard" (blow-up checks);
/// defaults are WorldSettings'.
void read_settings(const JsonNode& root, WorldSettings& settings) {
  constexpr std::int64_t kAny = 1LL << 40;  // the range is check_settings'
  if (const auto solver = root.optional_member("solver")) {
    solver->expect_object({"method", "tolerance", "max_iterations", "local_global_iterations"},
                          "the implicit schemes' solve settings");
    if (const auto method = solver->optional_member("method")) {
      constexpr std::string_view fix =
          "\"cg-jacobi\" (default), \"cg-incomplete-cholesky\", \"cg-multigrid\" or "
          "\"direct-ldlt\"";
      const std::string m = method->string(fix);
      if (m == "cg-jacobi") {
        settings.solver.method = LinearSolver::cg_jacobi;
      } else if (m == "cg-incomplete-cholesky") {
        settings.solver.method = LinearSolver::cg_incomplete_cholesky;
      } else if (m == "cg-multigrid") {
        settings.solver.method = LinearSolver::cg_multigrid;
      } else if (m == "direct-ldlt") {
        settings.solver.method = LinearSolver::direct_ldlt;
      } else {
        method->fail("unknown solver method", fix);
      }
    }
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
    if (const auto iterations = solver->optional_member("local_global_iterations")) {
      constexpr std::string_view fix = "fast-mass-spring iterations per step, e.g. 10";
      const std::int64_t count = iterations->integer(-kAny, kAny, fix);
      if (count > 1'000'000) iterations->fail("must be <= 1000000", fix);
      settings.solver.local_global_iterations = static_cast<int>(count);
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

/// The shortest decimal that reads back as `value` ("0", "0.1", "1e-05").
std::string shortest(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

/// Frees what the scene's model and initial state hold of a body (SceneBody): its positions,
/// velocities, masses and springs, and a mesh body's triangles (its mesh's).
void release_joined(SceneBody& b) {
  b.own.positions = {};
  b.own.velocities = {};
  b.own.masses = {};
  b.own.springs = {};
  if (b.mesh) b.own.triangles = {};
}

/// Scene::model and Scene::initial from the bodies (each SceneBody::own still a whole
/// definition): masses and states one after the other, pins, springs and constant loads re-based
/// on each body's first particle; the drag (equal for every body, checked by the caller) and a
/// single body's gravitation as they are; each body's own arrays then released (release_joined).
void join_bodies(Scene& scene) {
  Model& model = scene.model;
  std::size_t first_spring = 0;
  for (SceneBody& b : scene.bodies) {
    b.particle_count = b.own.size();
    b.first_spring = first_spring;
    b.spring_count = b.own.springs.size();
    first_spring += b.spring_count;
  }
  if (scene.bodies.size() == 1) {
    // Exactly what a scene of one body gives, its arrays moved instead of copied: to_model takes
    // the masses and springs, then initial_state the positions and velocities.
    BodyDef& def = scene.bodies[0].own;
    model = to_model(std::move(def));
    scene.initial = initial_state(std::move(def));
  } else {
    int n = 0;
    std::size_t springs = 0;
    for (const SceneBody& b : scene.bodies) {
      n += b.own.size();
      springs += b.own.springs.size();
    }
    model.mass.resize(n);
    scene.initial.x.resize(3, n);
    scene.initial.v.resize(3, n);
    model.springs.reserve(springs);
    bool any_pin = false;
    for (const SceneBody& b : scene.bodies) any_pin = any_pin || !b.own.pins.empty();
    if (any_pin) model.pinned.assign(static_cast<std::size_t>(n), false);
    for (SceneBody& b : scene.bodies) {
      const Model part = to_model(b.own);
      const State start = initial_state(b.own);
      const int first = b.first_particle, count = b.own.size();
      model.mass.segment(first, count) = part.mass;
      scene.initial.x.middleCols(first, count) = start.x;
      scene.initial.v.middleCols(first, count) = start.v;
      for (const int p : b.own.pins) model.pinned[static_cast<std::size_t>(first + p)] = true;
      for (Spring s : part.springs) {
        s.i += first;
        s.j += first;
        model.springs.push_back(s);
      }
      for (ConstantForce f : part.constant_forces) {
        f.particle += first;
        model.constant_forces.push_back(f);
      }
    }
    model.viscous_drag = scene.bodies[0].own.viscous_drag;
  }
  for (SceneBody& b : scene.bodies) release_joined(b);
}

/// "forces" of a scene with "bodies": the world's gravity only; the other terms are each body's.
void read_world_forces(const JsonNode& root, std::optional<Eigen::Vector3d>& gravity) {
  const auto forces = root.optional_member("forces");
  if (!forces) return;
  forces->expect_object({"gravity", "viscous_drag", "gravitation", "constant"},
                        "an object of force terms, each optional");
  for (const char* key : {"viscous_drag", "gravitation", "constant"}) {
    if (const auto term = forces->optional_member(key)) {
      term->fail("is a body's force in a scene with \"bodies\"",
                 std::string("move it to /bodies/k/forces/") + key + " of the body it acts on");
    }
  }
  if (const auto g = forces->optional_member("gravity")) {
    constexpr std::string_view fix =
        "gravity acceleration [gx, gy, gz] in m/s², e.g. [0, -9.81, 0]";
    g->expect_object({"acceleration"}, fix);
    gravity = g->member("acceleration", fix).vector3(fix);
  }
}

/// "bodies": every body read as a scene of one body is, then joined into the scene's model and
/// initial state in list order (global numbering: body k's particle i is first_particle + i).
void read_bodies(const JsonNode& root, const JsonNode& list, const std::filesystem::path& file,
                 std::string_view file_name, Scene& scene,
                 std::optional<Eigen::Vector3d>& gravity) {
  // Either form, not both: a top-level body key beside the list would be silently ignored.
  for (const char* key : {"particles", "pins", "springs", "mesh", "collision"}) {
    if (const auto own = root.optional_member(key)) {
      own->fail("a scene with \"bodies\" describes each body in that list",
                std::string("move it into a body of /bodies, or remove /bodies; the keys of one "
                            "body are particles, pins, springs, mesh, forces and collision"));
    }
  }
  read_world_forces(root, gravity);
  const std::size_t n = list.expect_array(
      "an array of bodies, each described as a scene of one body is, plus an optional \"name\"", 1);
  for (std::size_t k = 0; k < n; ++k) {
    const JsonNode node = list.element(k);
    node.expect_object({"name", "particles", "pins", "springs", "mesh", "forces", "collision"},
                       "a body: particles, pins and springs, or a mesh; optional name, forces "
                       "(viscous_drag, gravitation, constant) and collision");
    // Names tell the bodies apart in every report, so they must differ.
    const auto given = node.optional_member("name");
    std::string name = given ? given->string("the body's name, e.g. \"cloth\"; default body<k>")
                             : "body" + std::to_string(k);
    for (std::size_t j = 0; j < k; ++j) {
      if (scene.bodies[j].name == name) {
        (given ? *given : node)
            .fail("is the name of /bodies/" + std::to_string(j) + " too",
                  "give each body its own name");
      }
    }
    // Pairwise gravitation acts between the particles of one network; the scene's joined model
    // would make it act across bodies, which the world (one network per body) does not.
    if (n > 1) {
      if (const auto forces = node.optional_member("forces")) {
        if (const auto g = forces->optional_member("gravitation")) {
          g->fail("is not supported in a scene of several bodies",
                  "pairwise gravitation acts within one network: give the gravitating "
                  "particles a scene of their own");
        }
      }
    }
    BodyRead body = read_body(node, BodyForm::element, file, file_name, gravity);
    // The model has one viscous drag ν for all its particles (Model::viscous_drag).
    if (k > 0 && body.def.viscous_drag != scene.bodies[0].own.viscous_drag) {
      // The coefficients as numbers, not JSON (a body without drag has 0, not 0.0).
      detail::fail(file_name, node.pointer() + "/forces/viscous_drag",
                   "differs from the drag of /bodies/0, " +
                       shortest(scene.bodies[0].own.viscous_drag) + " N·s/m, got " +
                       shortest(body.def.viscous_drag),
                   nullptr,
                   "the scene's model has one viscous drag for every particle: give every body "
                   "the same coefficient, or none");
    }
    const int first =
        k == 0 ? 0 : scene.bodies.back().first_particle + scene.bodies.back().own.size();
    if (!scene.mesh && body.mesh) scene.mesh = body.mesh;  // the first mesh body's, as before
    scene.inputs.insert(scene.inputs.end(), body.mesh_files.begin(), body.mesh_files.end());
    SceneBody& added = scene.bodies.emplace_back();
    added.name = std::move(name);
    added.own = std::move(body.def);
    added.mesh = std::move(body.mesh);
    added.first_particle = first;
  }
  join_bodies(scene);
}

/// The whole scene from a validated-as-we-go document.
Scene read_scene(const JsonNode& root, const std::filesystem::path& file,
                 std::string_view file_name) {
  root.expect_object({"$schema", "name", "integrator", "dt", "duration", "frame_rate", "particles",
                      "pins", "springs", "mesh", "forces", "collision", "colliders",
                      "push_out_of_colliders", "solver", "guard", "bodies"},
                     "a scene is an object; see meshes/scene/README.md");
  Scene scene;
  scene.source = file;
  scene.inputs.push_back(file);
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

  // The bodies: the one the top-level keys describe, or each element of "bodies".
  std::optional<Eigen::Vector3d> gravity;
  if (const auto list = root.optional_member("bodies")) {
    read_bodies(root, *list, file, file_name, scene, gravity);
  } else {
    BodyRead body = read_body(root, BodyForm::scene, file, file_name, gravity);
    scene.mesh = body.mesh;
    scene.inputs.insert(scene.inputs.end(), body.mesh_files.begin(), body.mesh_files.end());
    SceneBody& added = scene.bodies.emplace_back();
    added.name = scene.name;
    added.own = std::move(body.def);
    added.mesh = std::move(body.mesh);
    join_bodies(scene);
  }
  scene.model.gravity = gravity;

  read_colliders(root, scene, file_name);  // may push bodies out of the colliders first
  if (const auto list = root.optional_member("bodies"))
    detail::check_bodies_apart(file_name, *list, scene);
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
