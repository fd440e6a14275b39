#pragma once
/// \file
/// The ImGui panel (integrator, h, substeps, stiffness, damping, drag, gravity, wind, pause /
/// step / reset, energy plot, stability warning, guard events, frame times) and the help window
/// listing the keyboard and mouse shortcuts.

#include <string>

#include "frame_stats.hpp"
#include "simulation.hpp"

namespace ressort::playground {

/// What the user asked for through the panel this frame.
struct PanelActions {
  bool reset = false;
  bool step = false;
};

/// Draws the panel (between ImGui::NewFrame and ImGui::Render) and applies the changed values to
/// the simulation through Simulation::set_params.
PanelActions draw_panel(Simulation& sim, const FrameStats& stats, const std::string& renderer);

/// The help window; `open` becomes false when it is closed.
void draw_help(bool& open);

}  // namespace ressort::playground
