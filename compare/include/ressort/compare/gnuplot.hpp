#pragma once
/// \file
/// Plots are made by gnuplot (Debian's gnuplot-nox) running the scripts of tools/plots/.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ressort::compare {

/// True if a `gnuplot` command is on the PATH.
bool have_gnuplot();

/// Runs `script` with gnuplot after setting the given string and integer variables, from a
/// driver file written (and removed) in `dir`. Returns "" on success, else one line naming the
/// script, gnuplot's exit status and the last line it printed.
std::string run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& script,
                        const std::vector<std::pair<std::string, std::string>>& strings,
                        const std::vector<std::pair<std::string, int>>& ints = {});

}  // namespace ressort::compare
