#pragma once
/// \file
/// The headless run: N frames stepped and drawn into an EGL framebuffer, the last one written as
/// PNG (and its sidecar), median frame times printed.

#include "options.hpp"
#include "simulation.hpp"

namespace ressort::playground {

/// Returns the exit code (exit_no_context when EGL cannot make a context).
int run_headless(const Options& options, Simulation& sim);

}  // namespace ressort::playground
