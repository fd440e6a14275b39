#include "threads_option.hpp"

#include <algorithm>
#include <string>
#include <thread>

namespace ressort::cli {

void add_threads_option(CLI::App& cmd, int& threads, const char* default_text) {
  cmd.add_option("--threads", threads,
                 std::string("Threads of each body's force pass (results do not depend on it); "
                             "default: ") +
                     default_text)
      ->type_name("N")
      ->check(CLI::Range(1, 1024));
}

int engine_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace ressort::cli
