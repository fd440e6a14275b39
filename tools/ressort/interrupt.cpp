#include "interrupt.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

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

ExitOnInterrupt::ExitOnInterrupt(std::string what) {
  watcher_ = std::thread([this, what = std::move(what)] {
    while (!stop_.load()) {
      if (const int signal = interrupt_signal(); signal != 0) {
        std::fflush(stdout);
        std::fprintf(stderr,
                     "ressort: interrupted by %s during %s: nothing written (it cannot stop "
                     "between frames and keep its runs); the previous outputs are unchanged\n",
                     signal_name(signal).c_str(), what.c_str());
        std::fflush(stderr);
        std::_Exit(interrupted_exit_code(signal));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
}

ExitOnInterrupt::~ExitOnInterrupt() {
  stop_.store(true);
  watcher_.join();
}

}  // namespace ressort::cli
