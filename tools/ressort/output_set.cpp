#include "output_set.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "partial_file.hpp"

namespace ressort::cli {

namespace fs = std::filesystem;

namespace {

/// `path` absolute and normalized, without a trailing separator.
fs::path normal(const fs::path& path) {
  fs::path p = fs::absolute(path).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

/// The prefix of the staging directories of runs into `target`: ".<name>.ressort-".
std::string staging_prefix(const fs::path& target) {
  return fmt::format(".{}.ressort-", target.filename().string());  // (g++ 12: -Wrestrict on +)
}

/// Removes the staging directories of runs into `target` whose process is gone (killed before
/// its commit, or between the two renames of the fallback): "<prefix><pid>-…".
void remove_stale_staging(const fs::path& target) {
  const std::string prefix = staging_prefix(target);
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;
    const std::string digits = rest.substr(0, dash);
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const long pid = std::strtol(digits.c_str(), nullptr, 10);
    // Alive (or not ours to ask): another run into the same directory may be writing it.
    if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

std::string new_run_id() {
  std::random_device random;
  const std::uint64_t id = (std::uint64_t{random()} << 32) ^ random();
  return fmt::format("{:016x}", id);
}

[[noreturn]] void fail(const std::string& what, int error) {
  throw std::runtime_error(what + ": " + std::strerror(error));
}

}  // namespace

std::string replaceable_output_dir(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return "";
  if (!fs::is_directory(status)) return "exists and is not a directory";
  // Replacing the working directory (or a directory holding it) would pull it from under the
  // process and the shell.
  const fs::path here = fs::weakly_canonical(fs::current_path(ec), ec);
  const fs::path real = fs::weakly_canonical(dir, ec);
  const auto [end, _] = std::mismatch(real.begin(), real.end(), here.begin(), here.end());
  if (!real.empty() && end == real.end())
    return "is the working directory or holds it: give the outputs a directory of their own";
  if (fs::exists(dir / manifest_name, ec)) return "";  // an earlier output set
  // A set written before manifests existed: regular files of the kinds ressort writes only.
  static constexpr std::array<const char*, 11> kinds = {
      ".csv", ".png", ".svg", ".md", ".json", ".obj", ".ply", ".glb", ".partial", ".dat", ".gp"};
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string ext = entry.path().extension().string();
    const bool known = std::find(kinds.begin(), kinds.end(), ext) != kinds.end();
    if (!entry.is_symlink(ec) && entry.is_regular_file(ec) && known) continue;
    return fmt::format(
        "holds {}, which is not a ressort output (a run replaces the whole directory with its "
        "outputs): remove it, or choose a new or empty directory",
        entry.path().filename().string());
  }
  return "";
}

namespace {

/// What a run into `dir` replaces: a symbolic link to a directory names the directory to
/// replace (the link stays).
fs::path replaced_target(const fs::path& dir) {
  std::error_code ec;
  return fs::is_symlink(dir, ec) && fs::is_directory(dir, ec) ? fs::canonical(dir) : normal(dir);
}

/// This process's staging directory of a run into `target` with id `tag`.
fs::path staging_path(const fs::path& target, const std::string& tag) {
  return target.parent_path() / fmt::format("{}{}-{}", staging_prefix(target), ::getpid(), tag);
}

}  // namespace

fs::path create_staging_directory(const fs::path& dir, const std::string& tag) {
  const fs::path path = staging_path(replaced_target(dir), tag);
  fs::create_directory(path);
  return path;
}

OutputSet::OutputSet(fs::path dir, std::string command, std::string run_id, const fs::path& adopt)
    : dir_(std::move(dir)),
      command_(std::move(command)),
      run_id_(run_id.empty() ? new_run_id() : std::move(run_id)) {
  if (const std::string why = replaceable_output_dir(dir_); !why.empty())
    throw std::runtime_error(dir_.string() + ": " + why);
  target_ = replaced_target(dir_);
  fs::create_directories(target_.parent_path());
  staging_ = staging_path(target_, run_id_);
  if (!adopt.empty()) {
    // Under this process's name: alive, it is nobody's to remove.
    if (::rename(adopt.c_str(), staging_.c_str()) != 0)
      fail("cannot take over " + adopt.string(), errno);
    remove_stale_staging(target_);
    return;
  }
  remove_stale_staging(target_);
  fs::create_directory(staging_);
}

std::vector<fs::path> staging_directories(const fs::path& dir) {
  std::error_code ec;
  const fs::path target = replaced_target(dir);
  const std::string prefix = staging_prefix(target);
  std::vector<fs::path> found;
  for (const fs::directory_entry& entry : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && entry.is_directory(ec)) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

bool path_within(const fs::path& path, const fs::path& dir) {
  const fs::path p = normal(path), d = normal(dir);
  return std::mismatch(d.begin(), d.end(), p.begin(), p.end()).first == d.end();
}

fs::path path_inside(const fs::path& path, const fs::path& dir) {
  return normal(path).lexically_relative(normal(dir));
}

fs::path OutputSet::staged(const fs::path& path) const {
  if (!path_within(path, dir_)) return {};
  const fs::path relative = path_inside(path, dir_);
  return relative == "." ? staging_ : staging_ / relative;
}

fs::path OutputSet::final_path(const fs::path& path) const {
  const fs::path relative = path.lexically_relative(staging_);
  if (relative.empty() || *relative.begin() == "..") return path;
  return relative == "." ? dir_ : dir_ / relative;
}

std::string OutputSet::final_text(std::string text) const {
  const std::string from = staging_.string(), to = dir_.string();
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

void OutputSet::commit(const std::string& status) {
  // 1. The manifest: what this set is, and every file in it with its size.
  std::vector<std::pair<std::string, std::uintmax_t>> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(staging_)) {
    if (e.is_regular_file() && e.path().filename() != manifest_name)
      files.emplace_back(e.path().lexically_relative(staging_).generic_string(), e.file_size());
  }
  std::sort(files.begin(), files.end());
  PartialFile manifest(staging_ / manifest_name, dir_ / manifest_name);
  manifest.write(fmt::format("ressort output set\nrun {}\ncommand {}\nstatus {}\n", run_id_,
                             command_, status));
  for (const auto& [name, size] : files) manifest.write(fmt::format("file {} {}\n", size, name));
  manifest.commit();

  // 2. In place: one atomic exchange with the previous set, or a rename where there is none.
  const std::string shown = dir_.string();
  std::error_code ec;
  const fs::file_status previous = fs::symlink_status(target_, ec);
  if (fs::exists(previous) && !fs::is_directory(previous))
    throw std::runtime_error(shown + ": became something other than a directory during the run");
  if (!fs::exists(previous)) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot create " + shown, errno);
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) !=
             0) {
    if (errno != EINVAL && errno != ENOSYS) fail("cannot replace " + shown, errno);
    // No RENAME_EXCHANGE on this file system: the previous set aside, then this one in place.
    const fs::path aside = staging_.string() + "-old";
    if (::rename(target_.c_str(), aside.c_str()) != 0) fail("cannot replace " + shown, errno);
    if (::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int error = errno;
      [[maybe_unused]] const int back = ::rename(aside.c_str(), target_.c_str());
      fail("cannot replace " + shown, error);
    }
    committed_ = true;
    fs::remove_all(aside, ec);
    return;
  }
  committed_ = true;
  // After an exchange the staging name holds the previous set (after a rename, nothing).
  fs::remove_all(staging_, ec);
}

}  // namespace ressort::cli
