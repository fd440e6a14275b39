#include "ressort/compare/machine.hpp"

#include <sys/utsname.h>

#include <LinearMath/btScalar.h>
#include <Eigen/Core>
#include <fstream>
#include <thread>

#include "text.hpp"

#ifndef RESSORT_BUILD_TYPE
#define RESSORT_BUILD_TYPE "unknown"
#endif
#ifndef RESSORT_CXX_FLAGS
#define RESSORT_CXX_FLAGS "unknown"
#endif

namespace ressort::compare {

namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

}  // namespace

MachineInfo machine_info() {
  MachineInfo m;
  m.cpu = cpu_model();
  m.hardware_threads = std::thread::hardware_concurrency();
  utsname u{};
  m.os = uname(&u) == 0 ? detail::format("%s %s %s", u.sysname, u.release, u.machine) : "unknown";
  m.compiler = __VERSION__;
  m.build_type = RESSORT_BUILD_TYPE;
  m.flags = RESSORT_CXX_FLAGS;
  m.commit =
#include "git_commit.inc"
      ;
  m.bullet = detail::format("%d.%02d (%s precision)", btGetVersion() / 100, btGetVersion() % 100,
                            sizeof(btScalar) == 8 ? "double" : "single");
  m.eigen =
      detail::format("%d.%d.%d", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  return m;
}

}  // namespace ressort::compare
