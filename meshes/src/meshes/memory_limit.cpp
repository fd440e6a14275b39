#include "ressort/meshes/memory_limit.hpp"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace ressort::meshes {

std::size_t memory_limit() {
  if (const char* text = std::getenv("RESSORT_MEMORY_LIMIT")) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    double scale = 1.0;
    switch (end != nullptr ? *end : '\0') {
      case 'K':
      case 'k':
        scale = 1024.0;
        break;
      case 'M':
      case 'm':
        scale = 1024.0 * 1024;
        break;
      case 'G':
      case 'g':
        scale = 1024.0 * 1024 * 1024;
        break;
      case 'T':
      case 't':
        scale = 1024.0 * 1024 * 1024 * 1024;
        break;
      default:
        break;
    }
    if (end != text && value > 0 && value * scale < 1e19) {
      return static_cast<std::size_t>(value * scale);
    }
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  // Half: the rest is the system's, the outputs' and the other processes'.
  if (pages > 0 && page > 0)
    return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) / 2;
  return std::size_t{4} << 30;
}

std::string memory_problem(double bytes, std::string_view what) {
  const std::size_t limit = memory_limit();
  if (bytes <= static_cast<double>(limit)) return {};
  constexpr double mib = 1024.0 * 1024.0;
  return "would need about " + std::to_string(static_cast<long long>(bytes / mib + 0.5)) +
         " MiB for " + std::string(what) + ", more than the memory limit of " +
         std::to_string(limit >> 20) + " MiB";
}

}  // namespace ressort::meshes
