#include "info_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <new>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "ressort/collision.hpp"
#include "ressort/integrator.hpp"
#include "ressort/meshes/load_network.hpp"
#include "ressort/meshes/mesh_error.hpp"
#include "ressort/meshes/tet_mesh.hpp"
#include "ressort/scene/scene_loader.hpp"
#include "ressort/stability.hpp"
#include "run_command.hpp"

namespace ressort::cli {

namespace {

using meshes::SpringKind;

/// The kind of body a mesh network is.
enum class BodyKind {
  cloth,          ///< a surface
  jelly_lattice,  ///< a volume filled with a lattice
  jelly_tets,     ///< a tetrahedral mesh
};

/// "cloth", "jelly (lattice)" or "jelly (tets)".
const char* body_kind_name(BodyKind kind) {
  switch (kind) {
    case BodyKind::cloth:
      return "cloth";
    case BodyKind::jelly_lattice:
      return "jelly (lattice)";
    case BodyKind::jelly_tets:
      return "jelly (tets)";
  }
  return "?";
}

BodyKind body_kind(const meshes::Network& network) {
  return network.tets > 0            ? BodyKind::jelly_tets
         : network.lattice_cells > 0 ? BodyKind::jelly_lattice
                                     : BodyKind::cloth;
}

/// One body of a scene file.
struct BodyFacts {
  std::string name;
  std::string kind;  ///< "particles" (its own list), or the kind of its mesh network
  int first_particle = 0, particles = 0, pinned = 0, springs = 0, triangles = 0;
  double mass = 0.0;  ///< kg
  CollisionSettings collision;
};

/// Everything `info` reports, from a mesh network or a scene.
struct Facts {
  std::string file;              ///< as given
  bool from_scene = false;       ///< a scene file (else a mesh file)
  std::optional<BodyKind> mesh;  ///< the mesh network's kind: a mesh file's, or a scene's mesh
  int particles = 0;
  int pinned = 0;
  int kinds[3] = {0, 0, 0};  ///< springs by SpringKind
  int other = 0;             ///< springs of a scene's own list (no kind)
  int total = 0;
  double total_mass = 0.0;                                                     ///< kg
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  ///< m
  int components = 0;                        ///< of the particle graph through springs
  std::optional<meshes::Topology> topology;  ///< of the mesh surface, if there is one
  std::optional<meshes::ImportReport> report;
  int triangles = 0, tets = 0, lattice_cells = 0;
  double area = 0.0, volume = 0.0;  ///< m², m³
  OmegaMax omega;                   ///< rad/s
  /// Largest stable step of each explicit integrator (explicit_integrators() order), s, with
  /// the damping (damped_stable_step, engine/README.md §6.1); none: unstable at every h.
  std::vector<std::optional<double>> dt_max;
  std::vector<BodyFacts> bodies;  ///< a scene's bodies (the facts above are their totals)
};

/// Connected components of the particles through the springs (an unconnected particle is one).
int components(const Model& model) {
  std::vector<int> parent(static_cast<std::size_t>(model.size()));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  int count = model.size();
  for (const Spring& s : model.springs) {
    const int a = find(s.i), b = find(s.j);
    if (a != b) {
      parent[static_cast<std::size_t>(a)] = b;
      --count;
    }
  }
  return count;
}

std::vector<Integrator> explicit_integrators();

/// The facts every network has: counts, mass, box, components, ω_max and the stable steps.
void fill_model(Facts& facts, const Model& model, const Eigen::Matrix3Xd& x, int iterations) {
  facts.particles = model.size();
  for (int i = 0; i < model.size(); ++i) facts.pinned += model.is_pinned(i) ? 1 : 0;
  facts.total = static_cast<int>(model.springs.size());
  facts.total_mass = model.mass.sum();
  if (x.cols() > 0) {
    facts.lo = x.rowwise().minCoeff();
    facts.hi = x.rowwise().maxCoeff();
  }
  facts.components = components(model);
  facts.omega = estimate_omega_max(model, x, iterations);
  for (const Integrator i : explicit_integrators())
    facts.dt_max.push_back(damped_stable_step(model, x, i, facts.omega.power_iteration));
}

meshes::NetworkOptions network_options(const InfoOptions& o) {
  meshes::NetworkOptions n;
  n.body = o.body == "jelly" || (o.body.empty() && meshes::is_tet_mesh_file(o.file))
               ? meshes::BodyKind::jelly
               : meshes::BodyKind::cloth;
  const bool any = o.structural || o.shear || o.bending || o.structural_modulus ||
                   o.shear_modulus || o.bending_modulus;
  // Without spring flags every kind is built at 1000 N/m, so that all counts show.
  const auto kind = [&](double k, double e) -> std::optional<meshes::SpringKindOptions> {
    if (!any) return meshes::SpringKindOptions{1000.0, 0.0, o.damping};
    if (k == 0.0 && e == 0.0) return std::nullopt;
    return meshes::SpringKindOptions{k, e, o.damping};
  };
  n.structural = kind(o.structural, o.structural_modulus);
  n.shear = kind(o.shear, o.shear_modulus);
  n.bending = kind(o.bending, o.bending_modulus);
  if (o.mass > 0.0) n.mass.total = o.mass;
  if (o.density > 0.0) n.mass.density = o.density;
  n.thickness = o.thickness;
  n.lattice_resolution = o.resolution;
  n.import.weld_tolerance = o.weld_tolerance;
  n.import.drop_degenerate = o.drop_degenerate;
  n.import.placement.up_axis = *meshes::up_axis_from_name(o.up_axis);
  n.import.placement.units = *meshes::unit_length(o.units);
  n.import.placement.scale = o.scale;
  return n;
}

Facts mesh_facts(const InfoOptions& o) {
  const meshes::Network network = meshes::load_network(o.file, network_options(o));
  Facts facts;
  facts.file = o.file;
  facts.mesh = body_kind(network);
  fill_model(facts, network.model, network.rest, o.iterations);
  for (const SpringKind kind : network.kinds) ++facts.kinds[static_cast<int>(kind)];
  facts.topology = network.topology;
  facts.report = network.report;
  facts.triangles = static_cast<int>(network.triangles.size());
  facts.tets = network.tets;
  facts.lattice_cells = network.lattice_cells;
  facts.area = network.area;
  facts.volume = network.volume;
  return facts;
}

BodyFacts body_facts(const scene::Scene& scene, const scene::SceneBody& b) {
  BodyFacts f;
  f.name = b.name;
  f.kind = b.mesh ? body_kind_name(body_kind(*b.mesh)) : "particles";
  f.first_particle = b.first_particle;
  f.particles = b.size();
  f.pinned = static_cast<int>(b.own.pins.size());
  f.springs = static_cast<int>(b.spring_count);
  f.triangles = static_cast<int>(b.triangles().size());
  // Summed as a vector of its own, as the body's definition held it (the same bits).
  const Eigen::VectorXd masses = scene.model.mass.segment(b.first_particle, b.size());
  f.mass = masses.sum();
  f.collision = b.own.collision;
  return f;
}

Facts scene_facts(const InfoOptions& o) {
  const scene::Scene scene = scene::load_scene(o.file);
  Facts facts;
  facts.file = o.file;
  facts.from_scene = true;
  fill_model(facts, scene.model, scene.initial.x, o.iterations);
  for (const scene::SceneBody& b : scene.bodies) facts.bodies.push_back(body_facts(scene, b));
  if (!scene.mesh) {
    facts.other = facts.total;
    return facts;
  }
  if (scene.bodies.size() > 1) {
    // Several bodies: the mesh bodies' surfaces together (disjoint, so counts add up); the
    // import report is one file's, given only when one body comes from a file.
    int from_files = 0;
    facts.topology.emplace();
    meshes::Topology& t = *facts.topology;
    for (const scene::SceneBody& b : scene.bodies) {
      if (!b.mesh) continue;
      const meshes::Network& network = *b.mesh;
      ++from_files;
      for (const SpringKind kind : network.kinds) ++facts.kinds[static_cast<int>(kind)];
      t.vertices += network.topology.vertices;
      t.edges += network.topology.edges;
      t.boundary_edges += network.topology.boundary_edges;
      t.non_manifold_edges += network.topology.non_manifold_edges;
      t.misoriented_edges += network.topology.misoriented_edges;
      t.components += network.topology.components;
      facts.report = network.report;
      facts.triangles += static_cast<int>(network.triangles.size());
      facts.tets += network.tets;
      facts.lattice_cells += network.lattice_cells;
      facts.area += network.area;
      facts.volume += network.volume;
    }
    if (from_files > 1) facts.report.reset();
    facts.other = facts.total - facts.kinds[0] - facts.kinds[1] - facts.kinds[2];
    return facts;
  }
  // A scene built from a mesh reports the mesh's kinds, surface and import as well.
  const meshes::Network& network = *scene.mesh;
  facts.mesh = body_kind(network);
  for (const SpringKind kind : network.kinds) ++facts.kinds[static_cast<int>(kind)];
  facts.topology = network.topology;
  facts.report = network.report;
  facts.triangles = static_cast<int>(network.triangles.size());
  facts.tets = network.tets;
  facts.lattice_cells = network.lattice_cells;
  facts.area = network.area;
  facts.volume = network.volume;
  return facts;
}

/// What the file holds: "cloth", "jelly (lattice)", "jelly (tets)", "scene", or "scene, " and
/// the kind of the scene's mesh.
std::string body_name(const Facts& f) {
  if (!f.from_scene) return f.mesh ? body_kind_name(*f.mesh) : "";
  if (f.bodies.size() > 1) return fmt::format("scene, {} bodies", f.bodies.size());
  return f.mesh ? std::string("scene, ") + body_kind_name(*f.mesh) : std::string("scene");
}

/// A number for JSON: 17 significant digits (exact round trip), null when not finite.
std::string json_number(double value) {
  return std::isfinite(value) ? fmt::format("{:.17g}", value) : "null";
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string json_vector(const Eigen::Vector3d& v) {
  return fmt::format("[{}, {}, {}]", json_number(v.x()), json_number(v.y()), json_number(v.z()));
}

/// The explicit integrators (those with a step-size limit question at all).
std::vector<Integrator> explicit_integrators() {
  std::vector<Integrator> out;
  for (const Integrator i : all_integrators())
    if (!integrator_is_implicit(i)) out.push_back(i);
  return out;
}

void print_json(const Facts& f) {
  std::string s = "{";
  s += fmt::format("\"file\": {}, \"body\": {}, ", json_string(f.file), json_string(body_name(f)));
  s += fmt::format("\"particles\": {}, \"pinned\": {}, ", f.particles, f.pinned);
  s += fmt::format(
      "\"springs\": {{\"structural\": {}, \"shear\": {}, \"bending\": {}, \"other\": {}, "
      "\"total\": {}}}, ",
      f.kinds[0], f.kinds[1], f.kinds[2], f.other, f.total);
  s += fmt::format("\"total_mass\": {}, ", json_number(f.total_mass));
  s += fmt::format("\"bounding_box\": {{\"min\": {}, \"max\": {}}}, ", json_vector(f.lo),
                   json_vector(f.hi));
  s += fmt::format("\"components\": {}, ", f.components);
  if (f.topology) {
    s += fmt::format(
        "\"triangles\": {}, \"edges\": {}, \"boundary_edges\": {}, \"non_manifold_edges\": {}, "
        "\"closed\": {}, ",
        f.triangles, f.topology->edges, f.topology->boundary_edges, f.topology->non_manifold_edges,
        f.topology->closed() ? "true" : "false");
  } else {
    s += "\"triangles\": null, \"edges\": null, \"boundary_edges\": null, \"non_manifold_edges\": "
         "null, \"closed\": null, ";
  }
  if (f.report) {
    const meshes::ImportReport& r = *f.report;
    s += fmt::format(
        "\"welded\": {}, \"dropped\": {{\"unreferenced\": {}, \"points\": {}, \"lines\": {}, "
        "\"degenerate\": {}, \"duplicate\": {}}}, \"input_vertices\": {}, \"meshes\": {}, ",
        r.welded, r.unreferenced, r.dropped_points, r.dropped_lines, r.dropped_degenerate,
        r.dropped_duplicate, r.input_vertices, r.meshes);
  } else {
    s += "\"welded\": 0, \"dropped\": null, \"input_vertices\": null, \"meshes\": null, ";
  }
  s += fmt::format("\"tets\": {}, \"lattice_cells\": {}, \"area\": {}, \"volume\": {}, ", f.tets,
                   f.lattice_cells, json_number(f.area), json_number(f.volume));
  s += fmt::format("\"omega_max\": {}, \"omega_max_bound\": {}, \"omega_max_iterations\": {}, ",
                   json_number(f.omega.power_iteration), json_number(f.omega.bound),
                   f.omega.iterations);
  // dt_max with the damping (the prediction the guard and run use), dt_max_undamped from ω_max.
  const std::vector<Integrator> schemes = explicit_integrators();
  for (const bool damped : {true, false}) {
    s += damped ? "\"dt_max\": {" : ", \"dt_max_undamped\": {";
    for (std::size_t k = 0; k < schemes.size(); ++k) {
      const std::optional<double> dt =
          damped ? f.dt_max[k] : stable_step(schemes[k], f.omega.power_iteration);
      s += fmt::format("{}\"{}\": {}", k == 0 ? "" : ", ", integrator_name(schemes[k]),
                       dt ? json_number(*dt) : "null");
    }
    s += "}";
  }
  // A scene's bodies last, so that the first "particles", "springs", ... are the totals.
  if (f.from_scene) {
    s += ", \"bodies\": [";
    for (std::size_t k = 0; k < f.bodies.size(); ++k) {
      const BodyFacts& b = f.bodies[k];
      const CollisionSettings& c = b.collision;
      s += fmt::format(
          "{}{{\"name\": {}, \"kind\": {}, \"first_particle\": {}, \"particles\": {}, "
          "\"pinned\": {}, \"springs\": {}, \"triangles\": {}, \"mass\": {}, \"collision\": "
          "{{\"with_bodies\": {}, \"self\": {}, \"thickness\": {}, \"static_friction\": {}, "
          "\"dynamic_friction\": {}, \"restitution\": {}, \"group\": {}, \"mask\": {}}}}}",
          k == 0 ? "" : ", ", json_string(b.name), json_string(b.kind), b.first_particle,
          b.particles, b.pinned, b.springs, b.triangles, json_number(b.mass),
          c.with_bodies ? "true" : "false", c.self ? "true" : "false", json_number(c.thickness),
          json_number(c.surface.static_friction), json_number(c.surface.dynamic_friction),
          json_number(c.surface.restitution), c.group, c.mask);
    }
    s += "]";
  }
  s += "}\n";
  fmt::print("{}", s);
}

void print_text(const Facts& f) {
  fmt::print("file         {} ({})\n", f.file, body_name(f));
  fmt::print("particles    {} ({} pinned)\n", f.particles, f.pinned);
  if (f.from_scene && f.bodies.size() > 1) {
    fmt::print("springs      {} structural, {} shear, {} bending, {} listed, {} total\n",
               f.kinds[0], f.kinds[1], f.kinds[2], f.other, f.total);
  } else if (f.from_scene && !f.mesh) {
    fmt::print("springs      {} (the scene's own list)\n", f.total);
  } else {
    fmt::print("springs      {} structural, {} shear, {} bending, {} total\n", f.kinds[0],
               f.kinds[1], f.kinds[2], f.total);
  }
  fmt::print("total mass   {:.9g} kg\n", f.total_mass);
  const Eigen::Vector3d size = f.hi - f.lo;
  fmt::print(
      "bounding box [{:.6g}, {:.6g}, {:.6g}] to [{:.6g}, {:.6g}, {:.6g}] m (size {:.6g} x {:.6g} x "
      "{:.6g} m)\n",
      f.lo.x(), f.lo.y(), f.lo.z(), f.hi.x(), f.hi.y(), f.hi.z(), size.x(), size.y(), size.z());
  fmt::print("components   {}\n", f.components);
  if (f.topology) {
    const meshes::Topology& t = *f.topology;
    fmt::print("surface      {} triangles, {} edges, {} boundary, {} non-manifold, {}\n",
               f.triangles, t.edges, t.boundary_edges, t.non_manifold_edges,
               t.closed() ? "closed" : "open");
    fmt::print("             area {:.6g} m²{}\n", f.area,
               f.volume > 0 ? fmt::format(", volume {:.6g} m³", f.volume) : std::string());
  }
  if (f.tets > 0) fmt::print("tets         {}\n", f.tets);
  if (f.lattice_cells > 0) fmt::print("lattice      {} cells\n", f.lattice_cells);
  if (f.report) {
    const meshes::ImportReport& r = *f.report;
    fmt::print(
        "import       {} mesh(es), {} input vertices, {} welded (within {:.3g} m), {} "
        "unreferenced\n",
        r.meshes, r.input_vertices, r.welded, r.weld_distance, r.unreferenced);
    fmt::print("dropped      {} points, {} lines, {} degenerate and {} duplicate triangles\n",
               r.dropped_points, r.dropped_lines, r.dropped_degenerate, r.dropped_duplicate);
  }
  fmt::print(
      "omega_max    {:.6g} rad/s (power iteration on M^-1 K at rest, {} iterations); bound {:.6g} "
      "rad/s\n",
      f.omega.power_iteration, f.omega.iterations, f.omega.bound);
  fmt::print(
      "dt_max       largest stable step with the damping (engine/README.md 6.1); without it, "
      "from omega_max:\n");
  const std::vector<Integrator> schemes = explicit_integrators();
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    const std::optional<double> undamped = stable_step(schemes[k], f.omega.power_iteration);
    fmt::print("             {:<20} {:<12} undamped {}\n", integrator_name(schemes[k]),
               f.dt_max[k] ? fmt::format("{:.6g} s", *f.dt_max[k]) : "none",
               undamped ? fmt::format("{:.6g} s", *undamped)
                        : "none (grows at every step size without damping)");
  }
  // A scene's bodies, in file order: the lines above are their totals.
  if (f.from_scene) {
    fmt::print("bodies       {}\n", f.bodies.size());
    for (std::size_t k = 0; k < f.bodies.size(); ++k) {
      const BodyFacts& b = f.bodies[k];
      const CollisionSettings& c = b.collision;
      fmt::print(
          "{:<13}{} ({}): particles {} to {} ({}, {} pinned), {} springs, {} surface triangles, "
          "{:.9g} kg\n",
          fmt::format("body {}", k), b.name, b.kind, b.first_particle,
          b.first_particle + b.particles - 1, b.particles, b.pinned, b.springs, b.triangles,
          b.mass);
      fmt::print(
          "             collision: with_bodies {}, self {}, thickness {:g} m, static_friction "
          "{:g}, "
          "dynamic_friction {:g}, restitution {:g}, group {}, mask {}\n",
          c.with_bodies, c.self, c.thickness, c.surface.static_friction, c.surface.dynamic_friction,
          c.surface.restitution, c.group, c.mask);
    }
  }
}

}  // namespace

CLI::App* add_info_command(CLI::App& app, InfoOptions& o) {
  CLI::App* info = app.add_subcommand("info", "Describe the network a mesh or scene file becomes");
  info->add_option("FILE", o.file,
                   "Mesh file (OBJ, PLY, STL, glTF, ..., .node/.ele, .msh, .vtk) or scene (.json)")
      ->required()
      ->type_name("");
  info->add_flag("--json", o.json, "Print one JSON object");
  info->add_option("--body", o.body, "cloth or jelly (default: jelly for tet meshes, else cloth)")
      ->check(CLI::IsMember({"cloth", "jelly"}));
  info->add_option("--structural", o.structural, "Structural stiffness k, N/m")
      ->check(CLI::PositiveNumber);
  info->add_option("--shear", o.shear, "Shear stiffness k, N/m")->check(CLI::PositiveNumber);
  info->add_option("--bending", o.bending, "Bending stiffness k, N/m")->check(CLI::PositiveNumber);
  info->add_option("--structural-modulus", o.structural_modulus,
                   "Structural springs from Young's modulus E, Pa")
      ->check(CLI::PositiveNumber);
  info->add_option("--shear-modulus", o.shear_modulus, "Shear springs from a modulus, Pa")
      ->check(CLI::PositiveNumber);
  info->add_option("--bending-modulus", o.bending_modulus, "Bending springs from a modulus, Pa")
      ->check(CLI::PositiveNumber);
  info->add_option("--damping", o.damping, "Axial damping c of every spring, N·s/m")
      ->check(CLI::NonNegativeNumber);
  info->add_option("--mass", o.mass, "Total mass, kg (default 1)")->check(CLI::PositiveNumber);
  info->add_option("--density", o.density, "Density, kg/m² (cloth) or kg/m³ (jelly)")
      ->check(CLI::PositiveNumber);
  info->add_option("--thickness", o.thickness, "Cloth thickness for a modulus, m")
      ->check(CLI::PositiveNumber);
  info->add_option("--resolution", o.resolution, "Jelly lattice cells along the longest side")
      ->check(CLI::Range(1, 128));
  info->add_option("--weld-tolerance", o.weld_tolerance, "Weld distance / bounding-box diagonal")
      ->check(CLI::NonNegativeNumber);
  info->add_flag("--drop-degenerate", o.drop_degenerate,
                 "Drop degenerate and duplicate triangles instead of refusing");
  info->add_option("--up-axis", o.up_axis,
                   "The file's up axis (x, y or z); z-up files are turned y-up")
      ->check(CLI::IsMember({"x", "y", "z"}));
  info->add_option("--units", o.units, "The file's length unit")
      ->check(CLI::IsMember({"m", "cm", "mm", "km", "in", "ft"}));
  info->add_option("--scale", o.scale, "Uniform scale factor")->check(CLI::PositiveNumber);
  info->add_option("--power-iterations", o.iterations, "Power iterations for omega_max")
      ->check(CLI::Range(1, 1000000));
  info->get_option("--mass")->excludes(info->get_option("--density"));
  return info;
}

int info_command(const InfoOptions& options) {
  std::optional<Facts> facts;
  try {
    std::string ext = std::filesystem::path(options.file).extension().string();
    facts = ext == ".json" ? scene_facts(options) : mesh_facts(options);
  } catch (const meshes::MeshError& e) {
    std::cerr << "ressort: error: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const scene::SceneError& e) {
    std::cerr << "ressort: error: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    throw;  // "out of memory", exit 1: main.cpp
  } catch (const std::exception& e) {
    // Anything else (memory, the file system) is still one line about the file, not a crash.
    std::cerr << "ressort: error: " << std::filesystem::path(options.file).filename().string()
              << ": cannot read it: " << e.what() << '\n';
    return exit_bad_input;
  }
  if (options.json) {
    print_json(*facts);
  } else {
    print_text(*facts);
  }
  return exit_ok;
}

}  // namespace ressort::cli
