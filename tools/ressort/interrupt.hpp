#pragma once
/// \file
/// SIGINT and SIGTERM: recorded by a handler that does nothing else, read between frames.

#include <atomic>
#include <string>
#include <thread>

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

/// For the studies whose library calls cannot stop midway (`ressort compare`, `ressort sweep`:
/// their runs are stepped inside ressort::compare, with no hook between frames). While one of
/// these is alive, a watcher thread ends the process within 50 ms of a SIGINT or SIGTERM, with
/// one line on stderr and interrupted_exit_code(): nothing of the study is written, and the
/// previous outputs stay as they were (the output set is created only once the study is done,
/// and then the watcher is gone, so the writing itself is never cut short).
class ExitOnInterrupt {
 public:
  /// `what` names the study in the message, e.g. "the comparison".
  explicit ExitOnInterrupt(std::string what);
  ~ExitOnInterrupt();
  ExitOnInterrupt(const ExitOnInterrupt&) = delete;
  ExitOnInterrupt& operator=(const ExitOnInterrupt&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::thread watcher_;
};

}  // namespace ressort::cli
