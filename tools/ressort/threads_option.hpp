#pragma once
// --threads N of the commands that step a world (run, stability, compare): the threads of each
// body's spring pass (WorldSettings::threads, engine/README.md §16; bit-identical results for
// every count). `ressort sweep --threads` is different: parallel runs, each on one thread.

#include <CLI/CLI.hpp>

namespace ressort::cli {

/// Adds --threads N (N ≥ 1) to `cmd`, into `threads`; `default_text` says what 0 (not given)
/// means for this command.
void add_threads_option(CLI::App& cmd, int& threads, const char* default_text);

/// `requested`, or every hardware thread (at least 1) when 0.
int engine_threads(int requested);

}  // namespace ressort::cli
