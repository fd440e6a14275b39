// The three scenes of bodies in contact through `ressort compare`, in ressort and in Bullet's
// deformable worlds (compare/README.md §14, §15). Minutes in release (a 64×64 cloth in both
// engines, each with its rk4 reference), so in compare_long_tests (label `long`).
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "compare_fixture.hpp"
#include "ressort/compare/report.hpp"

namespace {

using namespace ressort_compare_test;

// The three scenes of bodies in contact, in ressort and in Bullet's deformable worlds (one soft
// body per body, their contacts on): both engines' intersecting triangle pairs are counted at
// every frame, by the same exact test, into contacts.csv and the report. Each is cut to where its
// bodies first meet (the upper cube lands at ~0.08 s, the jelly reaches the cloth at ~0.02 s, the
// cloth the rod at ~0.2 s); ressort's runs must have none at any frame. cloth_fold runs implicit
// Euler only: its h = 1 ms is 22× semi-implicit Euler's stable step, and that run stops at its
// first steps (the cloth's folding with semi-implicit Euler at a stable step is
// cloth_fold_test.cpp's).
TEST_F(CompareCommand, TheCollidingScenesCountIntersectionsInBothEngines) {
  struct Case {
    std::string scene;
    double duration;  // s
    std::vector<std::string> integrators;
  };
  const std::vector<std::string> both = {"semi-implicit-euler", "implicit-euler"};
  const std::vector<Case> cases = {{"jelly_stack.json", 0.25, both},
                                   {"jelly_through_cloth.json", 0.05, both},
                                   {"cloth_fold.json", 0.25, {"implicit-euler"}}};
  for (const auto& [s, duration, integrators] : cases) {
    const fs::path out = dir_ / fs::path(s).stem();
    std::string list;
    for (const std::string& i : integrators) list += (list.empty() ? "" : ",") + i;
    const Result r = run(scene(s) + " --integrators " + list +
                         " --bullet deformable-implicit,deformable-explicit --repeats 1 --set "
                         "/duration=" +
                         std::to_string(duration) + " --out " + quote(out.string()));
    ASSERT_EQ(r.exit_code, 0) << s << ": " << r.err;
    EXPECT_EQ(first_line(out / "contacts.csv"), ressort::compare::kContactsHeader) << s;
    std::map<std::string, int> frames;
    std::istringstream rows(slurp(out / "contacts.csv"));
    std::string row;
    std::getline(rows, row);
    while (std::getline(rows, row)) {
      const std::string run = row.substr(0, row.find(','));
      ++frames[run];
      if (run.rfind("ressort:", 0) == 0) {
        EXPECT_EQ(row.substr(row.rfind(',') + 1), "0") << s << ": " << row;
      }
    }
    std::vector<std::string> runs = {"bullet:deformable-implicit", "bullet:deformable-explicit"};
    for (const std::string& i : integrators) runs.push_back("ressort:" + i);
    for (const std::string& run : runs) EXPECT_GT(frames[run], 1) << s << ": " << run;
    EXPECT_NE(slurp(out / "report.md").find("## Bodies in contact"), std::string::npos) << s;
  }
}

// The stack comes to rest (engine/README.md §15, "Resting on another body") by the run's
// equilibrium test at its default tolerance — every particle's net force below 1e-3 of its
// weight and its speed below 1e-3 g · 1 s — well inside the scene's 6 s (4.9 s and 4.1 s).
TEST_F(CompareCommand, TheJellyStackComesToRestWithSemiImplicitAndImplicitEuler) {
  for (const char* integrator : {"semi-implicit-euler", "implicit-euler"}) {
    const Result r = ressort("run " + scene("jelly_stack.json") + " --integrator " + integrator +
                             " --until-equilibrium --out " + quote((dir_ / integrator).string()));
    ASSERT_EQ(r.exit_code, 0) << integrator << ": " << r.err;
    EXPECT_NE(r.out.find("equilibrium reached at t = "), std::string::npos) << integrator << ":\n"
                                                                            << r.out;
  }
}

}  // namespace
