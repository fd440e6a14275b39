#pragma once
/// \file
/// The particle passes of a large body split across threads (engine/README.md §16), in chunks
/// of a fixed size whatever the thread count: an elementwise pass gives the same bits on every
/// count, and a sum over particles is a sum of chunk sums in chunk order on every count.

#include <Eigen/Core>
#include <algorithm>
#include <functional>

namespace ressort::parallel {

/// Particles per chunk: a 3×N chunk of 4,096 columns is 96 KiB, a few hundred µs of a pass.
inline constexpr Eigen::Index kChunk = 4096;

/// Chunks of n particles.
inline Eigen::Index chunks(Eigen::Index n) { return (n + kChunk - 1) / kChunk; }

/// f(c, begin, end) for every chunk c = [begin, end) of n particles, on up to `threads` threads
/// (OpenMP, static schedule, in parallel.cpp; 1: in order on this thread). f may write only its
/// chunk's columns.
void for_chunks(Eigen::Index n, int threads,
                const std::function<void(Eigen::Index, Eigen::Index, Eigen::Index)>& f);

/// f(begin, count) over the columns [0, n): in one call on one thread, else per chunk. For
/// elementwise passes only (each column's result its own, so either way gives the same bits).
template <class F>
void for_columns(Eigen::Index n, int threads, F&& f) {
  if (threads <= 1 || n <= kChunk) {
    f(Eigen::Index{0}, n);
    return;
  }
  for_chunks(n, threads,
             [&](Eigen::Index, Eigen::Index begin, Eigen::Index end) { f(begin, end - begin); });
}

}  // namespace ressort::parallel
