// The stiff and extreme suite (compare/scenes/extreme/): every case with every integrator ends
// stable or with the guard's diagnosis — no crash, no NaN or Inf in any output file.
#include <string>

#include "extreme_suite.hpp"

namespace {

using namespace ressort_cli_test;

TEST_F(RunCommand, ExtremeSuiteEndsStableOrDiagnosedWithEveryIntegrator) {
  const auto scenes = extreme_scenes();
  ASSERT_GE(scenes.size(), 15u);
  const Result list = run("--list-integrators");
  int diagnosed = 0, finished = 0;
  for (const fs::path& scene : scenes) {
    for (const std::string& integrator : split(list.out, '\n')) {
      if (integrator.empty()) continue;
      const std::string out = scene.stem().string() + "_" + integrator;
      const Result r = run(quote(scene.string()) + " --integrator " + integrator + " --out " + out);
      ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3)
          << scene.stem() << " " << integrator << ": " << r.err;
      if (r.exit_code == 3) {
        ++diagnosed;
        EXPECT_NE(r.err.find("ressort: unstable at step "), std::string::npos) << r.err;
      } else {
        ++finished;
      }
      for (const char* file : {"trajectory.csv", "energy.csv"})
        expect_no_nan_or_inf(work() / out / file);
    }
  }
  // Both outcomes occur: the suite does push integrators past their limits.
  EXPECT_GT(diagnosed, 0);
  EXPECT_GT(finished, 0);
}

}  // namespace
