// `ressort sweep`: measured convergence orders on the oscillator within ±0.2 of theory (issue,
// engine/README.md §10); results independent of the thread count and of sharding (every column
// but the timing); Bullet's points with --bullet; plots, orders and run_info.json; progress
// lines; bad input.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;

const char* const kHeader =
    "scene,integrator,dt,steps,force_evals,wall_s,err_final,err_max,energy_drift,status";

/// The oscillator's study as the README gives it: h from 0.04 s (hω = 0.4) down to 7.8e-5 s.
const std::string kOscillatorSweep = " --dt-max 0.04 --halvings 9";

/// work_precision.csv without its wall_s column (the only one that may differ between runs).
std::vector<std::string> without_timing(const fs::path& csv) {
  std::vector<std::string> rows;
  for (const std::string& line : read_lines(csv)) {
    std::vector<std::string> f = split(line, ',');
    if (f.size() < 6) return {line};
    f.erase(f.begin() + 5);
    std::string row;
    for (const std::string& field : f) row += field + ",";
    rows.push_back(row);
  }
  return rows;
}

/// orders.csv rows by integrator.
std::map<std::string, std::vector<std::string>> read_orders(const fs::path& csv) {
  const std::vector<std::string> lines = read_lines(csv);
  EXPECT_EQ(lines.at(0),
            "scene,integrator,theory,order_err_final,order_err_max,halvings,dt_min,dt_max,note");
  std::map<std::string, std::vector<std::string>> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<std::string> f = split(lines[k], ',');
    rows[f.at(1)] = f;
  }
  return rows;
}

void expect_orders_match_theory(const std::map<std::string, std::vector<std::string>>& orders,
                                const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const auto& f = orders.at(name);
    const double theory = std::stod(f.at(2));
    ASSERT_FALSE(f.at(3).empty()) << name << ": " << f.back();
    ASSERT_FALSE(f.at(4).empty()) << name << ": " << f.back();
    // ±0.2: the and engine/README.md §10's bound on a mean over 4 halvings.
    EXPECT_NEAR(std::stod(f.at(3)), theory, 0.2) << name << " (final-time error)";
    EXPECT_NEAR(std::stod(f.at(4)), theory, 0.2) << name << " (max-over-frames error)";
    EXPECT_EQ(f.at(5), "4") << name;
  }
}

TEST_F(RunCommand, SweepOrdersOnTheOscillatorMatchTheory) {
  const Result r = ressort("sweep " + quote(oscillator) + kOscillatorSweep + " --repeats 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path dir = work() / "out" / "oscillator_sweep";
  const auto orders = read_orders(dir / "orders.csv");
  ASSERT_EQ(orders.size(), 10u);
  expect_orders_match_theory(
      orders, {"explicit-euler", "semi-implicit-euler", "stormer-verlet", "leapfrog", "taylor2",
               "midpoint", "heun", "rk4", "implicit-euler", "fast-mass-spring"});
  // Printed too.
  EXPECT_NE(r.out.find("order(max)"), std::string::npos) << r.out;

  // 10 schemes × 10 steps; unstable points are listed with their step, not scored.
  const std::vector<std::string> lines = read_lines(dir / "work_precision.csv");
  ASSERT_EQ(lines.size(), 101u);
  EXPECT_EQ(lines[0], kHeader);
  int unstable = 0, roundoff = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> f = split(lines[k], ',');
    ASSERT_EQ(f.size(), 10u) << lines[k];
    EXPECT_EQ(f[0], "oscillator");
    const double dt = std::stod(f[2]);
    const long steps = std::stol(f[3]);
    if (f[9].rfind("unstable at step ", 0) == 0) {
      ++unstable;
      EXPECT_TRUE(f[6].empty() && f[7].empty()) << lines[k];
      EXPECT_LT(steps, std::lround(2.0 / dt)) << lines[k];
      continue;
    }
    EXPECT_EQ(steps, std::lround(2.0 / dt)) << lines[k];
    // Force evaluations per step: 4 for rk4, 2 for the RK2 pair, 1 for the others (+1 for the
    // first step of every explicit scheme and fast mass-spring: the accepted state's a(x, v) is
    // reused, engine/README.md §16).
    const long evals = std::stol(f[4]);
    const long per_step = f[1] == "rk4" ? 4 : (f[1] == "midpoint" || f[1] == "heun") ? 2 : 1;
    const bool multistep = f[1] != "implicit-euler";
    EXPECT_EQ(evals, per_step * steps + (multistep ? 1 : 0)) << lines[k];
    if (f[9] == "ok (round-off)") ++roundoff;
    EXPECT_GT(std::stod(f[5]), 0.0) << lines[k];
  }
  // Explicit Euler at hω = 0.4 and 0.2 gains energy past the guard's bound; rk4 reaches
  // round-off below 3e-4 s.
  EXPECT_GE(unstable, 2);
  EXPECT_GE(roundoff, 1);
  for (const char* file : {"run_info.json", "orders.csv"}) EXPECT_TRUE(fs::exists(dir / file));
  // A line per 10% of the work on stderr when it is not a terminal: at most ten (a run that
  // takes the total past several tenths at once gives one line), ending at 100%.
  EXPECT_NE(r.err.find("sweep: 100% of the work done"), std::string::npos) << r.err;
  std::size_t lines_of_progress = 0;
  for (const std::string& line : split(r.err, '\n'))
    if (line.find("% of the work done after ") != std::string::npos) ++lines_of_progress;
  EXPECT_GE(lines_of_progress, 2u) << r.err;
  EXPECT_LE(lines_of_progress, 10u) << r.err;
}

TEST_F(RunCommand, SweepResultsDoNotDependOnTheThreadCountOrOnSharding) {
  // The hanging chain has no closed form: its reference is rk4, refined by the same rule in
  // every process.
  const std::string scene = quote((scenes_dir / "hanging_chain.json").string());
  const std::string common = " --set /duration=2 --halvings 3 --repeats 1";
  ASSERT_EQ(ressort("sweep " + scene + common + " --threads 1 --out t1").exit_code, 0);
  ASSERT_EQ(ressort("sweep " + scene + common + " --threads 2 --out t2").exit_code, 0);
  ASSERT_EQ(ressort("sweep " + scene + common + " --shard 1/3 --out s1").exit_code, 0);
  ASSERT_EQ(ressort("sweep " + scene + common + " --shard 2/3 --threads 1 --out s2").exit_code, 0);
  ASSERT_EQ(ressort("sweep " + scene + common + " --shard 3/3 --out s3").exit_code, 0);
  // A shard writes no orders or plots: they need every point.
  EXPECT_FALSE(fs::exists(work() / "s1" / "orders.csv"));
  const Result merged = ressort("sweep --merge s2 s3 s1 --out m");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const auto reference = without_timing(work() / "t1" / "work_precision.csv");
  ASSERT_EQ(reference.size(), 41u);  // 10 schemes × 4 steps + header
  EXPECT_EQ(without_timing(work() / "t2" / "work_precision.csv"), reference);
  EXPECT_EQ(without_timing(work() / "m" / "work_precision.csv"), reference);
  EXPECT_EQ(read_text(work() / "m" / "orders.csv"), read_text(work() / "t1" / "orders.csv"));
  EXPECT_NE(read_text(work() / "t1" / "run_info.json").find("\"kind\": \"rk4\""),
            std::string::npos);

  // A missing shard is bad input, and nothing is written.
  const Result missing = ressort("sweep --merge s1 s3 --out m2");
  expect_bad_input(missing, "ressort: error: ", !fs::exists(work() / "m2"));
  EXPECT_NE(missing.err.find("shard"), std::string::npos) << missing.err;
}

TEST_F(RunCommand, SweepWithBulletAddsItsPoints) {
  const Result r = ressort("sweep " + quote(oscillator) + kOscillatorSweep +
                           " --integrators semi-implicit-euler,implicit-euler-predicted --bullet "
                           "--repeats 1 --threads 2 --out b");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto orders = read_orders(work() / "b" / "orders.csv");
  ASSERT_EQ(orders.size(), 4u);
  // Bullet's deformable worlds are backward Euler (one Newton step) and symplectic Euler:
  // first order, like their ressort counterparts.
  expect_orders_match_theory(orders, {"semi-implicit-euler", "implicit-euler-predicted",
                                      "bullet:deformable-implicit", "bullet:deformable-explicit"});
  for (const std::string& line : read_lines(work() / "b" / "work_precision.csv")) {
    if (line.find(",bullet:") == std::string::npos) continue;
    EXPECT_TRUE(split(line, ',').at(4).empty()) << "Bullet does not count its force evaluations";
  }
}

TEST_F(RunCommand, SweepPlotsThePngAndSvgAndRecordsTheMachine) {
  const Result r = ressort("sweep " + quote(oscillator) + " --halvings 1 --repeats 1 --out p");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string info = read_text(work() / "p" / "run_info.json");
  for (const char* key : {"\"cpu\"", "\"compiler\"", "\"flags\"", "\"commit\"", "\"threads\"",
                          "\"reference\"", "\"bullet\""})
    EXPECT_NE(info.find(key), std::string::npos) << key;
  EXPECT_EQ(std::system(("python3 -m json.tool " +
                         quote((work() / "p" / "run_info.json").string()) + " > /dev/null")
                            .c_str()),
            0)
      << "run_info.json is not valid JSON:\n"
      << info;
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot is not on the PATH (tools/setup installs gnuplot-nox)";
  EXPECT_EQ(read_text(work() / "p" / "work_precision.png").substr(1, 3), "PNG");
  EXPECT_NE(read_text(work() / "p" / "work_precision.svg").find("<svg"), std::string::npos);
  // The plot's hidden data and driver files are gone; the set's manifest stays.
  for (const auto& entry : fs::directory_iterator(work() / "p"))
    if (entry.path().filename() != ".ressort-output") {
      EXPECT_NE(entry.path().filename().string().front(), '.') << entry.path();
    }
}

// On a terminal the progress is a bar with an ETA, redrawn in place. util-linux `script` gives
// the command a pseudo-terminal (its output, the terminal's, lands in the typescript file).
TEST_F(RunCommand, SweepDrawsAProgressBarOnATerminal) {
  if (std::system("command -v script > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "util-linux script is not on the PATH: no pseudo-terminal to test with";
  const std::string command =
      quote(cli.string()) + " sweep " + quote(oscillator) + " --halvings 2 --repeats 1 --out bar";
  const Result r = shell("script -qec " + quote(command) + " typescript");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string screen = read_text(work() / "typescript");
  EXPECT_NE(screen.find("\r  sweep ["), std::string::npos) << screen;
  EXPECT_NE(screen.find("] 100%  ETA"), std::string::npos) << screen;
  EXPECT_EQ(screen.find("of the work done"), std::string::npos) << "no 10% lines on a terminal";
}

TEST_F(RunCommand, SweepBadInput) {
  // A step that does not divide the duration (2 s).
  expect_bad_input(ressort("sweep " + quote(oscillator) + " --dt-max 0.3"),
                   "ressort: error: --dt-max 0.3 s does not divide", work_is_empty());
  expect_bad_input(ressort("sweep " + quote(oscillator) + " --shard 3/2"),
                   "ressort: error: --shard 3/2", work_is_empty());
  expect_bad_input(ressort("sweep " + quote(oscillator) + " --shard two"),
                   "ressort: error: --shard two", work_is_empty());
  expect_bad_input(ressort("sweep " + quote(oscillator) + " --integrators rk5"),
                   "ressort: error: --integrators: unknown integrator \"rk5\"", work_is_empty());
  expect_bad_input(ressort("sweep --merge nowhere"), "ressort: error: nowhere/run_info.json",
                   work_is_empty());
  expect_bad_input(ressort("sweep"), "ressort: error: sweep: a SCENE file is required",
                   work_is_empty());
}

}  // namespace
