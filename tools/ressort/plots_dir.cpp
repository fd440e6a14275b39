#include "plots_dir.hpp"

#include <cstdlib>

// Set by tools/CMakeLists.txt to the source tree's tools/plots; the fallback serves a build that
// does not define it, run from the source root.
#ifndef RESSORT_PLOTS_DIR
#define RESSORT_PLOTS_DIR "tools/plots"
#endif

namespace ressort::cli {

std::filesystem::path plots_dir() {
  if (const char* env = std::getenv("RESSORT_PLOTS_DIR"); env != nullptr && *env != '\0')
    return env;
  return RESSORT_PLOTS_DIR;
}

}  // namespace ressort::cli
