// Solver thread + frame handoff + command queue, against a FakeStepper whose time, arrays and
// checksum are known exactly (independent of the runner). Also built with -fsanitize=thread
// (target test_runner_tsan, label "tsan"), where the stress cases double as a race check.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "fake_stepper.h"
#include "runner/solver_runner.h"

using namespace bedlab;
using namespace std::chrono_literals;
using runner::SolverRunner;

namespace {
runner::StepperFactory fake(std::size_t n, double dt, std::chrono::microseconds cost,
                            fakes::FakeLog* log = nullptr, long long fail_at = -1) {
  return [=] { return std::make_unique<fakes::FakeStepper>(n, dt, cost, log, fail_at); };
}

// Consumes snapshots at its own pace; checks order, timing identity and integrity of each.
struct Consumer {
  std::atomic<int> frames{0}, bad{0};
  void run(const SolverRunner& r, std::chrono::microseconds period, const std::atomic<bool>& stop, double dt) {
    double last_t = -1;
    long long last_step = -1;
    while (!stop.load()) {
      auto p = r.latest();
      const Frame& f = *p->frame;
      // time == step * dt exactly (the fake's definition); steps never go backwards
      if (f.time_s < last_t || f.step < last_step) ++bad;
      if (std::abs(f.time_s - double(f.step) * dt) > 1e-12) ++bad;
      // a torn frame would break the checksum of its arrays (relative 1e-12)
      const double sum = fakes::frame_checksum(f);
      if (std::abs(sum - f.diagnostics.at("checksum")) > 1e-12 * std::max(1.0, std::abs(sum))) ++bad;
      if (p->stats.steps != f.step) ++bad;  // stats and frame come from the same boundary
      last_t = f.time_s;
      last_step = f.step;
      ++frames;
      std::this_thread::sleep_for(period);
    }
  }
};
}  // namespace

TEST(Runner, FramesMonotonicAndNeverTornWithConsumersAtDifferentRates) {
  const double dt = 1e-5;
  runner::RunnerOptions o;
  o.start_running = true;
  o.publish_interval_s = 0.0;  // publish after every step: maximum contention
  SolverRunner r(fake(2048, dt, 0us), o);
  std::atomic<bool> stop{false};
  Consumer fast, slow;
  std::thread a([&] { fast.run(r, 0us, stop, dt); });
  std::thread b([&] { slow.run(r, 15ms, stop, dt); });
  std::this_thread::sleep_for(400ms);
  stop = true;
  a.join();
  b.join();
  EXPECT_EQ(fast.bad.load(), 0);
  EXPECT_EQ(slow.bad.load(), 0);
  EXPECT_GT(fast.frames.load(), slow.frames.load());
  EXPECT_GT(r.latest()->frame->step, 10);
}

TEST(Runner, SetInletVelocityTakesEffectAtTheNextStepBoundary) {
  fakes::FakeLog log;
  {
    runner::RunnerOptions o;
    o.start_running = true;
    SolverRunner r(fake(64, 1e-5, 200us, &log), o);
    while (r.steps_now() < 5) std::this_thread::sleep_for(1ms);
    const auto seq = r.set_inlet_velocity(2.5);
    ASSERT_TRUE(r.wait_applied(seq, 5s));
    EXPECT_DOUBLE_EQ(r.latest()->frame->inlet_velocity_m_per_s, 2.5);
    EXPECT_DOUBLE_EQ(r.latest()->stats.inlet_velocity_m_per_s, 2.5);
    r.pause();
  }  // joined: the log is ours now
  ASSERT_EQ(log.u_set_at_steps.size(), 1u);
  const long long b = log.u_set_at_steps[0];  // the boundary where the command was applied
  EXPECT_GE(b, 5);
  ASSERT_GT(log.u_per_step.size(), std::size_t(b));
  for (long long k = 0; k < b; ++k) EXPECT_DOUBLE_EQ(log.u_per_step[k], 0.5) << "step " << k + 1;
  EXPECT_DOUBLE_EQ(log.u_per_step[b], 2.5) << "the very next step uses the new U";
}

TEST(Runner, AppliedWithinOneStepOfPosting) {
  fakes::FakeLog log;
  long long before = 0, after = 0;
  {
    runner::RunnerOptions o;
    o.start_running = true;
    SolverRunner r(fake(64, 1e-5, 300us, &log), o);
    while (r.steps_now() < 3) std::this_thread::sleep_for(1ms);
    before = r.steps_now();
    const auto seq = r.set_inlet_velocity(1.75);
    after = r.steps_now();
    ASSERT_TRUE(r.wait_applied(seq, 5s));
  }
  ASSERT_EQ(log.u_set_at_steps.size(), 1u);
  EXPECT_GE(log.u_set_at_steps[0], before);
  EXPECT_LE(log.u_set_at_steps[0], after + 1);
}

TEST(Runner, PauseStepAndReset) {
  SolverRunner r(fake(16, 1e-4, 0us));
  EXPECT_FALSE(r.latest()->stats.running);
  auto seq = r.step(5);
  ASSERT_TRUE(r.wait_applied(seq, 5s));
  // the burst of 5 steps ends with a snapshot at exactly step 5, t = 5 dt
  auto p = r.latest();
  for (int i = 0; i < 500 && p->frame->step < 5; ++i) p = r.wait_newer(r.serial(), 10ms);
  EXPECT_EQ(p->frame->step, 5);
  EXPECT_NEAR(p->frame->time_s, 5e-4, 1e-15);
  std::this_thread::sleep_for(30ms);
  EXPECT_EQ(r.latest()->frame->step, 5) << "paused after the burst";
  seq = r.reset();
  ASSERT_TRUE(r.wait_applied(seq, 5s));
  EXPECT_EQ(r.latest()->frame->step, 0);
  EXPECT_EQ(r.latest()->stats.generation, 1u);
}

TEST(Runner, RefusedParameterIsReportedAndTheRunContinues) {
  runner::RunnerOptions o;
  o.start_running = true;
  SolverRunner r(fake(16, 1e-4, 100us), o);
  auto seq = r.set_parameter("particles.count", "3");
  ASSERT_TRUE(r.wait_applied(seq, 5s));
  EXPECT_NE(r.latest()->stats.error.find("particles.count"), std::string::npos);
  const long long s = r.latest()->frame->step;
  auto p = r.wait_newer(r.serial(), 2s);
  for (int i = 0; i < 200 && p->frame->step <= s; ++i) p = r.wait_newer(r.serial(), 10ms);
  EXPECT_GT(p->frame->step, s);
  seq = r.set_parameter("fake.cost_us", "50");
  ASSERT_TRUE(r.wait_applied(seq, 5s));
}

TEST(Runner, NumericalErrorPausesWithTheMessage) {
  runner::RunnerOptions o;
  o.start_running = true;
  SolverRunner r(fake(16, 1e-4, 0us, nullptr, 20), o);
  auto p = r.latest();
  for (int i = 0; i < 500 && p->stats.error.empty(); ++i) p = r.wait_newer(r.serial(), 10ms);
  EXPECT_NE(p->stats.error.find("blow-up"), std::string::npos);
  EXPECT_FALSE(p->stats.running);
  EXPECT_EQ(p->frame->step, 19);
}

TEST(Runner, HistoryRecordsEveryPublishInOrder) {
  runner::RunnerOptions o;
  o.publish_interval_s = 0;
  SolverRunner r(fake(8, 1e-4, 0us), o);
  ASSERT_TRUE(r.wait_applied(r.step(50), 5s));
  std::this_thread::sleep_for(50ms);
  std::uint64_t cursor = 0;
  auto h = r.history().read_since(&cursor);
  ASSERT_GE(h.size(), 2u);
  for (std::size_t i = 1; i < h.size(); ++i) EXPECT_GE(h[i].time_s, h[i - 1].time_s);
  EXPECT_NEAR(h.back().time_s, 50 * 1e-4, 1e-12);
  EXPECT_DOUBLE_EQ(h.back().values.at("pressure_drop_Pa"), 100.0 * 0.5);  // fake: dp = 100 U
  EXPECT_TRUE(r.history().read_since(&cursor).empty());
}

TEST(DiagnosticsLog, DropsTheOldestHalfWhenFull) {
  runner::DiagnosticsLog log(10);
  for (int i = 0; i < 25; ++i) log.append({0, double(i), 0, {}});
  std::uint64_t cursor = 0;
  auto all = log.read_since(&cursor);
  EXPECT_EQ(cursor, 25u);
  ASSERT_FALSE(all.empty());
  EXPECT_DOUBLE_EQ(all.back().time_s, 24.0);
  EXPECT_LE(all.size(), 10u);
  cursor = 23;
  auto tail = log.read_since(&cursor);
  ASSERT_EQ(tail.size(), 2u);
  EXPECT_DOUBLE_EQ(tail[0].time_s, 23.0);
}

TEST(Runner, FactoryErrorsReachTheCaller) {
  auto bad = []() -> std::unique_ptr<runner::Stepper> { throw InputError("particles.count", "must be > 0"); };
  EXPECT_THROW({ SolverRunner r(bad); }, InputError);
}

TEST(Runner, EveryStepperCallHappensOnOneThread) {
  // The stepper is built, stepped and reset on the solver thread, never on the caller's.
  struct ThreadCheck : fakes::FakeStepper {
    explicit ThreadCheck(std::atomic<int>* bad) : FakeStepper(4, 1e-4, std::chrono::microseconds(0)), bad_(bad),
                                                   home_(std::this_thread::get_id()) {}
    void step() override { if (std::this_thread::get_id() != home_) ++*bad_; FakeStepper::step(); }
    std::atomic<int>* bad_;
    std::thread::id home_;
  };
  std::atomic<int> bad{0};
  std::atomic<int> built_on_caller{0};
  const auto caller = std::this_thread::get_id();
  SolverRunner r([&]() -> std::unique_ptr<runner::Stepper> {
    if (std::this_thread::get_id() == caller) ++built_on_caller;
    return std::make_unique<ThreadCheck>(&bad);
  });
  ASSERT_TRUE(r.wait_applied(r.step(3), 5s));
  ASSERT_TRUE(r.wait_applied(r.reset(), 5s));
  ASSERT_TRUE(r.wait_applied(r.step(3), 5s));
  EXPECT_EQ(built_on_caller.load(), 0);
  EXPECT_EQ(bad.load(), 0);
}

// Two runners sharing a LockStep (bedlab --compare-live): a fast and a slow fake of equal dt.
namespace {
struct LockedPair {
  static constexpr double dt = 1e-5, interval = 1e-3;  // meeting points every 100 steps
  std::shared_ptr<runner::LockStep> lock = std::make_shared<runner::LockStep>(interval);
  runner::RunnerOptions opt(bool start) const {
    runner::RunnerOptions o;
    o.lock = lock;
    o.start_running = start;
    return o;
  }
};
template <class Pred>
bool wait_until(Pred done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}
bool paused_both(const SolverRunner& a, const SolverRunner& b) {
  return !a.latest()->stats.running && !b.latest()->stats.running;
}
}  // namespace

TEST(LockStep, RunnersStayWithinOneMeetingIntervalAndPauseAtTheSamePoint) {
  LockedPair p;
  SolverRunner fast(fake(16, p.dt, 0us), p.opt(false)), slow(fake(16, p.dt, 50us), p.opt(false));
  fast.resume();
  slow.resume();
  // Sampled while both run: the lead is below one interval plus one step, in either direction
  // (fast read before and after slow, so a sample never overstates the lead).
  double worst = 0;
  int off_meeting = 0;
  const auto until = std::chrono::steady_clock::now() + 300ms;
  while (std::chrono::steady_clock::now() < until) {
    const long long a1 = fast.steps_now(), b = slow.steps_now(), a2 = fast.steps_now();
    worst = std::max(worst, double(std::max(a1 - b, b - a2)) * p.dt);
    // while running, a locked runner publishes at the meeting points only
    const auto f = fast.latest();
    if (f->stats.running && f->frame->step % 100 != 0) ++off_meeting;
    // and keeps the frame of the meeting point before
    if (f->previous_meeting && f->previous_meeting->step != f->frame->step - 100) ++off_meeting;
    std::this_thread::sleep_for(100us);
  }
  EXPECT_LE(worst, p.interval + p.dt + 1e-12);
  EXPECT_EQ(off_meeting, 0);
  EXPECT_GT(slow.steps_now(), 300);  // the slow one advanced (>= 3 meeting points)
  fast.pause();
  slow.pause();
  ASSERT_TRUE(wait_until([&] { return paused_both(fast, slow); }, 10s));
  // Pause takes effect at the next meeting point: both stop there, at the same time.
  const auto a = fast.latest()->frame, b = slow.latest()->frame;
  EXPECT_EQ(a->step, b->step);
  EXPECT_EQ(a->step % 100, 0);
  EXPECT_DOUBLE_EQ(a->time_s, b->time_s);
}

TEST(LockStep, RunnersPausedOneAfterTheOtherStopAtTheSameMeetingPoint) {
  LockedPair p;
  SolverRunner fast(fake(4, p.dt, 0us), p.opt(false)), slow(fake(4, p.dt, 50us), p.opt(false));
  fast.resume();
  slow.resume();
  ASSERT_TRUE(wait_until([&] { return slow.steps_now() > 250; }, 10s));
  fast.pause();
  std::this_thread::sleep_for(30ms);  // the slow one would cross several meeting points meanwhile
  slow.pause();
  ASSERT_TRUE(wait_until([&] { return paused_both(fast, slow); }, 10s));
  EXPECT_EQ(fast.latest()->frame->step, slow.latest()->frame->step);
  EXPECT_EQ(fast.latest()->frame->step % 100, 0);
}

TEST(LockStep, StepGoesOnToTheNextMeetingPoint) {
  LockedPair p;
  SolverRunner a(fake(4, p.dt, 0us), p.opt(false)), b(fake(4, 3 * p.dt, 20us), p.opt(false));
  a.step();  // a locked Step: on to the next meeting point, where b (paused) would hold it
  b.step();
  ASSERT_TRUE(wait_until([&] { return paused_both(a, b) && a.latest()->stats.steps > 0 && b.latest()->stats.steps > 0; }, 10s));
  // First meeting point: 1 ms; at dt = 3e-5 the first step at or past it is step 34 (1.02 ms).
  EXPECT_EQ(a.latest()->stats.steps, 100);
  EXPECT_EQ(b.latest()->stats.steps, 34);
  EXPECT_LE(std::abs(a.latest()->stats.time_s - b.latest()->stats.time_s), 3 * p.dt);
}

TEST(LockStep, AStoppedRunnerHoldsNoOne) {
  LockedPair p;
  SolverRunner a(fake(4, p.dt, 0us), p.opt(false)), b(fake(4, p.dt, 20us, nullptr, 50), p.opt(false));
  a.resume();
  b.resume();
  // b stops on its NumericalError at step 49; a carries on past it
  ASSERT_TRUE(wait_until([&] { return !b.latest()->stats.error.empty(); }, 10s));
  EXPECT_EQ(b.latest()->stats.steps, 49);
  ASSERT_TRUE(wait_until([&] { return a.steps_now() > 1000; }, 10s));
}
