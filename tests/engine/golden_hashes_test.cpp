// Golden hashes (engine/README.md §11): the final state of a small scene under every integrator,
// hashed bit for bit after 50 steps, against the values recorded in golden_hashes.txt. A change
// that alters any result, by one rounding, is seen here and must be explained in its commit; the
// run is repeated three times on one thread and three on two, which must all agree.
//
// After a change that is meant to alter results: run
//   build/bin/engine_tests --gtest_filter=GoldenHashes.*
// check that the integrators it names are the ones the change should move, and paste the table
// it prints into tests/engine/golden_hashes.txt.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "networks.hpp"

namespace ressort {
namespace {

// FNV-1a (64 bits) over the bytes of x then v: any changed bit changes the hash.
std::uint64_t state_hash(const State& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const Eigen::Matrix3Xd& m) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(m.data());
    for (std::size_t k = 0; k < static_cast<std::size_t>(m.size()) * sizeof(double); ++k) {
      h ^= bytes[k];
      h *= 1099511628211ull;
    }
  };
  add(s.x);
  add(s.v);
  return h;
}

// A 32×32 cloth (5,826 springs: the spring pass splits on two threads), pinned at two corners,
// with a swirl, its low side moving down onto a floor 10 µm below it (contacts from the fourth
// step on for every integrator), with drag: springs, damping, gravity, drag, pins and the
// supports' friction all enter the hash.
std::uint64_t run(Integrator integrator, int threads) {
  Model model;
  State s;
  s.x = test::add_cloth_grid(model, 32, 1.0, 0.3, 1.0, 1000.0, 0.05, /*bending=*/true);
  s.v = Eigen::Matrix3Xd::Zero(3, s.x.cols());
  for (int i = 0; i < s.x.cols(); ++i)
    s.v.col(i) = Eigen::Vector3d(-s.x(2, i), 0.1 * s.x(0, i), s.x(0, i));
  model.pinned.assign(static_cast<std::size_t>(s.x.cols()), false);
  model.pinned[0] = model.pinned[31] = true;
  model.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  model.viscous_drag = 1e-3;
  model.colliders.push_back(Collider{Plane{Eigen::Vector3d::UnitY(), 0.3 - 1e-5}, {0.5, 0.4, 0.0}});
  WorldSettings settings;
  settings.integrator = integrator;
  settings.dt = 5e-5;
  settings.threads = threads;
  const std::size_t springs = model.springs.size();
  World w(std::move(model), std::move(s), settings);
  EXPECT_GE(springs, 2u * 2048u);  // engine/README.md §16: split only with ≥ 2,048 per thread
  int first_contact = -1;
  for (int n = 0; n < 50; ++n) {
    EXPECT_TRUE(w.step().ok()) << integrator_name(integrator);
    if (first_contact < 0 && w.contact_count() > 0) first_contact = n + 1;
  }
  EXPECT_GT(first_contact, 0) << integrator_name(integrator);
  return state_hash(w.state());
}

std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> golden;
  std::ifstream in(RESSORT_GOLDEN_HASHES);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, hash;
    fields >> name >> hash;
    golden[name] = hash;
  }
  return golden;
}

TEST(GoldenHashes, EveryIntegratorEndsWhereItDidAndTheSameOnEveryRunAndThreadCount) {
  const std::map<std::string, std::string> golden = read_golden();
  ASSERT_FALSE(golden.empty()) << "cannot read " << RESSORT_GOLDEN_HASHES;
  std::string table;
  bool changed = false;
  for (const Integrator i : all_integrators()) {
    const std::uint64_t first = run(i, 1);
    for (const int threads : {1, 1, 2, 2, 2})
      EXPECT_EQ(run(i, threads), first) << integrator_name(i) << ", " << threads << " thread(s)";
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(first));
    const std::string name(integrator_name(i));
    table += name + " " + hex + "\n";
    const auto it = golden.find(name);
    if (it == golden.end() || it->second != hex) {
      changed = true;
      ADD_FAILURE() << name << ": hash " << hex << ", golden "
                    << (it == golden.end() ? "absent" : it->second);
    }
  }
  if (changed) std::printf("The hashes of this build (golden_hashes.txt):\n%s", table.c_str());
}

#if defined(RESSORT_TUNED_BUILD)
// The tuned twin of this test (tests/engine/CMakeLists.txt, RESSORT_TUNED_CHECK) says what
// -march=native gave it, so that a pass on a CPU without wider instructions is not taken for a
// check of them.
TEST(GoldenHashes, TheTunedBuildUsesWiderInstructions) {
#if defined(__AVX__) || defined(__FMA__)
  SUCCEED();
#else
  GTEST_SKIP() << "this CPU has neither AVX nor FMA: the tuned build is the portable one";
#endif
}
#endif

}  // namespace
}  // namespace ressort
