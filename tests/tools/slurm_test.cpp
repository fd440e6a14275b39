// `ressort sweep --submit slurm` against a real Slurm (issue 16): a one-node cluster started
// here (munged, slurmctld, slurmd; /work/shared/SLURM.md), a sweep submitted as a job array of
// three shards and a merge job, its outputs against the unsharded sweep's; then a shard
// cancelled, the merge refusing and naming it, the shard resubmitted and the merge giving the
// same outputs. Skipped where it cannot run: not root, Slurm or munge not installed, or a
// sanitizer build (the shards would run the instrumented ressort many times over).
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include "cli_fixture.hpp"

namespace ressort_cli_test {
namespace {

using namespace std::chrono_literals;

/// stdout of a shell command line, and its exit status.
struct Output {
  int exit_code = -1;
  std::string text;
};

Output capture(const std::string& line) {
  Output o;
  FILE* pipe = ::popen((line + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return o;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    o.text.append(buffer, n);
  const int status = ::pclose(pipe);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

/// Where `program` is: on PATH, or in /usr/sbin (the daemons, for a PATH without it); empty if
/// neither.
std::string locate(const std::string& program) {
  if (capture("command -v " + program + " >/dev/null").exit_code == 0) return program;
  const fs::path sbin = fs::path("/usr/sbin") / program;
  return fs::exists(sbin) ? sbin.string() : "";
}

/// A TCP port nobody listens on now (the kernel's pick), so that the cluster does not clash
/// with another Slurm on the machine (the default ports 6817/6818) or another run of this test.
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = 0;
  socklen_t size = sizeof address;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) == 0)
    port = ntohs(address.sin_port);
  ::close(fd);
  return port;
}

/// Waits until `done()` or `timeout`; true if it became done.
template <class Predicate>
bool wait_for(Predicate done, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(250ms);
  }
  return true;
}

/// Stops a daemon by the pid in its pid file: SIGTERM, then SIGKILL after 10 s.
void stop_daemon(const fs::path& pid_file) {
  std::ifstream in(pid_file);
  pid_t pid = 0;
  if (!(in >> pid) || pid <= 1) return;
  if (::kill(pid, SIGTERM) != 0) return;
  if (!wait_for([pid] { return ::kill(pid, 0) != 0; }, 10s)) ::kill(pid, SIGKILL);
}

/// A one-node Slurm in `dir`, its own configuration and ports; the client commands find it
/// through SLURM_CONF. The destructor cancels what is left in the queue and stops the daemons
/// it started (munged only if it started it), so a failed assertion leaves nothing running.
class Cluster {
 public:
  explicit Cluster(const fs::path& dir) : dir_(dir) {}
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;
  ~Cluster() {
    if (started_slurm_) {
      capture("scancel --quiet --user=root");  // SLURM_CONF: only this cluster
      wait_for([this] { return queue().empty(); }, 20s);
      stop_daemon(dir_ / "slurmd.pid");
      stop_daemon(dir_ / "slurmctld.pid");
    }
    if (started_munged_) stop_daemon(munged_pid_file_);
  }

  /// Empty when the cluster is up, else what went wrong.
  std::string start() {
    if (capture("(munge -n | unmunge) >/dev/null").exit_code != 0) {
      // As SLURM.md: /run/munge owned by munge, munged run as munge (it refuses to run as root
      // with a key it does not own).
      const Output o = capture(
          "mkdir -p /run/munge && chown munge:munge /run/munge && "
          "runuser -u munge -- " +
          locate("munged"));
      if (o.exit_code != 0) return "munged did not start: " + o.text;
      started_munged_ = true;
      if (!wait_for([] { return capture("(munge -n | unmunge) >/dev/null").exit_code == 0; }, 10s))
        return "munge -n | unmunge still fails 10 s after starting munged";
    }
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    const std::string host = capture("hostname -s").text;
    const std::string node = host.substr(0, host.find_first_of("\r\n"));
    const int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int controller = free_port();
    int daemon = free_port();
    while (daemon == controller) daemon = free_port();
    const fs::path conf = dir_ / "slurm.conf";
    std::ofstream out(conf);
    const std::string d = dir_.string();
    out << "ClusterName=ressorttest\n"
        << "SlurmctldHost=" << node << "\n"
        << "SlurmctldPort=" << controller << "\n"
        << "SlurmdPort=" << daemon << "\n"
        << "SlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\n"
        << "StateSaveLocation=" << d << "/state\n"
        << "SlurmdSpoolDir=" << d << "/spool\n"
        << "SlurmctldPidFile=" << d << "/slurmctld.pid\n"
        << "SlurmdPidFile=" << d << "/slurmd.pid\n"
        << "SlurmctldLogFile=" << d << "/slurmctld.log\n"
        << "SlurmdLogFile=" << d << "/slurmd.log\n"
        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
        << "SchedulerType=sched/backfill\nSelectType=select/cons_tres\n"
        << "SelectTypeParameters=CR_Core\nReturnToService=2\nMpiDefault=none\n"
        << "NodeName=" << node << " CPUs=" << cpus << " State=UNKNOWN\n"
        << "PartitionName=debug Nodes=" << node << " Default=YES MaxTime=INFINITE State=UP\n";
    out.close();
    ::setenv("SLURM_CONF", conf.c_str(), 1);  // for sbatch, squeue, ... and the ressort commands
    started_slurm_ = true;
    for (const char* daemon_name : {"slurmctld", "slurmd"}) {
      const Output o = capture(locate(daemon_name) + " -f " + quote(conf.string()));
      if (o.exit_code != 0) return std::string(daemon_name) + " did not start: " + o.text;
    }
    if (!wait_for([] { return capture("sinfo -h -o %T").text == "idle\n"; }, 30s))
      return "the node is not idle 30 s after starting the daemons: sinfo says " +
             capture("sinfo -h -o %T").text + log_tails();
    return {};
  }

  /// The jobs still pending or running.
  static std::string queue() { return capture("squeue -h -o '%i %T'").text; }

  /// Waits until the queue is empty; empty, or why not.
  std::string wait_for_empty_queue(std::chrono::seconds timeout) const {
    if (wait_for([] { return queue().empty(); }, timeout)) return {};
    return "jobs still queued after " + std::to_string(timeout.count()) + " s:\n" + queue() +
           log_tails();
  }

  /// The state of a job ("COMPLETED", "CANCELLED", ...), which slurmctld keeps for MinJobAge
  /// (300 s) after it ends.
  static std::string state(const std::string& job) {
    const std::string text = capture("scontrol show job " + job).text;
    std::smatch m;
    return std::regex_search(text, m, std::regex("JobState=(\\S+)")) ? m[1].str() : text;
  }

  std::string log_tails() const {
    return "\nslurmctld.log:\n" +
           capture("tail -n 15 " + quote((dir_ / "slurmctld.log").string())).text +
           "slurmd.log:\n" + capture("tail -n 15 " + quote((dir_ / "slurmd.log").string())).text;
  }

 private:
  fs::path dir_;
  fs::path munged_pid_file_ = "/run/munge/munged.pid";  // munged's own: munge must own its dir
  bool started_munged_ = false, started_slurm_ = false;
};

/// The lines of a work_precision.csv without the wall_s column (the one that depends on the
/// machine's load: every other column is the same however the sweep is split).
std::vector<std::string> without_wall_s(const fs::path& csv) {
  std::vector<std::string> lines;
  for (const std::string& line : read_lines(csv)) {
    std::vector<std::string> f = split(line, ',');
    if (f.size() > 5) f.erase(f.begin() + 5);
    std::string joined;
    for (const std::string& s : f) joined += (joined.empty() ? "" : ",") + s;
    lines.push_back(joined);
  }
  return lines;
}

std::set<std::string> file_names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// The entries of a run_info.json that say what was measured, and on what, each key with the
/// distinct lines it has: "machine", "build", "scene", "sweep" (the options) and "reference". A
/// merge's own entries say how it was made; its shards' (in "merged_from") say what they
/// measured, so every shard must have the unsharded sweep's lines.
std::map<std::string, std::set<std::string>> measured_run_info(const fs::path& run_info) {
  std::map<std::string, std::set<std::string>> entries;
  for (const std::string& line : read_lines(run_info))
    for (const char* key : {"machine", "build", "scene", "sweep", "reference"})
      if (line.rfind("  \"" + std::string(key) + "\": ", 0) == 0) entries[key].insert(line);
  return entries;
}

/// The job ids that `ressort sweep --submit slurm` prints.
std::pair<std::string, std::string> job_ids(const std::string& out) {
  std::smatch array, merge;
  std::regex_search(out, array, std::regex("array job (\\d+)"));
  std::regex_search(out, merge, std::regex("merge job (\\d+)"));
  return {array.empty() ? "" : array[1].str(), merge.empty() ? "" : merge[1].str()};
}

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
  return false;
}

TEST_F(RunCommand, SlurmRunsTheSweepAsAJobArrayAndMergesIt) {
  if (sanitized()) GTEST_SKIP() << "a sanitizer build: the Slurm test runs in the release build";
  if (::geteuid() != 0) GTEST_SKIP() << "not root: cannot start slurmctld, slurmd and munged";
  for (const char* program : {"slurmctld", "slurmd", "munged", "munge", "unmunge", "sbatch",
                              "squeue", "scancel", "scontrol", "sinfo", "runuser"})
    if (locate(program).empty())
      GTEST_SKIP() << program << " is not installed (tools/setup installs slurm-wlm and munge)";

  const auto start = std::chrono::steady_clock::now();
  Cluster cluster(root_ / "slurm");
  const std::string problem = cluster.start();
  ASSERT_TRUE(problem.empty()) << problem;

  // 10 schemes x 3 steps over 2 s of the chain: about a second per shard.
  const std::string scene = quote((scenes_dir / "hanging_chain.json").string());
  const std::string common = " --set /duration=2 --halvings 2 --repeats 1";
  const fs::path plain = work() / "plain", sharded = work() / "sweep";
  const Result whole = ressort("sweep " + scene + common + " --threads 1 --out plain");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  const Result submitted =
      ressort("sweep " + scene + common + " --submit slurm --shards 3 --out sweep");
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out << submitted.err;
  const auto [array, merge] = job_ids(submitted.out);
  ASSERT_FALSE(array.empty() || merge.empty()) << submitted.out;
  const std::string work_dir = work().string() + "/sweep.slurm";
  EXPECT_NE(submitted.out.find("squeue -j " + array + "," + merge), std::string::npos)
      << submitted.out;
  EXPECT_NE(submitted.out.find("sbatch --array=I " + work_dir + "/shards.sbatch"),
            std::string::npos)
      << submitted.out;
  // sbatch refusing a script is bad input, one line, and leaves nothing behind.
  expect_bad_input(
      ressort("sweep " + scene + common +
              " --submit slurm --shards 3 --slurm-option=--partition=nosuch --out bad"),
      "ressort: error: sbatch ", !fs::exists(work() / "bad.slurm"));
  std::string waited = cluster.wait_for_empty_queue(120s);
  ASSERT_TRUE(waited.empty()) << waited;
  ASSERT_EQ(Cluster::state(merge), "COMPLETED")
      << read_text(fs::path(work_dir) / "logs" / ("merge-" + merge + ".out"));

  // The merged sweep is the unsharded one: the same files; every column of work_precision.csv
  // but wall_s and orders.csv (computed from the errors only) byte for byte; in run_info.json
  // the same machine, build, scene, sweep options (--threads 1 in both: SLURM_CPUS_PER_TASK is
  // unset) and reference, not how it was made (command, date, elapsed time). The plots differ
  // in the wall times they draw, .ressort-output in run id and sizes.
  EXPECT_EQ(file_names(sharded), file_names(plain));
  const auto rows = without_wall_s(plain / "work_precision.csv");
  ASSERT_EQ(rows.size(), 31u);  // 10 schemes x 3 steps + header
  EXPECT_EQ(without_wall_s(sharded / "work_precision.csv"), rows);
  EXPECT_EQ(read_text(sharded / "orders.csv"), read_text(plain / "orders.csv"));
  const auto info = measured_run_info(plain / "run_info.json");
  ASSERT_EQ(info.size(), 5u);
  EXPECT_EQ(measured_run_info(sharded / "run_info.json"), info);

  // A shard cancelled before it runs (the scripts held, --hold, so that it can be): the merge
  // job is cancelled with it (--kill-on-invalid-dep), and the merge refuses the incomplete set,
  // naming the shard and how to run it again.
  const Result held = ressort("sweep " + scene + common +
                              " --submit slurm --shards 3 --slurm-option=--hold --out again");
  ASSERT_EQ(held.exit_code, 0) << held.out << held.err;
  const auto [array2, merge2] = job_ids(held.out);
  ASSERT_FALSE(array2.empty() || merge2.empty()) << held.out;
  ASSERT_EQ(capture("scancel " + array2 + "_2").exit_code, 0);
  ASSERT_EQ(capture("scontrol release " + array2 + " " + merge2).exit_code, 0);
  waited = cluster.wait_for_empty_queue(120s);
  ASSERT_TRUE(waited.empty()) << waited;
  EXPECT_EQ(Cluster::state(merge2), "CANCELLED");
  const std::string again = work().string() + "/again.slurm";
  const Result refused = shell("bash " + quote(again + "/merge.sbatch"));
  EXPECT_EQ(refused.exit_code, 2) << refused.out << refused.err;
  EXPECT_EQ(refused.err, "ressort: error: shard 2/3 is missing: " + again +
                             "/shard-2 has no work_precision.csv; rerun it with: sbatch "
                             "--array=2 " +
                             again + "/shards.sbatch\n");
  // ressort's own merge, given the shards there are, names the missing one too.
  const Result partial = ressort("sweep --merge " + quote(again + "/shard-1") + " " +
                                 quote(again + "/shard-3") + " --out again");
  EXPECT_EQ(partial.exit_code, 2) << partial.err;
  EXPECT_NE(partial.err.find("shard 2/3 is missing"), std::string::npos) << partial.err;
  EXPECT_FALSE(fs::exists(work() / "again"));

  // Shard 2 again, as the message says (held too: the script has --hold), then the merge.
  const Output rerun = capture("sbatch --parsable --array=2 " + quote(again + "/shards.sbatch"));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.text;
  const std::string shard2 = rerun.text.substr(0, rerun.text.find_first_of(";\n"));
  const Output remerge = capture("sbatch --parsable --dependency=afterok:" + shard2 + " " +
                                 quote(again + "/merge.sbatch"));
  ASSERT_EQ(remerge.exit_code, 0) << remerge.text;
  const std::string merge3 = remerge.text.substr(0, remerge.text.find_first_of(";\n"));
  ASSERT_EQ(capture("scontrol release " + shard2 + " " + merge3).exit_code, 0);
  waited = cluster.wait_for_empty_queue(120s);
  ASSERT_TRUE(waited.empty()) << waited;
  ASSERT_EQ(Cluster::state(merge3), "COMPLETED")
      << read_text(fs::path(again) / "logs" / ("merge-" + merge3 + ".out"));
  EXPECT_EQ(without_wall_s(work() / "again" / "work_precision.csv"), rows);
  EXPECT_EQ(read_text(work() / "again" / "orders.csv"), read_text(plain / "orders.csv"));
  std::cout << "slurm test: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s\n";
}

TEST_F(RunCommand, SlurmSubmitRejectsBadOptions) {
  const std::string scene = quote((scenes_dir / "hanging_chain.json").string());
  expect_bad_input(ressort("sweep " + scene + " --submit pbs --shards 3 --out x"),
                   "ressort: error: --submit pbs: the only batch system supported is slurm",
                   !fs::exists(work() / "x"));
  expect_bad_input(ressort("sweep " + scene + " --submit slurm --out x"),
                   "ressort: error: --submit slurm needs --shards N", !fs::exists(work() / "x"));
  expect_bad_input(ressort("sweep " + scene + " --submit slurm --shards 3"),
                   "ressort: error: --submit slurm needs --out DIR", work_is_empty());
  expect_bad_input(ressort("sweep " + scene + " --shards 3 --out x"),
                   "ressort: error: --shards N needs --submit slurm", work_is_empty());
  expect_bad_input(
      ressort("sweep " + scene + " --submit slurm --shards 3 --slurm-option=--array=1-9 --out x"),
      "ressort: error: --slurm-option --array=1-9: ressort sets", work_is_empty());
  // No sbatch on PATH (ressort itself is found by its absolute path).
  expect_bad_input(shell("PATH=/nonexistent " + quote(cli.string()) + " sweep " + scene +
                         " --submit slurm --shards 3 --out x"),
                   "ressort: error: --submit slurm: sbatch is not on PATH", work_is_empty());
}

}  // namespace
}  // namespace ressort_cli_test
