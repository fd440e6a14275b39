#pragma once
/// \file
/// When every run of a comparison is sampled, so that all runs (and the reference) are compared
/// at the same times.

#include <cstdint>
#include <vector>

namespace ressort::compare {

/// The steps of size h (s) at which frames are taken over `duration` (s) at `frame_rate`
/// (frames per simulated second), by the rule of `ressort run`: the run takes round(duration / h)
/// steps; frame 0 is the initial state (step 0); frame k is the first step n with
/// n h ≥ k / frame_rate − 1e-9 h. A step reached by several frame times is listed once. The
/// times n h are multiples of h, so a reference stepped with h / 2^j passes through all of them.
std::vector<std::int64_t> frame_steps(double duration, double frame_rate, double h);

}  // namespace ressort::compare
