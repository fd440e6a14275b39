#pragma once
/// \file
/// SIGINT and SIGTERM: recorded by a handler that does nothing else, read between frames.

#include <filesystem>
#include <string>
#include <string_view>

namespace ressort::cli {

/// Installs handlers for SIGINT and SIGTERM (sigaction, SA_RESTART) that only store the signal
/// number in a lock-free atomic: no I/O, allocation or lock in the handler (README.md, "Outputs
/// that survive a kill"). Commands read it between frames with
/// interrupt_signal(); until a command looks, the process goes on.
void install_interrupt_handlers();

/// The first SIGINT or SIGTERM received since install_interrupt_handlers(), or 0.
int interrupt_signal();

/// "SIGINT" or "SIGTERM".
std::string signal_name(int signal);

/// The exit code of a run stopped by `signal`: 128 + its number, as a shell reports a process
/// killed by it (130 for SIGINT, 143 for SIGTERM), so scripts see the stop whichever way.
int interrupted_exit_code(int signal);

/// How every command ends once `signal` stopped it and its outputs are in place, after its own
/// lines on stdout: flushes them, writes the one line `ressort: interrupted <interruption>:
/// wrote complete outputs <what> in <dir><more>` on stderr and returns
/// interrupted_exit_code(signal).
int end_interrupted(int signal, const std::string& interruption, std::string_view what,
                    const std::filesystem::path& dir, std::string_view more = {});

}  // namespace ressort::cli
