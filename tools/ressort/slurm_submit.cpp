#include "slurm_submit.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>

#include "command_error.hpp"
#include "output_set.hpp"
#include "partial_file.hpp"
#include "run_command.hpp"

extern char** environ;

namespace ressort::cli {

namespace fs = std::filesystem;

namespace {

/// The first executable `name` in $PATH, or nothing.
std::optional<fs::path> find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(end > start ? dirs.substr(start, end - start) : ".") / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

/// What a child process printed and how it ended.
struct Child {
  int exit_code = -1;  ///< its exit status, -1 if it could not be run or died of a signal
  std::string out, err;
};

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      text.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(fd);
  return text;
}

/// Runs `argv` (looked up in $PATH) without a shell, so that no path needs quoting, capturing
/// stdout and stderr. sbatch and scancel print a few lines at most: reading one pipe to its end
/// before the other cannot fill the second.
Child run(const std::vector<std::string>& argv) {
  Child child;
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return child;
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    return child;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  child.out = read_all(out[0]);
  child.err = read_all(err[0]);
  if (spawned != 0) {
    child.err = std::strerror(spawned);
    return child;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) child.exit_code = WEXITSTATUS(status);
  return child;
}

/// `text` on one line: its lines joined by "; ", without the trailing newline.
std::string one_line(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at))
    text.replace(at, 1, "; ");
  return text;
}

/// The job id printed by `sbatch --parsable` ("id" or "id;cluster"), or empty.
std::string job_id(const std::string& parsable) {
  std::string id;
  for (const char c : parsable) {
    if (!std::isdigit(static_cast<unsigned char>(c))) break;
    id += c;
  }
  return id;
}

/// Submits `script` with sbatch; the job id, or nothing after reporting why on stderr.
std::optional<std::string> sbatch(const std::vector<std::string>& options, const fs::path& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script.string());
  const Child c = run(argv);
  const std::string id = job_id(c.out);
  if (c.exit_code != 0 || id.empty()) {
    error(exit_bad_input, fmt::format("sbatch {} failed{}: {}", script.string(),
                                      c.exit_code > 0 ? fmt::format(" (exit {})", c.exit_code) : "",
                                      one_line(c.err.empty() ? c.out : c.err)));
    return std::nullopt;
  }
  std::cerr << c.err;  // sbatch's warnings, if any
  return id;
}

/// Writes `text` to `path` (complete or not at all) and makes it executable, so that a script
/// can be run by hand as well as by sbatch.
void write_script(const fs::path& path, const std::string& text) {
  PartialFile file(path);
  file.write(text);
  file.commit();
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

/// Prepares the work directory: creates it and its logs/, and removes the shard outputs of an
/// earlier submission, which a merge could otherwise take for this one's. Empty, or the reason
/// it cannot be used.
std::string prepare_work_dir(const fs::path& work) {
  std::error_code ec;
  if (fs::exists(work, ec) && !fs::is_directory(work, ec))
    return work.string() + ": exists and is not a directory (it would hold the scripts)";
  fs::create_directories(work / "logs", ec);
  if (ec) return fmt::format("cannot create {}: {}", (work / "logs").string(), ec.message());
  for (const fs::directory_entry& e : fs::directory_iterator(work, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("shard-", 0) != 0 || !e.is_directory()) continue;
    if (!fs::exists(e.path() / manifest_name) && !fs::is_empty(e.path()))
      return e.path().string() + ": not an output of ressort sweep --shard; remove it first";
    fs::remove_all(e.path(), ec);
    if (ec) return fmt::format("cannot remove {}: {}", e.path().string(), ec.message());
  }
  return {};
}

std::string sbatch_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += "#SBATCH " + l + "\n";
  return text;
}

std::string shards_script(const SubmitOptions& options, const ShardedSweep& sweep,
                          const fs::path& work, const fs::path& exe) {
  const std::string n = std::to_string(options.shards);
  const std::string threads =
      sweep.threads_given ? std::to_string(sweep.threads) : "\"${SLURM_CPUS_PER_TASK:-1}\"";
  std::string text = "#!/bin/bash\n";
  text += fmt::format(
      "# Written by ressort sweep --submit slurm: task I of this job array runs shard I/{0} of\n"
      "# the sweep into {1}/shard-I.\n"
      "# Run shard I again with: sbatch --array=I {1}/shards.sbatch\n",
      n, work.string());
  text += sbatch_lines({"--job-name=ressort-sweep-" + sweep.scene_name, "--array=1-" + n,
                        "--output=" + (work / "logs" / "shard-%A_%a.out").string()});
  text += sbatch_lines(options.slurm_options);
  text += "set -euo pipefail\n";
  text += "exec " +
          sweep.command(shell_quote(exe.string()), "\"$SLURM_ARRAY_TASK_ID/" + n + "\"", threads) +
          " --out " + shell_quote(work.string()) + "\"/shard-$SLURM_ARRAY_TASK_ID\"\n";
  return text;
}

std::string merge_script(const SubmitOptions& options, const ShardedSweep& sweep,
                         const fs::path& work, const fs::path& exe) {
  const std::string n = std::to_string(options.shards);
  std::string text = "#!/bin/bash\n";
  text += fmt::format(
      "# Written by ressort sweep --submit slurm: joins the {} shards in {} into {}.\n"
      "# --kill-on-invalid-dep: a shard that fails cancels this job instead of leaving it "
      "pending.\n",
      n, work.string(), sweep.out.string());
  text += sbatch_lines({"--job-name=ressort-merge-" + sweep.scene_name,
                        "--output=" + (work / "logs" / "merge-%j.out").string(),
                        "--kill-on-invalid-dep=yes"});
  text += sbatch_lines(options.slurm_options);
  text += "set -uo pipefail\n";
  text += "work=" + shell_quote(work.string()) + "\n";
  // ressort sweep --merge would name the first shard it cannot read; this names every missing
  // one and how to run it again.
  text += "missing=0\n";
  text += "for i in $(seq 1 " + n + "); do\n";
  text += "  if [ ! -f \"$work/shard-$i/work_precision.csv\" ]; then\n";
  text += "    echo \"ressort: error: shard $i/" + n +
          " is missing: $work/shard-$i has no work_precision.csv; rerun it with: sbatch "
          "--array=$i $work/shards.sbatch\" >&2\n";
  text += "    missing=1\n";
  text += "  fi\n";
  text += "done\n";
  text += "if [ \"$missing\" -ne 0 ]; then exit 2; fi\n";
  std::string dirs;
  for (int i = 1; i <= options.shards; ++i) dirs += fmt::format(" \"$work/shard-{}\"", i);
  text += "exec " + shell_quote(exe.string()) + " sweep --merge" + dirs + " --out " +
          shell_quote(sweep.out.string()) + "\n";
  return text;
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void add_submit_options(CLI::App& cmd, SubmitOptions& options) {
  cmd.add_option("--submit", options.scheduler,
                 "Submit the sweep to a batch system instead of running it: slurm (a job array "
                 "of --shards N shards and a merge job; needs --out)")
      ->type_name("SCHEDULER");
  cmd.add_option("--shards", options.shards, "With --submit: the number of shards (array tasks)")
      ->type_name("N")
      ->check(CLI::Range(1, 100000));
  cmd.add_option("--slurm-option", options.slurm_options,
                 "With --submit slurm: an '#SBATCH OPT' line in both scripts, e.g. "
                 "--slurm-option=--partition=debug --slurm-option=--time=01:00:00")
      ->type_name("OPT")
      ->allow_extra_args(false);
}

std::string check_submit_options(const SubmitOptions& options, bool has_out, bool has_shard,
                                 bool has_merge) {
  if (!options.requested()) {
    if (options.shards > 0) return "--shards N needs --submit slurm (one shard here: --shard I/N)";
    if (!options.slurm_options.empty()) return "--slurm-option needs --submit slurm";
    return {};
  }
  if (options.scheduler != "slurm")
    return "--submit " + options.scheduler + ": the only batch system supported is slurm";
  if (has_merge) return "--submit runs a sweep, not --merge (the merge is one of its jobs)";
  if (has_shard) return "--submit slurm gives each array task its --shard; use --shards N";
  if (options.shards < 1) return "--submit slurm needs --shards N (the job array's size)";
  if (!has_out) return "--submit slurm needs --out DIR (where the merge job writes the sweep)";
  for (const std::string& o : options.slurm_options) {
    const std::string name = o.substr(0, o.find_first_of("= "));
    if (o.empty() || o[0] != '-' || o.find('\n') != std::string::npos)
      return "--slurm-option " + o + ": expected an sbatch option, e.g. --partition=debug";
    if (name == "--array" || name == "--dependency" || name.rfind("-a", 0) == 0 ||
        name.rfind("-d", 0) == 0)
      return "--slurm-option " + o + ": ressort sets the job array and the dependency itself";
  }
  if (!find_on_path("sbatch")) return "--submit slurm: sbatch is not on PATH (Slurm's client)";
  return {};
}

fs::path slurm_work_dir(const fs::path& out) {
  fs::path dir = fs::absolute(out).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "DIR/" normalizes to "DIR/"
  return dir.string() + ".slurm";
}

int submit_sweep(const SubmitOptions& options, const ShardedSweep& sweep) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return error(exit_io_error, "cannot find the ressort executable: " + ec.message());
  if (static_cast<std::size_t>(options.shards) > sweep.runs)
    return error(exit_bad_input, fmt::format("--shards {}: the sweep has only {} runs",
                                             options.shards, sweep.runs));
  const fs::path work = slurm_work_dir(sweep.out);
  // The #SBATCH --output lines are written unquoted.
  if (work.string().find_first_of(" \t'\"") != std::string::npos)
    return error(exit_bad_input, "--out " + sweep.out.string() +
                                     ": the Slurm scripts do not support blanks or quotes in it");
  const bool new_work_dir = !fs::exists(work, ec);
  if (const std::string why = prepare_work_dir(work); !why.empty())
    return error(exit_bad_input, why);
  const fs::path shards = work / "shards.sbatch", merge = work / "merge.sbatch";
  try {
    write_script(shards, shards_script(options, sweep, work, exe));
    write_script(merge, merge_script(options, sweep, work, exe));
  } catch (const std::exception& e) {
    return error(exit_io_error, e.what());
  }
  const std::optional<std::string> array = sbatch({}, shards);
  if (!array) {
    // Refused (a bad --slurm-option, no controller): nothing submitted, nothing left.
    if (new_work_dir) {
      fs::remove_all(work, ec);
    } else {
      fs::remove(shards, ec);
      fs::remove(merge, ec);
    }
    return exit_bad_input;
  }
  const std::optional<std::string> merger = sbatch({"--dependency=afterok:" + *array}, merge);
  if (!merger) {
    // Without its merge the array would only use the cluster: take it back.
    run({"scancel", *array});
    std::cerr << "ressort: cancelled the job array " << *array << '\n';
    return exit_bad_input;
  }
  const std::string w = work.string();
  fmt::print(
      "ressort sweep --submit slurm: {0} shards of {1}\n"
      "array job {2} (shards 1-{0} into {3}/shard-I)\n"
      "merge job {4} (after every shard succeeds, into {5})\n"
      "follow them:   squeue -j {2},{4}\n"
      "               sacct -j {2},{4} --format=JobID,JobName,State,Elapsed,ExitCode\n"
      "scripts, logs: {3}/shards.sbatch, {3}/merge.sbatch, {3}/logs/\n"
      "a shard I that failed or was cancelled cancels the merge; run it again with:\n"
      "  sbatch --array=I {3}/shards.sbatch\n"
      "then merge with: sbatch --dependency=afterok:<its job id> {3}/merge.sbatch"
      "  (or bash {3}/merge.sbatch)\n",
      options.shards, sweep.scene_name, *array, w, *merger, sweep.out.string());
  return exit_ok;
}

}  // namespace ressort::cli
