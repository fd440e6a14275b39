#pragma once
/// \file
/// `ressort sweep SCENE ... --submit slurm --shards N`: the sweep as a Slurm job array of N
/// shards and a merge job that depends on it (README.md, "ressort sweep").

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ressort::cli {

/// The options of `ressort sweep` that submit it to a batch system instead of running it.
struct SubmitOptions {
  std::string scheduler;                   ///< --submit: only "slurm"; empty: run the sweep here
  int shards = 0;                          ///< --shards N: the job array's size
  std::vector<std::string> slurm_options;  ///< --slurm-option OPT: "#SBATCH OPT" in both scripts
  bool requested() const { return !scheduler.empty(); }
};

/// Adds --submit, --shards and --slurm-option to the sweep subcommand `cmd`.
void add_submit_options(CLI::App& cmd, SubmitOptions& options);

/// Empty when `options` can be used with the rest of the sweep's command line, else the one-line
/// reason (bad input): --submit other than slurm, no --shards or --out with it, --shard or --merge
/// with it, --shards or --slurm-option without it, an option the scripts set themselves, or
/// no sbatch on PATH.
std::string check_submit_options(const SubmitOptions& options, bool has_out, bool has_shard,
                                 bool has_merge);

/// `text` quoted for sh: 'text', with embedded quotes escaped.
std::string shell_quote(const std::string& text);

/// What a submission needs from the sweep, once its options have been checked.
struct ShardedSweep {
  std::string scene_name;     ///< for the job names
  std::filesystem::path out;  ///< --out: where the merge writes the whole sweep
  /// The command line of one shard, run by `program` (quoted for sh), its arguments quoted for
  /// sh, `shard` and `threads` put in as given (shell expressions), without --out.
  std::function<std::string(const std::string& program, const std::string& shard,
                            const std::string& threads)>
      command;
  bool threads_given = false;  ///< --threads T > 0 given: the shards use it as well
  int threads = 0;             ///< that T
  std::size_t runs = 0;        ///< the sweep's runs: --shards may not exceed them
};

/// The directory of a submission's scripts, logs and shard outputs: `<out>.slurm`, beside the
/// output directory (which the merge replaces as a whole, so it can hold none of them).
std::filesystem::path slurm_work_dir(const std::filesystem::path& out);

/// Writes the scripts, submits the array and the merge job with sbatch, prints their ids and
/// how to follow them. Returns 0 when both are submitted, 2 when sbatch refuses them or the
/// work directory cannot be used (one line on stderr), 1 when a script cannot be written.
int submit_sweep(const SubmitOptions& options, const ShardedSweep& sweep);

}  // namespace ressort::cli
