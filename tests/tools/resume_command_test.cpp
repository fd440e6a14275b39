// `ressort run --checkpoint-every` and `ressort resume` (README.md, "Checkpoints and resume"): a
// run killed with SIGKILL between two checkpoints and resumed writes the bytes an uninterrupted
// run writes, with every integrator; bad checkpoints are refused with one line naming the file.
//
// The kill comes at a known step without timing: RESSORT_TEST_STOP_AT_STEP makes the process
// stop itself (SIGSTOP) once that step is taken, and the test, seeing it stopped, kills it with
// SIGKILL, as a user or a scheduler would.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <limits>

#include "cli_fixture.hpp"

namespace ressort_cli_test {
namespace {

// A chain of 10 particles (0.01 kg, 5 cm apart) 0.3 m above a floor with friction. Pinned at
// one end and released horizontally, it swings down and its far half lands, slides and rests on
// the floor, so contacts come and go while Störmer–Verlet's and leapfrog's histories, implicit
// Euler's warm start and the guard's reference are all in play. Free and tilted (each particle
// `rise` m above the one before), it falls, lands end first and comes to rest at t = 1 s.
// Structural springs with axial damping and bending springs over two links; steps of 1 ms,
// 0.4 s.
std::string chain_scene(int frame_rate, bool pinned = true, double rise = 0.0) {
  std::string particles, springs;
  for (int i = 0; i < 10; ++i) {
    particles += (i ? ",\n" : "") + std::string("    {\"position\": [") + std::to_string(0.05 * i) +
                 ", " + std::to_string(0.3 + rise * i) + ", 0], \"mass\": 0.01}";
    if (i + 1 < 10)
      springs += (springs.empty() ? "" : ",\n") + std::string("    {\"particles\": [") +
                 std::to_string(i) + ", " + std::to_string(i + 1) +
                 "], \"stiffness\": 20, \"rest_length\": 0.05, \"damping\": 0.02}";
    if (i + 2 < 10)
      springs += ",\n    {\"particles\": [" + std::to_string(i) + ", " + std::to_string(i + 2) +
                 "], \"stiffness\": 5, \"rest_length\": 0.1}";
  }
  return "{\n  \"name\": \"chain_on_floor\",\n  \"integrator\": \"semi-implicit-euler\",\n"
         "  \"dt\": 0.001,\n  \"duration\": 0.4,\n  \"frame_rate\": " +
         std::to_string(frame_rate) + ",\n  \"particles\": [\n" + particles +
         "\n  ],\n  \"pins\": [" + (pinned ? "0" : "") + "],\n  \"springs\": [\n" + springs +
         "\n  ],\n  \"forces\": {\"gravity\": {\"acceleration\": [0, -9.81, 0]}},\n"
         "  \"colliders\": [{\"plane\": {\"normal\": [0, 1, 0], \"point\": [0, 0, 0]}, "
         "\"static_friction\": 0.5, \"dynamic_friction\": 0.3}]\n}\n";
}

const std::vector<std::string> outputs = {"trajectory.csv", "energy.csv", "bodies.csv"};

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class ResumeCommand : public RunCommand {
 protected:
  void SetUp() override {
    RunCommand::SetUp();
    scene_ = work() / "chain.json";
    std::ofstream(scene_) << chain_scene(50);
  }

  /// `ressort resume x` refuses the checkpoint `file` with one line on stderr that names it and
  /// says `what`, exit code 2, and changes nothing: the checkpoint stays, no x appears.
  void expect_resume_refused(const fs::path& file, const std::string& what) const {
    SCOPED_TRACE(what);
    const Result r = ressort("resume x");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(line_count(r.err), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("ressort: error: " + file.string() + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(fs::exists(file));  // refused: nothing changed, it can still be resumed
    EXPECT_FALSE(fs::exists(work() / "x"));
  }

  /// Starts `ressort ARGS` in work() with RESSORT_TEST_STOP_AT_STEP = `step`, waits until it
  /// stops itself there and kills it with SIGKILL. False (with its exit code in `why`) if it
  /// ended on its own instead.
  bool kill_at_step(std::vector<std::string> args, long step, std::string& why) const {
    const int status = signal_at_step(std::move(args), step, SIGKILL, why);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }

  /// The same with `signal`, the process then continued so that it can handle it: its wait
  /// status (−1, with the reason in `why`, if it ended on its own before the step).
  int signal_at_step(std::vector<std::string> args, long step, int signal, std::string& why) const {
    args.insert(args.begin(), cli.string());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string dir = work().string(), log = (logs() / "killed").string();
    const std::string env = "RESSORT_TEST_STOP_AT_STEP=" + std::to_string(step);
    const pid_t pid = ::fork();
    if (pid == 0) {  // only async-signal-safe calls until exec
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (::chdir(dir.c_str()) != 0 || fd < 0) ::_exit(126);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::putenv(const_cast<char*>(env.c_str()));
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, WUNTRACED);
    if (!WIFSTOPPED(status)) {
      why = "it ended with status " + std::to_string(status) + ": " + read_text(log);
      return -1;
    }
    ::kill(pid, signal);
    ::kill(pid, SIGCONT);
    ::waitpid(pid, &status, 0);
    why = read_text(log);
    return status;
  }

  /// The staging directories beside work()/`dir` holding a checkpoint.
  std::vector<fs::path> checkpoints(const std::string& dir) const {
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(work()))
      if (e.path().filename().string().rfind("." + dir + ".ressort-", 0) == 0 &&
          fs::exists(e.path() / ".ressort-checkpoint"))
        found.push_back(e.path() / ".ressort-checkpoint");
    return found;
  }

  /// Expects the outputs of work()/`a` and work()/`b` to be the same bytes.
  void expect_same_outputs(const std::string& a, const std::string& b) const {
    for (const std::string& name : outputs) {
      const std::string x = bytes_of(work() / a / name), y = bytes_of(work() / b / name);
      EXPECT_FALSE(x.empty()) << a << "/" << name;
      EXPECT_TRUE(x == y) << name << " differs: " << x.size() << " and " << y.size() << " bytes";
    }
  }

  fs::path scene_;
};

TEST_F(ResumeCommand, EveryIntegratorKilledBetweenCheckpointsResumesToTheSameBytes) {
  const Result list = ressort("run --list-integrators");
  ASSERT_EQ(list.exit_code, 0);
  const std::vector<std::string> integrators = split(list.out, '\n');
  ASSERT_GE(integrators.size(), 10u);
  for (const std::string& integrator : integrators) {
    SCOPED_TRACE(integrator);
    const std::string full = "full_" + integrator, resumed = "resumed_" + integrator;
    const Result r = run(quote(scene_.string()) + " --integrator " + integrator + " --out " + full);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The chain does reach the floor (the contacts are exercised).
    double lowest = 1.0;
    for (const std::string& row : read_lines(work() / full / "trajectory.csv"))
      if (row[0] != 'f') lowest = std::min(lowest, std::stod(split(row, ',')[4]));
    EXPECT_LT(lowest, 1e-6);

    // Checkpoints at 0.1, 0.2 s (steps 100, 200); killed at step 250, between two of them.
    std::string why;
    ASSERT_TRUE(kill_at_step({"run", scene_.string(), "--integrator", integrator, "--out", resumed,
                              "--checkpoint-every", "0.1"},
                             250, why))
        << why;
    EXPECT_FALSE(fs::exists(work() / resumed));  // nothing in place: the set was not complete
    ASSERT_EQ(checkpoints(resumed).size(), 1u);
    const Result again = ressort("resume " + resumed);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_TRUE(checkpoints(resumed).empty());  // the finished set holds no checkpoint
    EXPECT_FALSE(fs::exists(work() / resumed / ".ressort-checkpoint"));
    expect_same_outputs(full, resumed);
  }
}

// Contact between bodies: the shipped jelly stack (two lattice jellies, the upper dropped 3 cm
// onto the lower, which rests on the floor), shortened to 0.2 s. The upper lands at t = 0.08 s
// and rests on the lower from there on, so the checkpoint at 0.15 s holds the collision solver's
// candidate pairs and the warm starts of contacts that continue. Killed at t = 0.175 s (after
// the checkpoints at 0.05, 0.1 and 0.15 s) and resumed, it writes an uninterrupted run's bytes
// with every integrator. Störmer–Verlet and leapfrog take steps of 0.25 ms: the scene's 0.5 ms
// exceeds their stable step (0.33 ms).
TEST_F(ResumeCommand, BodiesInContactKilledBetweenCheckpointsResumeToTheSameBytes) {
  const std::string scene = (scenes_dir / "jelly_stack.json").string();
  const Result list = ressort("run --list-integrators");
  ASSERT_EQ(list.exit_code, 0);
  for (const std::string& integrator : split(list.out, '\n')) {
    SCOPED_TRACE(integrator);
    const bool halved = integrator == "stormer-verlet" || integrator == "leapfrog";
    const std::vector<std::string> options = {"--set",        "/duration=0.2",
                                              "--set",        halved ? "/dt=0.00025" : "/dt=0.0005",
                                              "--integrator", integrator};
    std::string quoted;
    for (const std::string& o : options) quoted.append(1, ' ').append(quote(o));
    const std::string full = "full_" + integrator, resumed = "resumed_" + integrator;
    const Result r = run(quote(scene) + quoted + " --out " + full);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The upper jelly (centre of mass 0.33 m up at the start) rests on the lower one (0.2 m
    // tall): it did not fall through it.
    const std::string upper = read_lines(work() / full / "bodies.csv")[2];
    EXPECT_GT(std::stod(split(upper, ',')[9]), 0.28) << upper;
    std::vector<std::string> args = {"run", scene};
    args.insert(args.end(), options.begin(), options.end());
    args.insert(args.end(), {"--out", resumed, "--checkpoint-every", "0.05"});
    std::string why;
    ASSERT_TRUE(kill_at_step(args, halved ? 700 : 350, why)) << why;
    ASSERT_EQ(checkpoints(resumed).size(), 1u);
    const Result again = ressort("resume " + resumed);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    expect_same_outputs(full, resumed);
  }
}

// The collision part of a checkpoint is checked as the rest: a value no checkpoint can hold (an
// impulse that is not finite) is a malformed file, a pair of primitives the scene's surfaces do
// not have is a checkpoint of another world; one line naming the file, exit 2, nothing changed.
// The last edge–edge pair is the last 64 bytes before the collision counters (6 × 8 bytes) and
// the checksum (FNV-1a of the payload, after the 35-byte header), recomputed here so that the
// values themselves are what is refused.
TEST_F(ResumeCommand, BadCollisionValuesInACheckpointAreRefused) {
  const std::string scene = (scenes_dir / "jelly_stack.json").string();
  std::string why;
  ASSERT_TRUE(kill_at_step(
      {"run", scene, "--set", "/duration=0.2", "--out", "x", "--checkpoint-every", "0.1"}, 250,
      why))
      << why;
  const std::vector<fs::path> found = checkpoints("x");
  ASSERT_EQ(found.size(), 1u);
  const fs::path file = found.front();
  const std::string good = bytes_of(file);
  constexpr std::size_t header = 35, counters = 6 * 8, sum = 8, pair = 64;
  ASSERT_GT(good.size(), header + counters + sum + pair);
  const std::size_t last_pair = good.size() - sum - counters - pair;
  const auto write_with = [&](std::size_t at, const auto value) {
    std::string bytes = good;
    std::memcpy(bytes.data() + at, &value, sizeof value);
    std::uint64_t hash = 14695981039346656037ull;
    for (std::size_t k = header; k < bytes.size() - sum; ++k) {
      hash ^= static_cast<unsigned char>(bytes[k]);
      hash *= 1099511628211ull;
    }
    std::memcpy(bytes.data() + bytes.size() - sum, &hash, sum);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  };
  const auto refused = [&](const std::string& what) { expect_resume_refused(file, what); };
  write_with(last_pair + 56, std::numeric_limits<double>::quiet_NaN());  // its recovery impulse
  refused("is malformed: the edge-edge collision pairs: pair ");
  write_with(last_pair + 56, -1.0);
  refused("has an impulse not finite or negative");
  write_with(last_pair + 8, std::int64_t{1} << 30);  // its second edge
  refused("is not of this world: an edge-edge collision pair is not of its colliding bodies'");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << good;
  const Result r = ressort("resume x");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// A cluster ends a job at its time limit with SIGTERM: the run stops after the current frame,
// puts its interrupted set in place with a checkpoint of that moment, and `ressort resume`
// continues it to the bytes of an uninterrupted run. Störmer–Verlet carries a history, the
// others restart from (x, v) alone.
TEST_F(ResumeCommand, ARunStoppedBySigtermOrSigintKeepsACheckpointAndResumesToTheSameBytes) {
  for (const auto& [integrator, signal] :
       {std::pair<std::string, int>{"semi-implicit-euler", SIGTERM}, {"stormer-verlet", SIGINT}}) {
    SCOPED_TRACE(integrator);
    const std::string full = "full_" + integrator, stopped = "stopped_" + integrator;
    const Result r = run(quote(scene_.string()) + " --integrator " + integrator + " --out " + full);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string log;
    const int status = signal_at_step({"run", scene_.string(), "--integrator", integrator, "--out",
                                       stopped, "--checkpoint-every", "0.1"},
                                      250, signal, log);
    ASSERT_TRUE(WIFEXITED(status)) << status << ": " << log;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
    // Stopped at the frame after step 250 (frames every 20 steps): frame 13, t = 0.26 s.
    const std::string name = signal == SIGTERM ? "SIGTERM" : "SIGINT";
    EXPECT_NE(
        log.find("ressort: interrupted by " + name +
                 " at frame 13 (t = 0.26 s): wrote "
                 "complete outputs up to that frame in " +
                 stopped + ", with a checkpoint: `ressort resume " + stopped + "` continues it"),
        std::string::npos)
        << log;
    // The interrupted set is in place, complete to its frame, with its checkpoint.
    EXPECT_EQ(read_lines(work() / stopped / "trajectory.csv").size(), 1u + 14u * 10u);
    EXPECT_TRUE(fs::exists(work() / stopped / ".ressort-checkpoint"));
    EXPECT_TRUE(checkpoints(stopped).empty());
    const Result again = ressort("resume " + stopped);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_FALSE(fs::exists(work() / stopped / ".ressort-checkpoint"));
    expect_same_outputs(full, stopped);
    const Result twice = ressort("resume " + stopped);
    EXPECT_EQ(twice.exit_code, 2);  // the finished set has nothing left to resume
  }
}

TEST_F(ResumeCommand, AKilledRunUntilEquilibriumResumedTwiceWritesTheSameBytes) {
  // 500 frames per second: about 150 kB of trajectory between a checkpoint and the kill, more
  // than the 64 KiB output buffer, so the killed run wrote rows past its checkpoint that the
  // resumed one must cut. Run until the free, tilted chain rests on the floor.
  std::ofstream(scene_) << chain_scene(500, /*pinned=*/false, /*rise=*/0.06);
  const std::string options = " --set /duration=3 --until-equilibrium";
  const Result r = run(quote(scene_.string()) + options + " --out full");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_NE(r.out.find("equilibrium reached at t = 1 s"), std::string::npos) << r.out;
  std::string why;
  const std::vector<std::string> args = {"run",         scene_.string(),       "--set",
                                         "/duration=3", "--until-equilibrium", "--out",
                                         "resumed",     "--checkpoint-every",  "0.25"};
  // Checkpoints every 250 steps: killed at step 420 (resumed from 250), then the resumed run at
  // step 690 (resumed from 500).
  ASSERT_TRUE(kill_at_step(args, 420, why)) << why;
  ASSERT_TRUE(kill_at_step({"resume", "resumed"}, 690, why)) << why;
  const Result again = ressort("resume resumed");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  // Both summaries say the same about the equilibrium.
  const auto equilibrium_line = [](const std::string& out) {
    const std::size_t at = out.find("equilibrium");
    return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
  };
  EXPECT_EQ(equilibrium_line(again.out), equilibrium_line(r.out));
  expect_same_outputs("full", "resumed");
}

TEST_F(ResumeCommand, BadCheckpointsAreRefusedWithOneLineNamingTheFile) {
  std::string why;
  ASSERT_TRUE(
      kill_at_step({"run", scene_.string(), "--out", "x", "--checkpoint-every", "0.1"}, 150, why))
      << why;
  const std::vector<fs::path> found = checkpoints("x");
  ASSERT_EQ(found.size(), 1u);
  const fs::path file = found.front();
  const std::string good = bytes_of(file), scene = bytes_of(scene_);
  const auto refused = [&](const std::string& what) { expect_resume_refused(file, what); };
  const auto write = [](const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  };
  write(file, good.substr(0, good.size() / 2));
  refused("is truncated");
  write(file, good.substr(0, 10));
  refused("is truncated");
  write(file, "garbage, not a checkpoint\n");
  refused("is not a ressort checkpoint");
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  write(file, flipped);
  refused("is corrupted");
  std::string version = good;
  version[19] = static_cast<char>(version[19] + 1);  // the format version, after the magic
  write(file, version);
  refused("checkpoint format 4");
  write(file, good);
  write(scene_, scene + " ");
  refused("changed since the run started");

  // Put back, it resumes to the uninterrupted run's bytes.
  write(scene_, scene);
  const Result full = run(quote(scene_.string()) + " --out full");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const Result r = ressort("resume x");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_outputs("full", "x");
}

// A 16×16 cloth pinned at a corner, copied into work() with its mesh file (0.2 s, 1 ms steps,
// frames every 20 steps): returns the scene's path.
fs::path write_cloth_scene(const fs::path& dir) {
  fs::copy_file(scenes_dir / "../../meshes/models/cloth_quad_16x16.obj", dir / "cloth.obj");
  const fs::path scene = dir / "cloth.json";
  std::ofstream(scene) << R"({"integrator": "semi-implicit-euler", "dt": 0.001, "duration": 0.2,
    "frame_rate": 50, "mesh": {"file": "cloth.obj", "mass": {"total": 1},
    "springs": {"structural": {"stiffness": 100}}, "pins": {"indices": [0]}},
    "forces": {"gravity": {"acceleration": [0, -9.81, 0]}}})";
  return scene;
}

// The checkpoint's hash covers the mesh files a scene names, not only the scene: a resumed run
// of a changed mesh would continue another network's trajectory.
TEST_F(ResumeCommand, AChangedMeshFileIsRefused) {
  const fs::path scene = write_cloth_scene(work());
  const fs::path mesh = work() / "cloth.obj";
  std::string why;
  ASSERT_TRUE(
      kill_at_step({"run", scene.string(), "--out", "x", "--checkpoint-every", "0.05"}, 120, why))
      << why;
  const std::string original = bytes_of(mesh);
  std::ofstream(mesh, std::ios::app) << "# edited\n";
  const Result r = ressort("resume x");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("or a mesh file it names changed since the run started"), std::string::npos)
      << r.err;
  std::ofstream(mesh, std::ios::binary | std::ios::trunc) << original;
  const Result again = ressort("resume x");
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

// Mesh frames are continued too: a run with --export-frames killed between checkpoints (so its
// frames run past the checkpoint, and the resumed run must drop them), or stopped by SIGTERM,
// and resumed, exports the files of an uninterrupted run, byte for byte.
TEST_F(ResumeCommand, MeshFramesResumeToTheSameFiles) {
  const fs::path scene = write_cloth_scene(work());
  const Result full = run(quote(scene.string()) + " --out full --export-frames full/frames");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  std::string why;
  ASSERT_TRUE(kill_at_step({"run", scene.string(), "--out", "killed", "--export-frames",
                            "killed/frames", "--checkpoint-every", "0.05"},
                           130, why))
      << why;
  std::string log;
  const int status = signal_at_step({"run", scene.string(), "--out", "stopped", "--export-frames",
                                     "stopped/frames", "--checkpoint-every", "0.05"},
                                    130, SIGTERM, log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143) << status << ": " << log;
  EXPECT_TRUE(fs::exists(work() / "stopped" / "frames" / "cloth_000007.obj"));  // to t = 0.14 s
  for (const std::string dir : {"killed", "stopped"}) {
    SCOPED_TRACE(dir);
    const Result again = ressort("resume " + dir);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    expect_same_outputs("full", dir);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(work() / "full" / "frames")) {
      names.push_back(e.path().filename().string());
      EXPECT_TRUE(bytes_of(e.path()) == bytes_of(work() / dir / "frames" / names.back()))
          << names.back();
    }
    EXPECT_EQ(names.size(), 11u);  // frames 0 to 10
    EXPECT_EQ(static_cast<std::size_t>(std::distance(
                  fs::directory_iterator(work() / dir / "frames"), fs::directory_iterator())),
              names.size());
  }
}

TEST_F(ResumeCommand, BadOptionsAndNothingToResumeAreBadInput) {
  for (const char* value : {"0", "-1", "abc", "inf", "nan"}) {
    const Result r = run(quote(scene_.string()) + " --out y --checkpoint-every " + value);
    expect_bad_input(r, "ressort: error: ", !fs::exists(work() / "y"));
    EXPECT_NE(r.err.find("--checkpoint-every"), std::string::npos) << r.err;
  }
  expect_bad_input(ressort("resume y"), "ressort: error: resume y: no checkpoint to resume",
                   !fs::exists(work() / "y"));
}

}  // namespace
}  // namespace ressort_cli_test
