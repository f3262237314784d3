// Keeps several SolverRunners at the same simulated time (bedlab --compare-live): the runs meet
// at every multiple of `interval_s` of simulated time. A runner that has crossed a meeting point
// waits there (still running) until every other member has crossed it too; a paused member
// holds the others at its own meeting point (so runners paused one after the other stop at the
// same one); a member that stopped on an error, or has been destroyed, holds no one. A locked
// runner publishes its frame at each meeting point, so two beds can be shown at equal times.
// Thread-safe.
#pragma once
#include <mutex>
#include <vector>

namespace bedlab::runner {

class LockStep {
 public:
  enum class State { Running, Paused, Released };

  explicit LockStep(double interval_s);
  double interval_s() const { return interval_s_; }
  // Index of the last meeting point at or before t_s (0 at t = 0).
  long long meeting(double t_s) const;

  int join();  // a new member, paused at t = 0; returns its index
  void report(int who, double t_s, State state);
  // Whether `who`, at t_s, may take a step: no other running member is behind its meeting
  // interval, and no paused member is at or behind it.
  bool may_step(int who, double t_s) const;

 private:
  struct Member {
    double t_s = 0;
    State state = State::Paused;
  };
  double interval_s_;
  mutable std::mutex mu_;
  std::vector<Member> members_;
};

}  // namespace bedlab::runner
