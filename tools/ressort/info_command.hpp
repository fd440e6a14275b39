#pragma once
/// \file
/// `ressort info FILE`: what a mesh or scene file becomes as a network — particles, springs per
/// kind, mass, bounding box, components, boundary, what the import welded and dropped, ω_max and
/// the largest stable step of each explicit integrator.

#include <string>

namespace CLI {
class App;
}

namespace ressort::cli {

/// The options of `ressort info`, as typed. For a mesh file they are those of a scene's "mesh"
/// section; a scene file (.json) carries its own and takes none of them.
struct InfoOptions {
  std::string file;         ///< the mesh or scene file
  bool json = false;        ///< --json: one JSON object on stdout instead of text
  std::string body;         ///< --body cloth|jelly (default: jelly for tet meshes, else cloth)
  double structural = 0.0;  ///< --structural K, N/m
  double shear = 0.0;       ///< --shear K, N/m
  double bending = 0.0;     ///< --bending K, N/m
  double structural_modulus = 0.0;  ///< --structural-modulus E, Pa
  double shear_modulus = 0.0;       ///< --shear-modulus E, Pa
  double bending_modulus = 0.0;     ///< --bending-modulus E, Pa
  double damping = 0.0;             ///< --damping C, N·s/m, for every kind built
  double mass = 0.0;                ///< --mass M, kg (total)
  double density = 0.0;             ///< --density ρ, kg/m² (cloth) or kg/m³ (jelly)
  double thickness = 1e-3;          ///< --thickness T, m (cloth, with a modulus)
  int resolution = 10;           ///< --resolution N, lattice cells along the longest side (jelly)
  double weld_tolerance = 1e-6;  ///< --weld-tolerance R, relative to the bounding-box diagonal
  bool drop_degenerate = false;  ///< --drop-degenerate: drop bad triangles instead of refusing
  std::string up_axis = "y";     ///< --up-axis x|y|z
  std::string units = "m";       ///< --units m|cm|mm|km|in|ft
  double scale = 1.0;            ///< --scale S
  int iterations = 1000;         ///< --power-iterations N for ω_max
};

/// Adds the `info` subcommand to `app`, filling `options` when it is parsed.
CLI::App* add_info_command(CLI::App& app, InfoOptions& options);

/// Runs the command; returns 0, or 2 (exit_bad_input) for a bad file or bad options.
int info_command(const InfoOptions& options);

}  // namespace ressort::cli
