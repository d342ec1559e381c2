/// @file
/// sim/heap_policy.hpp: after keep_freed_heap_memory(), large temporaries that are allocated,
/// written and freed again and again (as CHOLMOD's at every factorisation) reuse their pages:
/// they fault them in once, not at every round.

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdlib>
#include <cstring>

#include "fascia/sim/heap_policy.hpp"

namespace fascia {
namespace {

long minor_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

TEST(HeapPolicy, RepeatedLargeTemporariesFaultTheirPagesInOnce) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "the policy acts on glibc's allocator only";
#endif
  keep_freed_heap_memory();
  // Three temporaries of different sizes a "factorisation", 30 MiB together. With glibc's
  // default (moving) thresholds the freed heap top is trimmed every time: measured 153,000 page
  // faults in 20 rounds, 20 times the 7,680 pages.
  constexpr std::size_t kBytes[3] = {6u << 20, 10u << 20, 14u << 20};
  constexpr long kPages = static_cast<long>((30u << 20) / 4096);
  constexpr int kRounds = 20;
  const long before = minor_page_faults();
  for (int k = 0; k < kRounds; ++k) {
    void* blocks[3];
    for (int i = 0; i < 3; ++i) {
      blocks[i] = std::malloc(kBytes[i]);
      ASSERT_NE(blocks[i], nullptr);
      std::memset(blocks[i], k, kBytes[i]);
    }
    for (void* b : blocks) std::free(b);
  }
  const long faults = minor_page_faults() - before;
  EXPECT_LT(faults, 2 * kPages) << faults << " page faults in " << kRounds << " rounds of " << kPages << " pages";
}

}  // namespace
}  // namespace fascia
