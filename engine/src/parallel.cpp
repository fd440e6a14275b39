#include "parallel.hpp"

namespace ressort::parallel {

void for_chunks(Eigen::Index n, int threads,
                const std::function<void(Eigen::Index, Eigen::Index, Eigen::Index)>& f) {
  const Eigen::Index count = chunks(n);
  if (threads <= 1 || count <= 1) {
    for (Eigen::Index c = 0; c < count; ++c) f(c, c * kChunk, std::min(n, (c + 1) * kChunk));
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (Eigen::Index c = 0; c < count; ++c) f(c, c * kChunk, std::min(n, (c + 1) * kChunk));
}

}  // namespace ressort::parallel
