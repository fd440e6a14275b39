#pragma once
/// \file
/// Where the gnuplot scripts of tools/plots are, for the commands that draw plots.

#include <filesystem>

namespace ressort::cli {

/// $RESSORT_PLOTS_DIR if set and non-empty (an installed or relocated tree), else the source
/// tree's tools/plots, fixed at build time.
std::filesystem::path plots_dir();

}  // namespace ressort::cli
