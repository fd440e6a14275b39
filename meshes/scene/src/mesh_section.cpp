#include "mesh_section.hpp"

#include <cmath>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <utility>

#include "ressort/meshes/load_network.hpp"
#include "ressort/meshes/mesh_error.hpp"
#include "ressort/meshes/tet_mesh.hpp"

namespace ressort::scene::detail {

namespace {

using meshes::SpringKindOptions;

/// One spring kind: {"stiffness": k} or {"modulus": E}, and "damping".
SpringKindOptions read_kind(const JsonNode& node) {
  node.expect_object({"stiffness", "modulus", "damping"},
                     "a spring kind {\"stiffness\": k in N/m} or {\"modulus\": E in Pa}, "
                     "optional \"damping\": c in N·s/m");
  SpringKindOptions kind;
  const auto k = node.optional_member("stiffness");
  const auto e = node.optional_member("modulus");
  if (k.has_value() == e.has_value()) {
    node.fail("needs exactly one of \"stiffness\" and \"modulus\"",
              "stiffness k in N/m, or Young's modulus E in Pa");
  }
  if (k) kind.stiffness = k->positive("spring stiffness k in N/m, > 0, e.g. 500");
  if (e) kind.modulus = e->positive("Young's modulus E in Pa, > 0, e.g. 1e5");
  if (const auto c = node.optional_member("damping")) {
    kind.damping = c->non_negative("axial damping c in N·s/m, >= 0, default 0");
  }
  return kind;
}

/// "pins": {"indices": [...], "boxes": [{"min": [...], "max": [...]}], "nearest": [[x, y, z]],
/// "groups": ["name"]}.
meshes::PinOptions read_pins(const JsonNode& node) {
  node.expect_object({"indices", "boxes", "nearest", "groups"},
                     "pins by \"indices\", \"boxes\", \"nearest\" points or \"groups\"");
  meshes::PinOptions pins;
  if (const auto indices = node.optional_member("indices")) {
    const std::size_t n = indices->expect_array("particle indices, from 0");
    for (std::size_t i = 0; i < n; ++i) {
      pins.indices.push_back(
          static_cast<int>(indices->element(i).integer(0, 1'000'000'000, "a particle index")));
    }
  }
  if (const auto boxes = node.optional_member("boxes")) {
    constexpr std::string_view fix = "a box {\"min\": [x, y, z], \"max\": [x, y, z]} in m";
    const std::size_t n = boxes->expect_array(fix);
    for (std::size_t i = 0; i < n; ++i) {
      const JsonNode box = boxes->element(i);
      box.expect_object({"min", "max"}, fix);
      const Eigen::Vector3d lo = box.member("min", fix).vector3(fix);
      const Eigen::Vector3d hi = box.member("max", fix).vector3(fix);
      if ((lo.array() > hi.array()).any()) box.fail("min must not exceed max", fix);
      pins.boxes.emplace_back(lo, hi);
    }
  }
  if (const auto nearest = node.optional_member("nearest")) {
    const std::size_t n = nearest->expect_array("points [x, y, z] in m");
    for (std::size_t i = 0; i < n; ++i) {
      pins.nearest.push_back(nearest->element(i).vector3("a point [x, y, z] in m"));
    }
  }
  if (const auto groups = node.optional_member("groups")) {
    const std::size_t n = groups->expect_array("group names of the mesh file");
    for (std::size_t i = 0; i < n; ++i)
      pins.groups.push_back(groups->element(i).string("a group name"));
  }
  return pins;
}

}  // namespace

MeshBody read_mesh(const JsonNode& body, const JsonNode& mesh,
                   const std::filesystem::path& scene_file, std::string_view holder) {
  for (const char* key : {"particles", "pins", "springs"}) {
    if (const auto own = body.optional_member(key)) {
      // The fix names the pointers of this body's mesh section, /bodies/k/mesh/... in a list.
      own->fail(
          std::string(holder) + " with a \"mesh\" takes its particles, pins and springs from it",
          "remove it, or use " + mesh.pointer() + "/pins and " + mesh.pointer() + "/springs");
    }
  }
  mesh.expect_object({"file", "body", "springs", "mass", "thickness", "lattice_resolution",
                      "weld_tolerance", "drop_degenerate", "up_axis", "units", "scale",
                      "rotation_deg", "translation", "velocity", "pins"},
                     "a mesh section; see meshes/scene/README.md");
  meshes::NetworkOptions o;
  const JsonNode file = mesh.member("file", "the mesh file, relative to the scene's folder");
  std::filesystem::path path = file.string("the mesh file, relative to the scene's folder");
  if (path.is_relative()) path = scene_file.parent_path() / path;

  constexpr std::string_view body_fix = "\"cloth\" or \"jelly\"";
  if (const auto body = mesh.optional_member("body")) {
    const std::string b = body->string(body_fix);
    if (b != "cloth" && b != "jelly") body->fail("unknown body", body_fix);
    o.body = b == "jelly" ? meshes::BodyKind::jelly : meshes::BodyKind::cloth;
  } else {
    o.body = meshes::is_tet_mesh_file(path) ? meshes::BodyKind::jelly : meshes::BodyKind::cloth;
  }

  const JsonNode springs = mesh.member("springs", "{\"structural\": {\"stiffness\": k}, ...}");
  springs.expect_object({"structural", "shear", "bending"}, "spring kinds, each optional");
  if (const auto k = springs.optional_member("structural")) o.structural = read_kind(*k);
  if (const auto k = springs.optional_member("shear")) o.shear = read_kind(*k);
  if (const auto k = springs.optional_member("bending")) o.bending = read_kind(*k);
  if (!o.structural && !o.shear && !o.bending) {
    springs.fail("needs at least one spring kind", "structural, shear or bending");
  }

  constexpr std::string_view mass_fix =
      "{\"total\": kg} or {\"density\": kg/m² for a cloth, kg/m³ for a jelly}";
  const JsonNode mass = mesh.member("mass", mass_fix);
  mass.expect_object({"total", "density"}, mass_fix);
  const auto total = mass.optional_member("total");
  const auto density = mass.optional_member("density");
  if (total.has_value() == density.has_value())
    mass.fail("needs exactly one of total and density", mass_fix);
  if (total) o.mass.total = total->positive("total mass in kg, > 0");
  if (density) o.mass.density = density->positive("density, > 0: kg/m² (cloth), kg/m³ (jelly)");

  if (const auto t = mesh.optional_member("thickness")) {
    o.thickness = t->positive("cloth thickness in m for a modulus, > 0, default 0.001");
  }
  if (const auto r = mesh.optional_member("lattice_resolution")) {
    o.lattice_resolution = static_cast<int>(
        r->integer(1, 128, "jelly lattice cells along the longest side, 1 to 128"));
  }
  if (const auto w = mesh.optional_member("weld_tolerance")) {
    o.import.weld_tolerance =
        w->non_negative("weld distance / bounding-box diagonal, >= 0, default 1e-6");
  }
  if (const auto d = mesh.optional_member("drop_degenerate")) {
    o.import.drop_degenerate = d->boolean("true to drop degenerate and duplicate triangles");
  }
  meshes::Placement& p = o.import.placement;
  if (const auto up = mesh.optional_member("up_axis")) {
    const auto axis = meshes::up_axis_from_name(up->string("\"x\", \"y\" or \"z\""));
    if (!axis) up->fail("unknown up axis", "\"x\", \"y\" or \"z\"; z-up files are turned y-up");
    p.up_axis = *axis;
  }
  if (const auto units = mesh.optional_member("units")) {
    constexpr std::string_view fix = "the file's unit: m, cm, mm, km, in or ft";
    const auto length = meshes::unit_length(units->string(fix));
    if (!length) units->fail("unknown unit", fix);
    p.units = *length;
  }
  if (const auto s = mesh.optional_member("scale")) p.scale = s->positive("uniform scale, > 0");
  if (const auto r = mesh.optional_member("rotation_deg")) {
    p.rotation_deg = r->vector3("angles [rx, ry, rz] in degrees about x, then y, then z");
  }
  if (const auto t = mesh.optional_member("translation")) {
    constexpr std::string_view fix = "translation [x, y, z] in m, each within ±1e6 m";
    p.translation = t->vector3(fix);
    // The loader refuses placed coordinates beyond 1e6 m (meshes/README.md, "Bad files"); a
    // translation beyond that alone is this key's fault, not the file's or its units'.
    for (std::size_t k = 0; k < 3; ++k) {
      if (std::abs(p.translation[static_cast<Eigen::Index>(k)]) > 1e6)
        t->element(k).fail("beyond 1e6 m, where no mesh may be placed", fix);
    }
  }
  if (const auto pins = mesh.optional_member("pins")) o.pins = read_pins(*pins);

  std::shared_ptr<meshes::Network> network;
  try {
    network = std::make_shared<meshes::Network>(meshes::load_network(path, o));
  } catch (const meshes::PinError& e) {
    fail(scene_file.filename().string(),
         mesh.pointer() + "/pins/" + e.rule() + "/" + std::to_string(e.index()), e.what());
  } catch (const meshes::MeshError& e) {
    fail(scene_file.filename().string(), file.pointer(), e.what());
  } catch (const std::bad_alloc&) {
    throw;  // reported once, as "out of memory", by the command
  } catch (const std::exception& e) {
    // Anything else (memory, the file system) is still one line about this file, not a crash.
    fail(scene_file.filename().string(), file.pointer(),
         std::string("cannot load it: ") + e.what());
  }
  MeshBody out;
  // The rest shape is the initial state, moved: the scene holds positions once (Scene::initial).
  out.initial.x = std::move(network->rest);
  out.initial.v.setZero(3, out.initial.x.cols());
  if (const auto v = mesh.optional_member("velocity")) {
    out.initial.v.colwise() = v->vector3("initial velocity [vx, vy, vz] of every particle in m/s");
  }
  out.network = std::move(network);
  out.files = meshes::mesh_input_files(path);
  return out;
}

}  // namespace ressort::scene::detail
