// The stability study and the sweep over the stiff and extreme suite: both end with exit 0 and no
// NaN or Inf in any output. Labelled `long` (tests/tools/CMakeLists.txt): the release stage runs
// them; the sanitizer stage leaves them out, as its run time there is 15-20 min each and the same
// code paths run under the sanitizers in stability_command_test.cpp and sweep_command_test.cpp.
#include <string>

#include "extreme_suite.hpp"

namespace {

using namespace ressort_cli_test;

TEST_F(RunCommand, StabilityStudyRunsOverTheExtremeSuite) {
  for (const fs::path& scene : extreme_scenes()) {
    const std::string out = scene.stem().string();
    const Result r = ressort("stability " + quote(scene.string()) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << scene.stem() << ": " << r.err;
    expect_no_nan_or_inf(work() / out / "stability.csv");
  }
}

// A short sweep of every case (two steps, one timing repeat): every point ends scored or listed
// as unstable, and no output holds a NaN or an Inf.
TEST_F(RunCommand, SweepRunsOverTheExtremeSuite) {
  for (const fs::path& scene : extreme_scenes()) {
    const std::string out = scene.stem().string();
    const Result r = ressort("sweep " + quote(scene.string()) +
                             " --halvings 1 --repeats 1 --threads 2 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << scene.stem() << ": " << r.err;
    for (const char* file : {"work_precision.csv", "orders.csv", "run_info.json"})
      expect_no_nan_or_inf(work() / out / file);
  }
}

}  // namespace
