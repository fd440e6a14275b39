#pragma once
/// \file
/// The outputs of `ressort compare` and `ressort sweep`, written by ressort::compare, made an
/// output set (output_set.hpp): written into a staging directory, then put in place together.

#include <filesystem>
#include <string>

#include "ressort/compare/report.hpp"
#include "ressort/compare/sweep_report.hpp"

namespace ressort::cli {

/// compare::write_report() into the staging directory of an OutputSet for `dir`, committed
/// with `status` in its manifest ("complete", or "interrupted …"); the returned paths and
/// warnings name `dir`. Throws std::runtime_error (or
/// std::filesystem::filesystem_error) naming the file and, where the system gave one, the
/// cause (e.g. "No space left on device"); `dir` then holds the previous set unchanged.
compare::ReportFiles write_report_set(const compare::Comparison& comparison,
                                      const std::filesystem::path& dir,
                                      const std::string& status = "complete");

/// compare::write_sweep() the same way (a sweep, a shard or a merge: `command` names it in the
/// manifest).
compare::SweepFiles write_sweep_set(const compare::Sweep& sweep,
                                    const compare::SweepProvenance& provenance,
                                    const std::filesystem::path& dir, const char* command,
                                    const std::string& status = "complete");

}  // namespace ressort::cli
