#pragma once
/// \file
/// How much memory an input may make the process allocate: a mesh, a lattice or a scene that
/// would need more is refused before allocation, with the amount (issue 17).

#include <cstddef>
#include <string>
#include <string_view>

namespace ressort::meshes {

/// The limit, bytes: the environment variable RESSORT_MEMORY_LIMIT (bytes, or with a suffix
/// K, M, G or T, powers of 1024: "512M", "4G") when set, else half of the physical memory.
/// An unreadable value is ignored (the default applies).
std::size_t memory_limit();

/// "" if `bytes` fits the limit, else "would need about <N> MiB for <what>, more than the
/// memory limit of <L> MiB" for a message.
std::string memory_problem(double bytes, std::string_view what);

/// The fix that goes with memory_problem's message.
inline constexpr std::string_view memory_fix =
    "make the input smaller, or raise the limit with RESSORT_MEMORY_LIMIT, e.g. 8G";

}  // namespace ressort::meshes
