// The fused DEM step's barrier (model/spin_barrier.h): no thread passes a round before every
// thread has arrived at it, whole or in two halves with work between, on as many threads as
// cores and on more, and through its sleep when one thread is late for longer
// than it spins.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "model/spin_barrier.h"

using bedlab::loops::SpinBarrier;

namespace {
// `rounds` rounds on `threads` threads: each thread counts its arrival, then (after the wait)
// reads every thread's count. Returns the number of reads that saw a thread behind the round.
// `split`: arrive(), some work of its own, then wait_for(); `late_us`: thread 1 sleeps this long
// before arriving at round 3 (the others wait out their spins, then sleep).
long behind_reads(int threads, int rounds, bool split, int late_us) {
  SpinBarrier bar;
  bar.reset(threads);
  std::vector<std::atomic<int>> arrived(threads);
  for (auto& a : arrived) a.store(0);
  std::atomic<long> behind{0};
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    volatile double work = 0;
    for (int r = 0; r < rounds; ++r) {
      if (r == 3 && t == 1 && late_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(late_us));
      arrived[t].store(r + 1, std::memory_order_relaxed);
      if (split) {
        const unsigned round = bar.arrive();
        for (int k = 0; k < 50 * (t + 1); ++k) work = work + k;  // unequal work between the halves
        bar.wait_for(round);
      } else {
        bar.wait();
      }
      for (int u = 0; u < threads; ++u)
        if (arrived[u].load(std::memory_order_relaxed) < r + 1) behind.fetch_add(1);
      bar.wait();  // (no thread counts the next round before all have read this one)
    }
  }
  return behind.load();
}
}  // namespace

TEST(SpinBarrier, NoThreadPassesARoundBeforeAllArrive) {
  for (const bool split : {false, true}) {
    EXPECT_EQ(behind_reads(2, 20000, split, 0), 0) << "split " << split;
    EXPECT_EQ(behind_reads(2 * omp_get_num_procs(), 2000, split, 0), 0) << "oversubscribed, split " << split;
  }
}

// A thread 20 ms late: far beyond the spins (about 0.1 ms), so the others sleep and
// must be woken by its arrival (a lost wake-up would hang the test until its timeout).
TEST(SpinBarrier, SleepersAreWokenByALateThread) {
  for (const bool split : {false, true}) EXPECT_EQ(behind_reads(3, 8, split, 20000), 0) << "split " << split;
}
