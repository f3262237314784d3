#include "runner/solver_runner.h"

#include <exception>
#include <future>

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "common/errors.h"

namespace bedlab::runner {

SolverRunner::SolverRunner(StepperFactory factory, RunnerOptions options)
    : factory_(std::move(factory)), opt_(options), history_(options.history_capacity) {
  running_ = opt_.start_running;
  if (opt_.lock) lock_id_ = opt_.lock->join();
  // Every stepper call, construction included, happens on the solver thread (OpenMP thread
  // counts and the engine's per-thread scratch stay consistent); a factory error is rethrown.
  std::promise<void> built;
  auto ready = built.get_future();
  thread_ = std::thread([this, &built] {
    configure_thread();
    try {
      stepper_ = factory_();
      report_lock();
      publish();  // latest() is never null
    } catch (...) {
      report_lock(true);
      built.set_exception(std::current_exception());
      return;
    }
    built.set_value();
    loop();
  });
  try {
    ready.get();
  } catch (...) {
    thread_.join();
    throw;
  }
}

void SolverRunner::configure_thread() {
#ifdef _OPENMP
  if (opt_.solver_threads > 0) omp_set_num_threads(opt_.solver_threads);
#endif
#ifdef __linux__
  if (opt_.nice_increment > 0) {  // per-thread on Linux: this thread and the OpenMP team it starts
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    setpriority(PRIO_PROCESS, tid, getpriority(PRIO_PROCESS, tid) + opt_.nice_increment);
  }
#endif
}

SolverRunner::~SolverRunner() {
  queue_.push(Command::stop());
  if (thread_.joinable()) thread_.join();
}

std::uint64_t SolverRunner::post(Command c) { return queue_.push(std::move(c)); }

bool SolverRunner::wait_applied(std::uint64_t seq, std::chrono::milliseconds timeout) const {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    std::uint64_t serial = 0;
    auto p = slot_.get(&serial);
    if (p->stats.commands_applied >= seq) return true;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return false;
    slot_.wait_newer(serial, left);
  }
}

void SolverRunner::loop() {
  speed_wall_ = throttle_wall_ = Clock::now();
  speed_sim_ = throttle_sim_ = stepper_->time_s();
  while (true) {
    for (const Command& c : queue_.drain()) {
      apply(c);
      stats_.commands_applied = c.seq;
      dirty_ = true;
    }
    if (stop_) break;
    report_lock();
    if (!running_ && pending_steps_ == 0) {
      if (dirty_) publish();
      queue_.wait(std::chrono::milliseconds(50));
      continue;
    }
    LockStep* lock = opt_.lock.get();
    if (lock && running_ && pending_steps_ == 0 && !lock->may_step(lock_id_, stepper_->time_s())) {
      // At a meeting point, ahead of another member of the lock: wait there.
      if (pause_at_meeting_ && !must_cross_) {
        running_ = pause_at_meeting_ = false;
        dirty_ = true;
      }
      if (dirty_) publish();
      report_lock();
      queue_.wait(std::chrono::milliseconds(1));
      continue;
    }
    const long long meeting = lock ? lock->meeting(stepper_->time_s()) : 0;
    do_step();
    const bool crossed = lock && lock->meeting(stepper_->time_s()) != meeting;
    if (crossed) {
      must_cross_ = false;
      if (pause_at_meeting_) running_ = pause_at_meeting_ = false;
    }
    const bool burst_done = !running_ && pending_steps_ == 0;
    const double since = std::chrono::duration<double>(Clock::now() - last_publish_).count();
    const bool due = lock ? crossed : dirty_ || since >= opt_.publish_interval_s;
    if (burst_done || due) publish();
    report_lock();  // after the publish: the frame at a meeting point is out before others go on
    if (running_) throttle();
  }
  report_lock(true);  // a stopped runner holds no one
}

void SolverRunner::report_lock(bool stopping) {
  if (!opt_.lock) return;
  using S = LockStep::State;
  const S state = stopping || failed_ ? S::Released : running_ ? S::Running : S::Paused;
  opt_.lock->report(lock_id_, stepper_ ? stepper_->time_s() : 0.0, state);
}

void SolverRunner::apply(const Command& c) {
  try {
    switch (c.kind) {
      case Command::Kind::Pause:
        if (opt_.lock && running_) {
          pause_at_meeting_ = true;
          must_cross_ = false;
        } else {
          running_ = false;
        }
        pending_steps_ = 0;
        break;
      case Command::Kind::Resume:
        running_ = true;
        pause_at_meeting_ = must_cross_ = failed_ = false;
        stats_.error.clear();
        throttle_wall_ = speed_wall_ = Clock::now();
        throttle_sim_ = speed_sim_ = stepper_->time_s();
        break;
      case Command::Kind::Step:
        if (opt_.lock) {  // on to the next meeting point, even from one the others hold it at
          running_ = pause_at_meeting_ = must_cross_ = true;
          failed_ = false;
          stats_.error.clear();
        } else {
          running_ = false;
          pending_steps_ += c.steps < 1 ? 1 : c.steps;
        }
        break;
      case Command::Kind::Reset: {
        stepper_ = factory_();  // back to the scene's own inlet schedule
        ++stats_.generation;
        pending_steps_ = 0;
        failed_ = false;
        last_frame_ = previous_meeting_ = nullptr;
        stats_.error.clear();
        speed_sim_ = throttle_sim_ = stepper_->time_s();
        break;
      }
      case Command::Kind::SetInletVelocity: stepper_->set_inlet_velocity(c.value); break;
      case Command::Kind::ClearInletVelocity: stepper_->set_inlet_velocity(std::nullopt); break;
      case Command::Kind::SetParameter: stepper_->set_parameter(c.path, c.text); break;
      case Command::Kind::Stop: stop_ = true; break;
    }
  } catch (const std::exception& e) {
    stats_.error = e.what();  // a refused command leaves the run as it was
  }
}

void SolverRunner::do_step() {
  const auto t0 = Clock::now();
  try {
    stepper_->step();
  } catch (const std::exception& e) {
    stats_.error = e.what();
    running_ = false;
    failed_ = true;
    pending_steps_ = 0;
    dirty_ = true;
    return;
  }
  if (pending_steps_ > 0) --pending_steps_;
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  stats_.step_cost_ms = stats_.step_cost_ms == 0 ? ms : 0.95 * stats_.step_cost_ms + 0.05 * ms;
  steps_now_.store(stepper_->step_count(), std::memory_order_relaxed);
}

void SolverRunner::throttle() {
  if (opt_.max_sim_speed <= 0) return;
  const double sim = stepper_->time_s() - throttle_sim_;
  const double wall = std::chrono::duration<double>(Clock::now() - throttle_wall_).count();
  const double ahead = sim / opt_.max_sim_speed - wall;
  if (ahead > 0) queue_.wait(std::chrono::milliseconds(static_cast<long long>(1e3 * ahead) + 1));
}

void SolverRunner::publish() {
  const auto now = Clock::now();
  auto frame = std::make_shared<const Frame>(stepper_->make_frame());
  stats_.running = running_ || pending_steps_ > 0;
  stats_.steps = stepper_->step_count();
  stats_.time_s = stepper_->time_s();
  stats_.dt_s = stepper_->dt_s();
  stats_.inlet_velocity_m_per_s = stepper_->inlet_velocity_m_per_s();
  const double wall = std::chrono::duration<double>(now - speed_wall_).count();
  if (!running_) {
    stats_.sim_speed = 0;
  } else if (wall >= 0.25) {  // sim seconds per wall second over windows of >= 0.25 s
    stats_.sim_speed = (stats_.time_s - speed_sim_) / wall;
    speed_wall_ = now;
    speed_sim_ = stats_.time_s;
  }
  history_.append({stats_.generation, frame->time_s, stats_.inlet_velocity_m_per_s, frame->diagnostics});
  auto p = std::make_shared<Published>();
  if (opt_.lock) {
    if (last_frame_ && opt_.lock->meeting(last_frame_->time_s) != opt_.lock->meeting(frame->time_s))
      previous_meeting_ = last_frame_;
    last_frame_ = frame;
    p->previous_meeting = previous_meeting_;
  }
  p->frame = std::move(frame);
  p->stats = stats_;
  slot_.publish(std::move(p));
  last_publish_ = now;
  dirty_ = false;
}

}  // namespace bedlab::runner
