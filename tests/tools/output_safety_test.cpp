// Outputs that survive a kill (README.md, "Outputs that survive a kill"): every command that
// writes an output directory is killed with SIGKILL at 20 random moments and must leave the
// previous complete set or a new complete set, never a truncated file or a mix of two runs;
// SIGINT and SIGTERM stop a run after the current frame with complete files; a write error
// (file size limit, full disk) is reported at once with its cause, leaving the previous set.
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <thread>

#include "cli_fixture.hpp"

namespace {

using namespace ressort_cli_test;
using Clock = std::chrono::steady_clock;

const std::string cloth = (scenes_dir / "hanging_cloth.json").string();

/// A `ressort` process started without a shell, so that the test holds its pid.
class Child {
 public:
  /// Starts `ressort ARGS` in `cwd`, stdout and stderr into `log`.out and `log`.err. With
  /// `file_size_limit` > 0: RLIMIT_FSIZE of that many bytes and SIGXFSZ ignored, so a write
  /// past it fails with EFBIG.
  Child(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& log,
        rlim_t file_size_limit = 0)
      : out_(log.string() + ".out"), err_(log.string() + ".err") {
    std::vector<std::string> words = {cli.string()};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const std::string dir = cwd.string(), out = out_.string(), err = err_.string();
    start_ = Clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {  // only async-signal-safe calls until exec
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (::chdir(dir.c_str()) != 0 || o < 0 || e < 0) ::_exit(126);
      ::dup2(o, 1);
      ::dup2(e, 2);
      if (file_size_limit > 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{file_size_limit, file_size_limit};
        ::setrlimit(RLIMIT_FSIZE, &limit);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }

  void signal(int sig) const { ::kill(pid_, sig); }
  /// Waits for the end (at most `timeout` s, then SIGKILL); returns the exit code, or 128 +
  /// the signal that killed it.
  int wait(double timeout = 60.0) {
    int status = 0;
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) ::kill(pid_, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    reaped_ = true;
    seconds_ = std::chrono::duration<double>(Clock::now() - start_).count();
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  /// Waits until stdout holds `text` (at most `timeout` s); false if the process ended first.
  bool wait_for_output(const std::string& text, double timeout = 30.0) const {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
    while (Clock::now() < deadline) {
      if (read_text(out_).find(text) != std::string::npos) return true;
      siginfo_t info{};
      if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
          info.si_pid != 0)
        return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  std::string out() const { return read_text(out_); }
  std::string err() const { return read_text(err_); }
  double seconds() const { return seconds_; }  ///< wall time of the process, s

 private:
  fs::path out_, err_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  Clock::time_point start_;
  double seconds_ = 0.0;
};

/// An output directory's manifest (.ressort-output).
struct Manifest {
  std::string run, command, status;
  std::map<std::string, std::uintmax_t> files;  ///< path in the set → size, bytes
};

/// Reads DIR/.ressort-output; nothing if it is missing or not a manifest.
std::optional<Manifest> read_manifest(const fs::path& dir) {
  const std::vector<std::string> lines = read_lines(dir / ".ressort-output");
  if (lines.empty() || lines[0] != "ressort output set") return std::nullopt;
  Manifest m;
  for (const std::string& line : lines) {
    const std::size_t space = line.find(' ');
    const std::string key = line.substr(0, space), value = line.substr(space + 1);
    if (key == "run") m.run = value;
    if (key == "command") m.command = value;
    if (key == "status") m.status = value;
    if (key == "file") {
      const std::size_t at = value.find(' ');
      m.files[value.substr(at + 1)] = std::stoull(value.substr(0, at));
    }
  }
  return m;
}

/// Every regular file under `dir`, by path relative to it, with its size.
std::map<std::string, std::uintmax_t> listing(const fs::path& dir) {
  std::map<std::string, std::uintmax_t> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != ".ressort-output")
      files[e.path().lexically_relative(dir).generic_string()] = e.file_size();
  return files;
}

/// Checks that `dir` holds exactly the files its manifest lists, at their sizes (so none is
/// truncated, missing, extra or left from another run), and no .partial file; returns the
/// manifest (nothing, with a failure, when that does not hold).
std::optional<Manifest> expect_one_complete_set(const fs::path& dir, const std::string& where) {
  const std::optional<Manifest> m = read_manifest(dir);
  if (!m) {
    ADD_FAILURE() << where << ": " << dir << " exists without a manifest";
    return std::nullopt;
  }
  const auto files = listing(dir);
  EXPECT_EQ(files, m->files) << where << ": the files differ from the manifest of run " << m->run;
  for (const auto& [name, size] : files)
    EXPECT_EQ(name.find(".partial"), std::string::npos) << where << ": " << name;
  return files == m->files ? m : std::nullopt;
}

std::size_t lines_of(const fs::path& file) { return line_count(read_text(file)); }

/// The number of frames in a run's output set; checks the files agree on it.
std::size_t run_frames(const fs::path& dir, std::size_t particles, const std::string& where) {
  const std::size_t frames = lines_of(dir / "energy.csv") - 1;
  EXPECT_EQ(lines_of(dir / "trajectory.csv"), 1 + particles * frames) << where;
  EXPECT_EQ(read_lines(dir / "trajectory.csv").back().rfind(std::to_string(frames - 1) + ",", 0),
            0u)
      << where;
  EXPECT_GE(lines_of(dir / "bodies.csv"), 2u) << where;
  return frames;
}

/// PNG and SVG files end as written by a complete gnuplot run.
void expect_complete_plots(const fs::path& dir, const std::string& where) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string text = read_text(e.path());
    if (e.path().extension() == ".png") {
      EXPECT_EQ(text.substr(text.size() - 8, 4), "IEND") << where << ": " << e.path();
    }
    if (e.path().extension() == ".svg") {
      EXPECT_NE(text.find("</svg>"), std::string::npos) << where << ": " << e.path();
    }
  }
}

/// One command of the kill test: run A is the previous set, B the run that is killed; `check`
/// tells whether a complete set is A's or B's (and fails if it is neither).
struct Case {
  std::string name;
  std::vector<std::string> common;  ///< the arguments of both runs (before `--out set`)
  std::vector<std::string> a, b;    ///< then those of run A, and those of run B
  std::function<char(const fs::path& dir, const std::string& where)> check;
};

class OutputSafety : public RunCommand {
 protected:
  fs::path log(const std::string& name) const { return logs() / name; }

  /// The kill test of one command (README.md, "Outputs that survive a kill").
  void kill_at_random_moments(const Case& c) {
    const char* env = std::getenv("RESSORT_KILL_SEED");
    const unsigned seed = env != nullptr ? static_cast<unsigned>(std::stoul(env)) : 17u;
    std::cout << "[ kill seed ] " << c.name << ": " << seed << " (set RESSORT_KILL_SEED)\n";
    RecordProperty("kill_seed", static_cast<int>(seed));
    std::mt19937 random(seed);
    // "{out}" in an argument stands for the output directory.
    const auto with_out = [&c](const std::vector<std::string>& own, const std::string& dir) {
      std::vector<std::string> args = c.common;
      args.insert(args.end(), own.begin(), own.end());
      for (std::string& a : args)
        if (const std::size_t at = a.find("{out}"); at != std::string::npos) a.replace(at, 5, dir);
      args.insert(args.end(), {"--out", dir});
      return args;
    };
    // The previous set, and how long the killed run takes when left alone.
    Child a(with_out(c.a, "set"), work(), log("a"));
    ASSERT_EQ(a.wait(), 0) << a.err();
    Child timed(with_out(c.b, "timed"), work(), log("timed"));
    ASSERT_EQ(timed.wait(), 0) << timed.err();
    const double duration = timed.seconds();
    std::cout << "[ kill seed ] " << c.name << ": an uninterrupted run takes " << duration
              << " s\n";
    EXPECT_EQ(c.check(work() / "timed", "uninterrupted"), 'B');

    std::optional<Manifest> previous = expect_one_complete_set(work() / "set", "run A");
    ASSERT_TRUE(previous);
    ASSERT_EQ(c.check(work() / "set", "run A"), 'A');
    std::map<std::string, std::string> previous_text;
    for (const auto& [name, size] : previous->files)
      previous_text[name] = read_text(work() / "set" / name);

    // Half the moments anywhere in the run, half near its end, where the outputs are written
    // and put in place.
    std::uniform_real_distribution<double> anywhere(0.0, duration),
        end(0.8 * duration, 1.5 * duration);
    int gone = 0, kept = 0, replaced = 0;
    for (int k = 0; k < 20; ++k) {
      const double at = k % 2 == 0 ? anywhere(random) : end(random);
      const std::string where = c.name + ", kill " + std::to_string(k) + " at " +
                                std::to_string(at) + " s, seed " + std::to_string(seed);
      {
        Child b(with_out(c.b, "set"), work(), log("b"));
        std::this_thread::sleep_for(std::chrono::duration<double>(at));
        b.signal(SIGKILL);
        b.wait();
      }
      if (!fs::exists(work() / "set")) {
        ++gone;  // allowed: "the previous complete set or none"
        previous.reset();
        continue;
      }
      const std::optional<Manifest> now = expect_one_complete_set(work() / "set", where);
      if (!now) continue;
      if (previous && now->run == previous->run) {
        ++kept;  // the previous set, byte for byte
        for (const auto& [name, text] : previous_text)
          EXPECT_EQ(read_text(work() / "set" / name), text) << where << ": " << name;
        continue;
      }
      ++replaced;  // a new complete set: B's
      EXPECT_EQ(now->status, "complete") << where;
      EXPECT_EQ(c.check(work() / "set", where), 'B') << where;
      expect_complete_plots(work() / "set", where);
      previous = now;
      previous_text.clear();
      for (const auto& [name, size] : now->files)
        previous_text[name] = read_text(work() / "set" / name);
    }
    std::cout << "[ kill seed ] " << c.name << ": previous set kept " << kept << ", replaced "
              << replaced << ", none " << gone << "\n";

    // A run left alone puts its set in place and removes what the killed runs left.
    Child last(with_out(c.b, "set"), work(), log("last"));
    ASSERT_EQ(last.wait(), 0) << last.err();
    ASSERT_TRUE(expect_one_complete_set(work() / "set", "last run"));
    for (const auto& e : fs::directory_iterator(work()))
      EXPECT_EQ(e.path().filename().string().rfind(".set.ressort-", 0), std::string::npos)
          << "left by a killed run: " << e.path();
  }
};

TEST_F(OutputSafety, RunKilledAtRandomMomentsLeavesOneCompleteSet) {
  // Oscillator, 2 particles at 1000 frames/s: A 2001 frames, B 40001 (about 7 MB of CSV).
  const std::vector<std::string> common = {"run", oscillator, "--frame-rate", "1000"};
  kill_at_random_moments({"run",
                          common,
                          {"--duration", "2"},
                          {"--duration", "40"},
                          [](const fs::path& dir, const std::string& where) {
                            const std::size_t frames = run_frames(dir, 2, where);
                            return frames == 2001 ? 'A' : frames == 40001 ? 'B' : '?';
                          }});
}

TEST_F(OutputSafety, FrameExportKilledAtRandomMomentsLeavesOneCompleteSet) {
  // The cloth's surface per frame (an OBJ file of 0.1 s each), inside the output directory:
  // one set.
  const std::vector<std::string> common = {"run", cloth, "--export-frames", "{out}/frames"};
  kill_at_random_moments({"frame export",
                          common,
                          {"--duration", "0.05"},
                          {"--duration", "0.12"},
                          [](const fs::path& dir, const std::string& where) {
                            const std::size_t frames = lines_of(dir / "energy.csv") - 1;
                            std::size_t objs = 0;
                            for (const auto& e : fs::directory_iterator(dir / "frames")) {
                              ++objs;
                              const std::string text = read_text(e.path());
                              EXPECT_EQ(text.back(), '\n') << where << ": " << e.path();
                            }
                            EXPECT_EQ(objs, frames) << where;
                            return frames == 2 ? 'A' : frames == 4 ? 'B' : '?';
                          }});
}

TEST_F(OutputSafety, StabilityKilledAtRandomMomentsLeavesOneCompleteSet) {
  const std::vector<std::string> common = {"stability", oscillator, "--periods", "5"};
  kill_at_random_moments({"stability",
                          common,
                          {"--integrators", "semi-implicit-euler"},
                          {"--integrators", "semi-implicit-euler,leapfrog,rk4"},
                          [](const fs::path& dir, const std::string& where) {
                            const std::size_t rows = lines_of(dir / "stability.csv") - 1;
                            expect_complete_plots(dir, where);
                            return rows == 1 ? 'A' : rows == 3 ? 'B' : '?';
                          }});
}

TEST_F(OutputSafety, CompareKilledAtRandomMomentsLeavesOneCompleteSet) {
  const std::vector<std::string> common = {
      "compare",  oscillator, "--integrators", "semi-implicit-euler,rk4",
      "--bullet", "none",     "--repeats",     "1"};
  kill_at_random_moments(
      {"compare",
       common,
       {"--set", "/duration=0.25"},
       {"--set", "/duration=1"},
       [](const fs::path& dir, const std::string& where) {
         // frames.csv: the reference and two runs, one row per frame (100 frames/s).
         const std::size_t rows = lines_of(dir / "frames.csv") - 1;
         EXPECT_EQ(lines_of(dir / "summary.csv"), 3u) << where;
         EXPECT_NE(read_text(dir / "report.md").find("reference"), std::string::npos) << where;
         return rows == 3 * 26 ? 'A' : rows == 3 * 101 ? 'B' : '?';
       }});
}

TEST_F(OutputSafety, SweepKilledAtRandomMomentsLeavesOneCompleteSet) {
  const std::vector<std::string> common = {
      "sweep",     oscillator, "--integrators", "semi-implicit-euler,rk4",
      "--repeats", "1",        "--threads",     "1"};
  kill_at_random_moments({"sweep",
                          common,
                          {"--halvings", "1"},
                          {"--halvings", "3"},
                          [](const fs::path& dir, const std::string& where) {
                            const std::size_t rows = lines_of(dir / "work_precision.csv") - 1;
                            EXPECT_EQ(lines_of(dir / "orders.csv"), 3u) << where;
                            EXPECT_EQ(read_lines(dir / "run_info.json").back(), "}") << where;
                            return rows == 2 * 2 ? 'A' : rows == 2 * 4 ? 'B' : '?';
                          }});
}

/// Starts a long run, waits until it is stepping, sends `sig`: the run stops after the current
/// frame with complete files that say so, exit 128 + sig.
void expect_run_stops_on(int sig, const std::string& name, const fs::path& work,
                         const fs::path& log) {
  // 2e8 steps of the oscillator at 1000 frames/s: minutes if the signal were ignored (2e6 steps
  // took 0.2 s on a fast machine and ended before the signal was sent).
  Child run({"run", oscillator, "--dt", "1e-5", "--duration", "2000", "--frame-rate", "1000",
             "--out", "result"},
            work, log);
  const auto deadline = Clock::now() + std::chrono::seconds(20);
  bool staging = false;  // the staging directory exists once the handlers are installed
  while (!staging && Clock::now() < deadline) {
    for (const auto& e : fs::directory_iterator(work))
      staging = staging || e.path().filename().string().rfind(".result.ressort-", 0) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(staging);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  run.signal(sig);
  EXPECT_EQ(run.wait(), 128 + sig) << run.err();
  EXPECT_LT(run.seconds(), 10.0);
  // One line on stderr: which signal, the frame and its time.
  const std::string err = run.err();
  EXPECT_EQ(line_count(err), 1u) << err;
  const std::string prefix = "ressort: interrupted by " + name + " at frame ";
  ASSERT_EQ(err.rfind(prefix, 0), 0u) << err;
  const std::size_t frame = std::stoul(err.substr(prefix.size()));
  EXPECT_NE(err.find("(t = "), std::string::npos) << err;
  EXPECT_NE(run.out().find("interrupted by " + name + " at frame " + std::to_string(frame)),
            std::string::npos)
      << run.out();
  // Complete files up to that frame, marked interrupted.
  const std::optional<Manifest> m = expect_one_complete_set(work / "result", name);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->status.rfind("interrupted by " + name + " at frame " + std::to_string(frame), 0), 0u)
      << m->status;
  EXPECT_EQ(run_frames(work / "result", 2, name), frame + 1);
}

TEST_F(OutputSafety, SigintStopsARunAfterTheCurrentFrame) {
  expect_run_stops_on(SIGINT, "SIGINT", work(), log("int"));
}

TEST_F(OutputSafety, SigtermStopsARunAfterTheCurrentFrame) {
  expect_run_stops_on(SIGTERM, "SIGTERM", work(), log("term"));
}

TEST_F(OutputSafety, SigtermStopsStabilityAfterTheCurrentIntegrator) {
  // 1000 periods per trial: about 0.1 s per integrator.
  Child s({"stability", oscillator, "--periods", "1000", "--out", "s"}, work(), log("s"));
  ASSERT_TRUE(s.wait_for_output("integrator")) << s.err();  // the table's header: measuring
  s.signal(SIGTERM);
  EXPECT_EQ(s.wait(), 143) << s.err();
  EXPECT_EQ(s.err().rfind("ressort: interrupted by SIGTERM after ", 0), 0u) << s.err();
  const std::optional<Manifest> m = expect_one_complete_set(work() / "s", "stability");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->status.rfind("interrupted by SIGTERM after ", 0), 0u) << m->status;
  const std::size_t rows = lines_of(work() / "s" / "stability.csv") - 1;
  EXPECT_GE(rows, 1u);
  EXPECT_LT(rows, 10u);  // not every integrator
}

/// The last line of a process's stderr (a sweep's progress lines come before it).
std::string last_line(const std::string& err) {
  const std::size_t last = err.rfind('\n', err.size() - 2);
  return err.substr(last == std::string::npos ? 0 : last + 1);
}

TEST_F(OutputSafety, SigintOrSigtermStopsACompareOrSweepWithWhatItFinished) {
  // compare with SIGINT, sweep with SIGTERM: 2e6 steps per run, two schemes, so the signal
  // (100 ms after the start) arrives during the first run and the study stops within a frame.
  for (const std::string command : {"compare", "sweep"}) {
    SCOPED_TRACE(command);
    const bool compare = command == "compare";
    const int signal = compare ? SIGINT : SIGTERM;
    const std::string name = compare ? "SIGINT" : "SIGTERM";
    std::vector<std::string> args = {
        command,     oscillator, "--integrators", "semi-implicit-euler,rk4",
        "--repeats", "1",        "--out",         "o_" + command,
        "--set",     "/dt=1e-5", "--set",         "/duration=20"};
    if (compare) args.insert(args.end(), {"--bullet", "none"});
    if (!compare) args.insert(args.end(), {"--halvings", "1", "--threads", "1"});
    Child run(args, work(), log(command));
    ASSERT_TRUE(run.wait_for_output("ressort " + command + ": ")) << run.err();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    run.signal(signal);
    EXPECT_EQ(run.wait(), compare ? 130 : 143) << run.err();
    EXPECT_LT(run.seconds(), 10.0);
    const std::string expected = compare ? "ressort: interrupted by SIGINT during the run of "
                                         : "ressort: interrupted by SIGTERM after ";
    EXPECT_EQ(last_line(run.err()).rfind(expected, 0), 0u) << run.err();
    const std::optional<Manifest> m = expect_one_complete_set(work() / ("o_" + command), command);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->status.rfind("interrupted by " + name + " ", 0), 0u) << m->status;
    const fs::path dir = work() / ("o_" + command);
    if (compare) {
      // The first run cut at a frame, the second not run; the exact reference still measures it.
      const std::string summary = read_text(dir / "summary.csv");
      EXPECT_EQ(line_count(summary), 2u) << summary;
      EXPECT_NE(summary.find(",interrupted\n"), std::string::npos) << summary;
      const std::string report = read_text(dir / "report.md");
      EXPECT_NE(report.find("**Stopped early**, during the run of ressort:semi-implicit-euler"),
                std::string::npos);
      EXPECT_NE(report.find("not run: ressort:rk4"), std::string::npos);
      EXPECT_EQ(read_text(dir / "frames.csv").find("nan"), std::string::npos);
    } else {
      // 4 runs, not all finished: the rows are the runs that did, as run_info.json says.
      const std::size_t rows = lines_of(dir / "work_precision.csv") - 1;
      EXPECT_LT(rows, 4u);
      EXPECT_NE(
          read_text(dir / "run_info.json")
              .find("\"stopped\": \"stopped early after " + std::to_string(rows) + " of 4 runs"),
          std::string::npos);
    }
  }
}

TEST_F(OutputSafety, ASweepShardStoppedEarlyIsNotMerged) {
  Child shard(
      {"sweep", oscillator, "--integrators", "semi-implicit-euler", "--repeats", "1", "--halvings",
       "0", "--shard", "1/1", "--out", "shard", "--set", "/dt=1e-5", "--set", "/duration=20"},
      work(), log("shard"));
  ASSERT_TRUE(shard.wait_for_output("ressort sweep: ")) << shard.err();
  shard.signal(SIGINT);
  ASSERT_EQ(shard.wait(), 130) << shard.err();
  Child merge({"sweep", "--merge", "shard", "--out", "merged"}, work(), log("merge"));
  EXPECT_EQ(merge.wait(), 2) << merge.err();
  EXPECT_EQ(merge.err(),
            "ressort: error: shard: shard 1/1 was stopped early (SIGINT or SIGTERM; its "
            "run_info.json says \"stopped\"): run it again before merging\n");
  EXPECT_FALSE(fs::exists(work() / "merged"));
}

TEST_F(OutputSafety, FileSizeLimitIsReportedAtOnceWithItsCause) {
  Child first({"run", oscillator, "--out", "result"}, work(), log("first"));
  ASSERT_EQ(first.wait(), 0) << first.err();
  const std::optional<Manifest> previous = read_manifest(work() / "result");
  ASSERT_TRUE(previous);
  // 200 KB per file (RLIMIT_FSIZE, SIGXFSZ ignored: EFBIG); the run would write 200 MB.
  Child run({"run", oscillator, "--duration", "2000", "--frame-rate", "1000", "--out", "result"},
            work(), log("limited"), 200 * 1024);
  EXPECT_EQ(run.wait(), 1) << run.err();
  EXPECT_LT(run.seconds(), 5.0) << "noticed late";
  EXPECT_EQ(run.err(),
            "ressort: error: cannot write the outputs in result: cannot write "
            "result/trajectory.csv: " +
                std::string(std::strerror(EFBIG)) + "\n");
  EXPECT_TRUE(run.out().empty()) << run.out();
  // The previous set is untouched; the unfinished one is gone.
  const std::optional<Manifest> now = expect_one_complete_set(work() / "result", "EFBIG");
  ASSERT_TRUE(now);
  EXPECT_EQ(now->run, previous->run);
  for (const auto& e : fs::directory_iterator(work()))
    EXPECT_EQ(e.path().filename().string().front() == '.', false) << e.path();
}

/// A 64 KiB tmpfs at work()/disk, when this process may mount one (root in a mount-capable
/// environment); unmounted at the end.
class FullDisk : public OutputSafety {
 protected:
  void SetUp() override {
    OutputSafety::SetUp();
    fs::create_directories(disk());
    mounted_ = ::mount("tmpfs", disk().c_str(), "tmpfs", 0, "size=64k") == 0;
    why_ = mounted_ ? "" : std::strerror(errno);
  }
  void TearDown() override {
    if (mounted_) ::umount2(disk().c_str(), MNT_DETACH);
    OutputSafety::TearDown();
  }
  fs::path disk() const { return work() / "disk"; }
  bool mounted_ = false;
  std::string why_;  ///< why the mount failed
};

TEST_F(FullDisk, NoSpaceLeftIsReportedAtOnceWithItsCause) {
  if (!mounted_)
    GTEST_SKIP() << "cannot mount a 64 KiB tmpfs here (" << why_
                 << "): needs root and mount rights; FileSizeLimitIsReportedAtOnceWithItsCause "
                    "checks the same path with EFBIG";
  const std::string nospace = std::strerror(ENOSPC);
  // run: the trajectory outgrows the disk while the run goes on.
  Child run({"run", oscillator, "--duration", "2000", "--out", "disk/result"}, work(), log("run"));
  EXPECT_EQ(run.wait(), 1) << run.err();
  EXPECT_LT(run.seconds(), 5.0) << "noticed late";
  // The first file whose 64 KiB buffer meets the full disk.
  const std::string err = run.err();
  EXPECT_EQ(line_count(err), 1u) << err;
  EXPECT_EQ(err.rfind("ressort: error: cannot write the outputs in disk/result: cannot write "
                      "disk/result/",
                      0),
            0u)
      << err;
  EXPECT_NE(err.find(".csv: " + nospace + "\n"), std::string::npos) << err;
  EXPECT_TRUE(fs::is_empty(disk())) << "no output, no staging directory left";
  // compare: its files are written by ressort::compare; the cause is still named.
  Child compare({"compare", oscillator, "--integrators", "semi-implicit-euler,rk4", "--bullet",
                 "none", "--repeats", "1", "--set", "/duration=20", "--out", "disk/c"},
                work(), log("compare"));
  EXPECT_EQ(compare.wait(), 1) << compare.err();
  EXPECT_EQ(compare.err().rfind("ressort: error: cannot write the outputs in disk/c: ", 0), 0u)
      << compare.err();
  EXPECT_NE(compare.err().find(nospace), std::string::npos) << compare.err();
  EXPECT_TRUE(fs::is_empty(disk()));
}

}  // namespace
