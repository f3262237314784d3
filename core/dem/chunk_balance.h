// Feedback balancing of the DEM threads' row chunks (ContactEffect's fused step).
//
// The list build splits the rows by a cost model (NeighborList::build); the host's cores do not
// run at one speed, and the step waits for the slowest. Each thread's busy time per step (its
// pair kernel and per-particle passes) is summed over kSteps steps; thread t's speed is then its
// chunk's modelled cost over its busy time, and the boundaries move halfway toward the split
// that would give each thread cost in proportion to its speed. The shares learnt are kept across
// list builds. The contact sums do not depend on the chunks (contact_effect.h), so moving them
// changes no result bits.
#pragma once
#include <vector>

namespace bedlab::dem {

class ChunkBalance {
 public:
  static constexpr int kSteps = 128;  // steps summed per update
  void reset(int threads);
  int threads() const { return static_cast<int>(share_.size()); }
  // Thread t's busy seconds of this step (inside the parallel region; one padded slot per thread).
  void add(int t, double busy_s) { busy_[static_cast<std::size_t>(t) * kPad] += busy_s; }
  // After a step: true (and `chunk` moved) when an update is due and a boundary moves by at
  // least kMinMove rows. cost_prefix: NeighborList::cost_prefix.
  bool end_step(const std::vector<double>& cost_prefix, std::vector<int>& chunk) {
    return end_steps(1, cost_prefix, chunk);
  }
  // The same after `steps` steps (each thread's busy time added for each); steps_left() steps
  // at most, so that an update falls where it is due.
  bool end_steps(int steps, const std::vector<double>& cost_prefix, std::vector<int>& chunk);
  int steps_left() const { return kSteps - steps_; }
  // A new list (equal-cost chunks): the boundaries for the learnt shares; false when they stay.
  bool apply(const std::vector<double>& cost_prefix, std::vector<int>& chunk) const;
  // The boundaries that give each thread its learnt share of the cost (equal after reset()).
  std::vector<int> split(const std::vector<double>& cost_prefix) const;

 private:
  static constexpr int kPad = 8;             // doubles per cache line
  static constexpr int kMinMove = 4;         // rows a boundary moves at least
  static constexpr double kMinShare = 0.25;  // of an equal share, at least, per thread
  std::vector<double> busy_;
  std::vector<double> share_;  // each thread's fraction of the modelled cost
  int steps_ = 0;
};

}  // namespace bedlab::dem
