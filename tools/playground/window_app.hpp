#pragma once
/// \file
/// The interactive playground: a GLFW window, mouse camera and grab, keyboard shortcuts, the
/// ImGui panel.

#include "options.hpp"
#include "simulation.hpp"

namespace ressort::playground {

/// Returns the exit code (exit_no_context when no window can be opened).
int run_window(const Options& options, Simulation& sim);

}  // namespace ressort::playground
