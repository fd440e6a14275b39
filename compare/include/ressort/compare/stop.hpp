#pragma once
/// \file
/// A request to end a study early — the `ressort` command's SIGINT or SIGTERM — polled by
/// ressort::compare between frames, so that a comparison or a sweep stops within a frame and
/// still writes what it finished (compare/README.md, "Stopping a study early").

#include <functional>

namespace ressort::compare {

/// True once the study should stop; polled between frames (and every few steps of a timing
/// repeat). Empty: never. It must stay true once it has answered true.
using StopRequest = std::function<bool()>;

/// Thrown by the functions that take a StopRequest and return no run status (the timing
/// repeats, the rk4 references) when it answers true, to unwind the stage in progress.
/// run_comparison() and run_sweep() catch it and keep what was finished; it never leaves them.
struct Stopped {};

/// Throws Stopped when `stop` is set and answers true.
inline void poll(const StopRequest& stop) {
  if (stop && stop()) throw Stopped{};
}

}  // namespace ressort::compare
