// The stiff and extreme suite (compare/scenes/extreme/): every case with every integrator ends
// stable or with the guard's diagnosis — no crash, no NaN or Inf in any output file.
#include <algorithm>
#include <cctype>
#include <string>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

std::vector<fs::path> extreme_scenes() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(scenes_dir / "extreme")) {
    if (entry.path().extension() == ".json") scenes.push_back(entry.path());
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

void expect_no_nan_or_inf(const fs::path& file) {
  std::string text = read_text(file);
  ASSERT_FALSE(text.empty()) << file;
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  EXPECT_EQ(text.find("nan"), std::string::npos) << file;
  EXPECT_EQ(text.find("inf"), std::string::npos) << file;
}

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

TEST_F(RunCommand, StabilityStudyRunsOverTheExtremeSuite) {
  for (const fs::path& scene : extreme_scenes()) {
    const std::string out = scene.stem().string();
    const Result r = ressort("stability " + quote(scene.string()) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << scene.stem() << ": " << r.err;
    expect_no_nan_or_inf(work() / out / "stability.csv");
  }
}

}  // namespace
