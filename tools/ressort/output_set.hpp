#pragma once
/// \file
/// The files of one run, made to appear together under their output directory.

#include <filesystem>
#include <string>
#include <vector>

namespace ressort::cli {

/// The file every output directory holds, listing the run and its files (README.md, "Outputs
/// that survive a kill").
inline constexpr const char* manifest_name = ".ressort-output";

/// The outputs of one run of a command into DIR, written first into a hidden staging directory
/// beside it, `<parent>/.<name>.ressort-<pid>-<run id>` (the same file system, so renames are
/// atomic), and put in place by commit():
///
/// 1. commit() writes DIR's manifest (`.ressort-output`: the run id, the command, whether the
///    run was complete or interrupted, and every file with its size), then
/// 2. exchanges the staging directory with DIR in one renameat2(RENAME_EXCHANGE) — or renames
///    it to DIR when there is no DIR yet — and removes the previous set, now under the staging
///    name.
///
/// So a process killed at any moment (SIGKILL included) leaves under DIR either the previous
/// complete set or the new complete set, never a mix and never a `.partial` file; what it
/// leaves is a hidden staging directory, which the next run into DIR removes (its pid is dead).
/// On a file system without RENAME_EXCHANGE (EINVAL), DIR is renamed aside, the staging
/// directory renamed to DIR, and the old set removed: a kill between those two renames leaves
/// no DIR at all (still no mix). The guarantee is against the process dying, not against a
/// power cut (nothing is fsync'ed here; `run --checkpoint-every` syncs its files at each
/// checkpoint, checkpoint_file.hpp). An OutputSet destroyed without commit() (an error, an
/// exception) removes its staging directory: DIR is untouched.
///
/// DIR is replaced as a whole: a run's outputs are exactly the files of that run. So DIR must
/// be absent, empty, an earlier output set (it has a manifest), or hold nothing but regular
/// files of the kinds ressort writes (a set written before manifests existed); anything else
/// is refused before the run (replaceable_output_dir()).
class OutputSet {
 public:
  /// Prepares the set that will replace `dir`, for `command` (recorded in the manifest):
  /// creates dir's parent if needed, removes staging directories of earlier runs into `dir`
  /// that were killed, and creates this run's staging directory. Throws std::runtime_error
  /// (or std::filesystem::filesystem_error) when `dir` is not replaceable or the staging
  /// directory cannot be created. `run_id`: that of another set of the same run (default: a
  /// new one). `adopt`: the staging directory of a killed run into `dir` to continue (`ressort
  /// resume`, with that run's id): it is renamed to this process's staging name first, so the
  /// removal of killed runs' directories spares it.
  OutputSet(std::filesystem::path dir, std::string command, std::string run_id = {},
            const std::filesystem::path& adopt = {});
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Where the files of the set are written until commit().
  const std::filesystem::path& staging() const { return staging_; }
  /// The output directory, as the user named it.
  const std::filesystem::path& dir() const { return dir_; }
  /// The run id recorded in the manifest: 16 hex digits, new for every run.
  const std::string& run_id() const { return run_id_; }

  /// Where a path inside `dir` is written (`dir` itself: staging()); empty when `path` is not
  /// `dir` or inside it (compared as absolute, normalized paths).
  std::filesystem::path staged(const std::filesystem::path& path) const;
  /// `path` (inside staging()) under its final name in dir().
  std::filesystem::path final_path(const std::filesystem::path& path) const;
  /// `text` with every mention of the staging directory replaced by dir(): for messages and
  /// the printed list of outputs.
  std::string final_text(std::string text) const;

  /// Writes the manifest, with `status` ("complete", or "interrupted ..." for a run stopped by
  /// a signal), and puts the set in place as described above. Throws std::runtime_error with
  /// the cause when that fails; dir() then still holds the previous set (or nothing).
  void commit(const std::string& status = "complete");

 private:
  std::filesystem::path dir_;      ///< as given
  std::filesystem::path target_;   ///< dir_ with its symbolic links resolved: what is replaced
  std::filesystem::path staging_;  ///< the hidden sibling of target_
  std::string command_;
  std::string run_id_;
  bool committed_ = false;
};

/// Creates a new hidden directory beside `dir`, named as this process's staging directory of a
/// run into `dir` with id `tag`, and returns it: an OutputSet may adopt it, and if this process
/// dies first the next run into `dir` removes it as stale.
std::filesystem::path create_staging_directory(const std::filesystem::path& dir,
                                               const std::string& tag);

/// The staging directories of runs into `dir` that exist now (killed or running), in name order.
std::vector<std::filesystem::path> staging_directories(const std::filesystem::path& dir);

/// True when `path` is `dir` or inside it, compared as absolute, normalized paths.
bool path_within(const std::filesystem::path& path, const std::filesystem::path& dir);

/// `path` relative to `dir` (compared as absolute, normalized paths): "." for `dir` itself;
/// call it for a path within `dir` (path_within()).
std::filesystem::path path_inside(const std::filesystem::path& path,
                                  const std::filesystem::path& dir);

/// Empty when `dir` may receive an output set (see OutputSet), else the reason, to follow
/// "DIR: " in a message (e.g. "exists and is not a directory").
std::string replaceable_output_dir(const std::filesystem::path& dir);

}  // namespace ressort::cli
