#include "study_outputs.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "output_set.hpp"
#include "plots_dir.hpp"

namespace ressort::cli {

namespace fs = std::filesystem;

namespace {

/// Rethrows the exception in flight with `set`'s staging directory named as its output
/// directory. ressort::compare's messages say "cannot write FILE" without the cause: the cause
/// is `error`, errno of the failed write, still set when its exception arrives.
[[noreturn]] void rethrow_with_cause(const OutputSet& set, int error) {
  try {
    throw;
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error(set.final_text(e.what()));  // the cause is in its message
  } catch (const std::exception& e) {
    std::string message = set.final_text(e.what());
    if (error != 0 && message.find(std::strerror(error)) == std::string::npos)
      message += std::string(": ") + std::strerror(error);
    throw std::runtime_error(message);
  }
}

}  // namespace

compare::ReportFiles write_report_set(const compare::Comparison& comparison, const fs::path& dir,
                                      const std::string& status) {
  OutputSet set(dir, "compare");
  compare::ReportFiles files;
  try {
    errno = 0;
    files = compare::write_report(comparison, set.staging(), plots_dir());
    set.commit(status);
  } catch (...) {
    rethrow_with_cause(set, errno);
  }
  for (fs::path* p :
       {&files.frames, &files.summary, &files.tracked, &files.report, &files.contacts})
    *p = set.final_path(*p);
  for (fs::path& p : files.plots) p = set.final_path(p);
  for (std::string& w : files.warnings) w = set.final_text(w);
  return files;
}

compare::SweepFiles write_sweep_set(const compare::Sweep& sweep,
                                    const compare::SweepProvenance& provenance, const fs::path& dir,
                                    const char* command, const std::string& status) {
  OutputSet set(dir, command);
  compare::SweepFiles files;
  try {
    errno = 0;
    files = compare::write_sweep(sweep, provenance, set.staging(), plots_dir());
    set.commit(status);
  } catch (...) {
    rethrow_with_cause(set, errno);
  }
  for (fs::path* p : {&files.csv, &files.orders, &files.run_info}) *p = set.final_path(*p);
  for (fs::path& p : files.plots) p = set.final_path(p);
  for (std::string& w : files.warnings) w = set.final_text(w);
  return files;
}

}  // namespace ressort::cli
