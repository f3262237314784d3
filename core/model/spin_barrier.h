// A barrier for the threads of one OpenMP parallel region that spins on a shared generation
// count. libgomp's barrier makes a futex system call on every round, slow on a virtualised host,
// and the DEM step meets two barriers (its gain: docs/performance.md, the DEM levers). A thread
// that has spun kSpins rounds sleeps on the count (std::atomic::wait), so that an oversubscribed
// run (more threads than cores) does not burn the core the thread it waits for needs. Every
// thread of the region must pass every round (wait(), or arrive() then wait_for()); reset()
// only outside the region.
#pragma once
#include <atomic>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace bedlab::loops {

class SpinBarrier {
 public:
  static constexpr int kSpins = 4000;  // pause rounds before sleeping (tens of us)
  void reset(int threads) {
    threads_ = threads;
    arrived_.store(0, std::memory_order_relaxed);
  }
  void wait() { wait_for(arrive()); }
  // The barrier in two halves, with work between them that needs no other thread (a fuzzy
  // barrier): arrive() counts this thread in and returns the round's ticket; wait_for(ticket)
  // returns once every thread has arrived at that round.
  unsigned arrive() {
    const unsigned g = gen_.load(std::memory_order_acquire);
    if (threads_ > 1 && arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {  // the last: release all
      arrived_.store(0, std::memory_order_relaxed);
      gen_.store(g + 1, std::memory_order_seq_cst);
      if (sleepers_.load(std::memory_order_seq_cst) > 0) gen_.notify_all();
    }
    return g;
  }
  void wait_for(unsigned g) {
    if (threads_ <= 1) return;
    for (int i = 0; i < kSpins; ++i) {
      if (gen_.load(std::memory_order_acquire) != g) return;
      pause();
    }
    sleepers_.fetch_add(1, std::memory_order_seq_cst);
    while (gen_.load(std::memory_order_seq_cst) == g) gen_.wait(g, std::memory_order_acquire);
    sleepers_.fetch_sub(1, std::memory_order_relaxed);
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> gen_{0};
  alignas(64) std::atomic<int> sleepers_{0};
  int threads_ = 1;
};

}  // namespace bedlab::loops
