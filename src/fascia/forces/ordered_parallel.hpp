#pragma once
/// @file
/// Work items evaluated on OpenMP threads, their results consumed in item order on the calling
/// thread: the sums a caller forms from them (a gradient, an assembled Hessian) are the same
/// whatever the number of threads. Items go in chunks whose results together hold about
/// kOrderedChunkDoubles doubles, so that the results of a large model are never all held.

#include <exception>
#include <vector>

namespace fascia {

inline constexpr long kOrderedChunkDoubles = 1L << 16;  // 512 KiB
/// Work of a body (its integration points, or its elements' nodes) below which its items are
/// evaluated on the calling thread: a parallel region costs more than it saves on a small body,
/// and far more when other processes compete for the cores (measured: the viewer's 128-point
/// organ under a loaded ctest).
inline constexpr int kParallelWork = 2048;

/// For i in [0, count): evaluate(i, results[k]) on threads, then consume(i, results[k]) in order.
/// `doubles(i)` estimates the size of item i's result; `parallel` false keeps every evaluation on
/// the calling thread. An exception thrown by an evaluation is rethrown here (none may leave an
/// OpenMP region). `results` keeps its storage between calls.
template <class Result, class Doubles, class Evaluate, class Consume>
void evaluate_in_order(int count, bool parallel, std::vector<Result>& results, Doubles&& doubles, Evaluate&& evaluate,
                       Consume&& consume) {
  for (int first = 0; first < count;) {
    int last = first;
    for (long held = 0; last < count && (last == first || held < kOrderedChunkDoubles); ++last) held += doubles(last);
    const int n = last - first;
    if (static_cast<int>(results.size()) < n) results.resize(n);
    std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 4) if (parallel)
    for (int k = 0; k < n; ++k) {
      try {
        evaluate(first + k, results[k]);
      } catch (...) {
#pragma omp critical(fascia_ordered_failure)
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
    for (int k = 0; k < n; ++k) consume(first + k, results[k]);
    first = last;
  }
}

}  // namespace fascia
