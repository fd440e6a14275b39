#include "body_section.hpp"

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "finite_check.hpp"
#include "mesh_section.hpp"
#include "ressort/meshes/body_def.hpp"
#include "ressort/scene/scene_error.hpp"
#include "ressort/world.hpp"

namespace ressort::scene::detail {

void refuse(std::string_view file, const std::string& prefix, const DefinitionIssue& issue) {
  DefinitionIssue at = issue;
  at.path = prefix + issue.path;
  throw SceneError(std::string(file) + ": " + at.message());
}

namespace {

/// An integer index as written (whether it names a particle is the validator's question).
int raw_index(const JsonNode& node, std::string_view fix) {
  const double d = node.number(fix);
  if (d != std::floor(d)) node.fail("must be an integer particle index", fix);
  // Beyond int it cannot name a particle; say so here, where the value is still exact.
  if (!(std::abs(d) < 2147483647.0)) node.fail("particle index out of range", fix);
  return static_cast<int>(d);
}

/// "particles": positions, velocities and masses.
void read_particles(const JsonNode& body, BodyDef& def) {
  const JsonNode particles =
      body.member("particles", "an array of particles {\"position\": [x, y, z], \"mass\": m}");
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
void read_pins(const JsonNode& body, BodyDef& def) {
  const auto pins = body.optional_member("pins");
  if (!pins) return;
  const std::size_t n = pins->expect_array("an array of the indices of the pinned particles");
  for (std::size_t k = 0; k < n; ++k) {
    def.pins.push_back(raw_index(pins->element(k), "index of a pinned particle"));
  }
}

/// "springs": Hooke springs with axial damping; rest length defaults to the initial distance
/// (filled in once the ends are known to be valid: `defaulted` lists those springs).
void read_springs(const JsonNode& body, BodyDef& def, std::vector<std::size_t>& defaulted) {
  const auto springs = body.optional_member("springs");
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

/// "forces": the body's own terms, each built only when its key is present. In a scene of one
/// body the section also holds the world's gravity (`gravity` non-null); a body of a list has
/// none of its own: gravity acts on every body alike.
void read_forces(const JsonNode& node, BodyDef& def, std::optional<Eigen::Vector3d>* gravity) {
  const auto forces = node.optional_member("forces");
  if (!forces) return;
  if (gravity != nullptr) {
    forces->expect_object({"gravity", "viscous_drag", "gravitation", "constant"},
                          "an object of force terms, each optional");
  } else {
    if (const auto g = forces->optional_member("gravity")) {
      g->fail("is the world's, not a body's: it acts on every body",
              "move it to /forces/gravity at the top level of the scene");
    }
    forces->expect_object({"viscous_drag", "gravitation", "constant"},
                          "an object of the body's force terms, each optional");
  }
  if (const auto g = forces->optional_member("gravity"); g && gravity != nullptr) {
    constexpr std::string_view fix =
        "gravity acceleration [gx, gy, gz] in m/s², e.g. [0, -9.81, 0]";
    g->expect_object({"acceleration"}, fix);
    *gravity = g->member("acceleration", fix).vector3(fix);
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
      const JsonNode item = constant->element(k);
      item.expect_object({"particle", "force"}, fix);
      ConstantForce load;
      load.particle = raw_index(item.member("particle", fix), fix);
      load.force = item.member("force", fix).vector3("force [fx, fy, fz] in N");
      def.constant_forces.push_back(load);
    }
  }
}

/// "collision": contact with the other bodies and with itself through the body's surface
/// (ressort/collision.hpp). Absent keys keep CollisionSettings' defaults: off.
void read_collision(const JsonNode& node, CollisionSettings& c) {
  const auto collision = node.optional_member("collision");
  if (!collision) return;
  collision->expect_object({"with_bodies", "self", "thickness", "static_friction",
                            "dynamic_friction", "restitution", "group", "mask"},
                           "collision settings {\"with_bodies\": true, \"thickness\": m, ...}");
  if (const auto on = collision->optional_member("with_bodies")) {
    c.with_bodies = on->boolean("true to collide with the other bodies that have it on");
  }
  if (const auto on = collision->optional_member("self")) {
    c.self = on->boolean("true to collide with itself (elements sharing no vertex)");
  }
  if (const auto h = collision->optional_member("thickness")) {
    c.thickness = h->number("distance kept between surfaces in m, > 0, e.g. 0.005");
  }
  if (const auto mu = collision->optional_member("static_friction")) {
    c.surface.static_friction = mu->number("static friction coefficient μs, >= 0, default 0");
  }
  if (const auto mu = collision->optional_member("dynamic_friction")) {
    c.surface.dynamic_friction = mu->number("dynamic friction coefficient μd, >= 0, default 0");
  }
  if (const auto e = collision->optional_member("restitution")) {
    c.surface.restitution = e->number("restitution e in [0, 1], default 0");
  }
  // Bit sets of 32 groups: any unsigned 32-bit integer is a valid filter.
  constexpr std::int64_t kMaxBits = 4294967295LL;
  if (const auto g = collision->optional_member("group")) {
    c.group = static_cast<std::uint32_t>(
        g->integer(0, kMaxBits, "the groups the body belongs to, a 32-bit mask, default 1"));
  }
  if (const auto m = collision->optional_member("mask")) {
    c.mask = static_cast<std::uint32_t>(m->integer(
        0, kMaxBits, "the groups the body collides with, a 32-bit mask, default 4294967295"));
  }
}

/// A body definition from a mesh network (its particles, pins and springs). The masses and
/// springs are moved, not copied: the scene holds them once (SceneBody).
BodyDef mesh_body(Model& model, State initial) {
  BodyDef def;
  for (int i = 0; i < model.size(); ++i)
    if (model.is_pinned(i)) def.pins.push_back(i);
  def.positions = std::move(initial.x);
  def.velocities = std::move(initial.v);
  def.masses = std::move(model.mass);
  model.mass = {};
  def.springs = std::move(model.springs);
  model.springs.clear();
  return def;
}

}  // namespace

BodyRead read_body(const JsonNode& node, BodyForm form, const std::filesystem::path& file,
                   std::string_view file_name, std::optional<Eigen::Vector3d>& gravity) {
  // The network: the mesh's, or the particles, pins and springs of the file; then the force
  // terms and the collision settings; checked by the engine's validator before anything is
  // built from it.
  BodyRead body;
  BodyDef& def = body.def;
  std::vector<std::size_t> defaulted_rest;
  if (const auto mesh = node.optional_member("mesh")) {
    MeshBody m = read_mesh(node, *mesh, file, form == BodyForm::scene ? "a scene" : "a body");
    def = mesh_body(m.network->model, std::move(m.initial));
    body.mesh = std::move(m.network);
    body.mesh_files = std::move(m.files);
  } else {
    read_particles(node, def);
    read_pins(node, def);
    read_springs(node, def, defaulted_rest);
  }
  read_forces(node, def, form == BodyForm::scene ? &gravity : nullptr);
  read_collision(node, def.collision);
  if (const auto bad = check_body(def)) refuse(file_name, node.pointer(), *bad);
  for (const std::size_t k : defaulted_rest) {
    Spring& s = def.springs[k];
    s.rest_length = (def.positions.col(s.j) - def.positions.col(s.i)).norm();
  }
  if (const auto overflow = find_overflow(def, body.mesh != nullptr)) {
    fail(file_name, node.pointer() + overflow->where, overflow->problem, nullptr, overflow->fix);
  }
  // The surface for drawing and contact: a mesh's embedding (none for a cloth), and its
  // triangles, which stay the mesh's (SceneBody::triangles) unless the probe below needs them.
  if (body.mesh) {
    BodyDef surface = meshes::body_def(*body.mesh);  // no positions, masses or springs left
    def.embedding = std::move(surface.embedding);
    if (def.collision.self) def.triangles = std::move(surface.triangles);
  }
  // A self-colliding surface must be thinner than half its shortest edge: a rule of
  // World::add_body (it needs the surface's edges), asked of the engine itself so that the scene
  // refuses exactly what the world would, with the body's pointer in front.
  if (def.collision.self) {
    try {
      World probe(WorldSettings{}, std::nullopt);
      probe.add_body(def);
    } catch (const DefinitionError& e) {
      refuse(file_name, node.pointer(), e.issue());
    }
  }
  if (body.mesh) def.triangles = {};
  return body;
}

}  // namespace ressort::scene::detail
