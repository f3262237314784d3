// Runs a Stepper in its own std::thread. The solver publishes immutable snapshots
// (shared_ptr<const Published>: a Frame plus the runner's stats, consistent with each other)
// through a LatestValue slot; consumers take the newest at their own rate and never block the
// solver. Commands go the other way through a CommandQueue and are applied at the next step
// boundary, so e.g. a new inlet velocity is in effect for the very next step.
// No Qt, no VTK.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "runner/command_queue.h"
#include "runner/diagnostics_log.h"
#include "runner/latest_value.h"
#include "runner/lock_step.h"
#include "runner/stepper.h"

namespace bedlab::runner {

struct RunnerStats {
  bool running = false;
  long long steps = 0;            // solver step count
  double time_s = 0;              // simulated time
  double dt_s = 0;
  double step_cost_ms = 0;        // wall time per step (moving average)
  double sim_speed = 0;           // simulated seconds per wall second (moving average; 0 paused)
  double inlet_velocity_m_per_s = 0;
  std::uint64_t commands_applied = 0;  // seq of the last applied command
  std::uint64_t generation = 0;        // number of resets so far
  std::string error;                   // last error (NumericalError pauses the run)
};

struct Published {
  std::shared_ptr<const Frame> frame;
  RunnerStats stats;
  // Locked runners (RunnerOptions::lock): the frame published at the meeting point before this
  // one's (null at the first), so a runner one meeting point ahead can be shown beside the other.
  std::shared_ptr<const Frame> previous_meeting;
};

struct RunnerOptions {
  double publish_interval_s = 1.0 / 120;  // while running, at most one snapshot per interval
  double max_sim_speed = 0;               // > 0: sleep to stay below this many sim s per wall s
  bool start_running = false;
  std::size_t history_capacity = 20000;
  // > 0: OpenMP threads for the solver's kernels (set inside the solver thread; a GUI leaves a
  // core for drawing). 0: the OpenMP default.
  int solver_threads = 0;
  // > 0: raise the solver thread's nice value by this much (Linux), so a GUI sharing the cores
  // keeps drawing at its rate and the solver takes the time left over.
  int nice_increment = 0;
  // Not null: step in lock with the other runners sharing it (runner/lock_step.h). While
  // running, frames are then published at the meeting points (not every publish_interval_s),
  // Pause stops the run at its next meeting point, and Step(n) runs on to the next one.
  std::shared_ptr<LockStep> lock;
};

class SolverRunner {
 public:
  // Starts the solver thread, which builds the first stepper; a factory error (InputError for
  // a bad scene) is rethrown here.
  explicit SolverRunner(StepperFactory factory, RunnerOptions options = {});
  ~SolverRunner();  // stops and joins the solver thread
  SolverRunner(const SolverRunner&) = delete;
  SolverRunner& operator=(const SolverRunner&) = delete;

  std::uint64_t post(Command c);  // returns the command's sequence number
  std::uint64_t pause() { return post(Command::pause()); }
  std::uint64_t resume() { return post(Command::resume()); }
  std::uint64_t step(int n = 1) { return post(Command::step(n)); }
  std::uint64_t reset() { return post(Command::reset()); }
  std::uint64_t set_inlet_velocity(double u) { return post(Command::set_inlet_velocity(u)); }
  std::uint64_t set_parameter(const std::string& path, const std::string& value) {
    return post(Command::set_parameter(path, value));
  }

  std::shared_ptr<const Published> latest() const { return slot_.get(); }  // never null
  std::uint64_t serial() const { return slot_.serial(); }
  std::shared_ptr<const Published> wait_newer(std::uint64_t seen, std::chrono::milliseconds t) const {
    return slot_.wait_newer(seen, t);
  }
  // Waits until the snapshot reflects command `seq` (true) or the timeout passes (false).
  bool wait_applied(std::uint64_t seq, std::chrono::milliseconds timeout) const;
  const DiagnosticsLog& history() const { return history_; }
  long long steps_now() const { return steps_now_.load(std::memory_order_relaxed); }

 private:
  void configure_thread();
  void loop();
  void apply(const Command& c);
  void do_step();
  void publish();
  void throttle();
  void report_lock(bool stopping = false);

  StepperFactory factory_;
  RunnerOptions opt_;
  std::unique_ptr<Stepper> stepper_;  // touched by the solver thread only
  CommandQueue queue_;
  LatestValue<Published> slot_;
  DiagnosticsLog history_;
  std::atomic<long long> steps_now_{0};
  // Solver-thread state.
  bool running_ = false, stop_ = false, dirty_ = true;
  bool pause_at_meeting_ = false;  // locked: Pause takes effect at the next meeting point
  bool must_cross_ = false;        // locked Step: cross one meeting point before pausing
  bool failed_ = false;            // stopped on an error in a step (holds no locked runner)
  int lock_id_ = -1;
  int pending_steps_ = 0;
  RunnerStats stats_;
  std::shared_ptr<const Frame> last_frame_, previous_meeting_;  // locked runners
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_publish_{}, speed_wall_{}, throttle_wall_{};
  double speed_sim_ = 0, throttle_sim_ = 0;
  std::thread thread_;  // last: started in the constructor body
};

}  // namespace bedlab::runner
