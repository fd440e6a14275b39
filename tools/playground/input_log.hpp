#pragma once
/// \file
/// The playground's recording (the common format, its end line and hash: recording.hpp): every
/// call that changes the world (grab, drag, release, panel values, reset, a frame of dt, a single
/// step) as one line of text, in order, with every double as a hexadecimal float.
///
/// Lines (numbers as hexadecimal floats, flags 0 or 1):
/// - `ressort-playground-input 1`: the header;
/// - `grab ox oy oz dx dy dz k c`: World::grab of the ray (m; any length) with the spring's
///   stiffness (N/m) and damping (N·s/m);
/// - `move x y z`: World::move_grab to the target (m); `release`: World::release;
/// - `params integrator dt substeps k× c× drag g_on gx gy gz wind_on wx wy wz ρ reset_on_blow_up`:
///   the panel's values (Params);
/// - `reset`: the world rebuilt from the scene;
/// - `frame dt`: World::step(dt), one frame; `step`: World::step(), one internal step;
/// - `end frames hash`: the last line of a finished recording.

#include <cstddef>
#include <sstream>
#include <string>

#include "recording.hpp"

namespace ressort::playground {

class Simulation;

/// The playground's first line.
inline const std::string playground_header = "ressort-playground-input 1";

/// Applies lines from `next` up to and including the next frame or step line (one drawn frame).
/// Returns the index after it. Throws RecordingError for a malformed line.
std::size_t replay_frame(Simulation& sim, const Recording& recording, std::size_t next);

struct Params;
/// The `params` line of `params`, and the Params of a params line after its first word.
std::string params_line(const Params& params);
Params params_from_line(std::istringstream& in);

}  // namespace ressort::playground
