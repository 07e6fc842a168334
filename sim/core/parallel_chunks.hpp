#pragma once

// The one place riser's loops meet threads: a loop over [0, n) split into fixed chunks that a
// team of OpenMP threads shares. Only loops whose iterations are independent (each writes its
// own elements, reads nothing another writes) go through here, so that the results are bit for
// bit the same for any thread count, one included; reductions and scatters into shared fields
// stay serial (docs/scaling-out.md says what making them parallel would take). Builds without
// OpenMP (the ThreadSanitizer one: libgomp is not instrumented) run every loop on the calling
// thread.

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace riser {

// Below this many iterations a loop stays on one thread: starting the team costs more.
inline constexpr std::size_t kSmallestParallelLoop = 512;

// body(begin, end) over consecutive chunks covering [0, n); body must not throw.
template <typename Body>
void parallel_chunks(std::size_t n, int threads, const Body& body) {
#if defined(_OPENMP)
  if (threads > 1 && n >= kSmallestParallelLoop) {
    const auto teams = static_cast<std::int64_t>(threads);
    const std::size_t chunk =
        (n + static_cast<std::size_t>(teams) - 1) / static_cast<std::size_t>(teams);
#pragma omp parallel for num_threads(threads) schedule(static, 1)
    for (std::int64_t t = 0; t < teams; ++t) {
      const std::size_t begin = static_cast<std::size_t>(t) * chunk;
      const std::size_t end = std::min(n, begin + chunk);
      if (begin < end) body(begin, end);
    }
    return;
  }
#endif
  static_cast<void>(threads);
  body(std::size_t{0}, n);
}

// Runs first() and second() at once when threads > 1; neither may throw.
template <typename First, typename Second>
void parallel_pair(int threads, const First& first, const Second& second) {
#if defined(_OPENMP)
  if (threads > 1) {
#pragma omp parallel for num_threads(2) schedule(static, 1)
    for (int k = 0; k < 2; ++k) {
      if (k == 0) {
        first();
      } else {
        second();
      }
    }
    return;
  }
#endif
  static_cast<void>(threads);
  first();
  second();
}

}  // namespace riser
