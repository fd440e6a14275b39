#include "interrupt.hpp"

#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

namespace ressort::cli {

namespace {

// Lock-free, so reading and writing it is async-signal-safe (C++17 [support.signal]).
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void record_signal(int signal) {
  int none = 0;
  received.compare_exchange_strong(none, signal);  // the first signal wins
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a write or read in progress is resumed, not failed with EINTR. SA_RESETHAND: a
  // second Ctrl-C finds the default action and ends the process at once (the previous outputs
  // stay in place; the unfinished set is a hidden sibling that the next run removes).
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() { return received.load(); }

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return fmt::format("signal {}", signal);
  }
}

int interrupted_exit_code(int signal) { return 128 + signal; }

int end_interrupted(int signal, const std::string& interruption, std::string_view what,
                    const std::filesystem::path& dir, std::string_view more) {
  std::fflush(stdout);
  std::cerr << fmt::format("ressort: interrupted {}: wrote complete outputs {} in {}{}\n",
                           interruption, what, dir.string(), more);
  return interrupted_exit_code(signal);
}

}  // namespace ressort::cli
