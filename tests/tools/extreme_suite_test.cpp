// The stiff and extreme suite (compare/scenes/extreme/): every case with every integrator ends
// stable or with the guard's diagnosis — no crash, no NaN or Inf in any output file.
#include <algorithm>
#include <regex>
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

// NaN or Inf as a word, in any case and spelling printf or JSON writers use ("nan", "-inf",
// "Infinity"): a word, so that a key like "run_info" does not count.
void expect_no_nan_or_inf(const fs::path& file) {
  const std::string text = read_text(file);
  ASSERT_FALSE(text.empty()) << file;
  static const std::regex bad(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
  std::smatch m;
  EXPECT_FALSE(std::regex_search(text, m, bad)) << file << ": " << m.str();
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
