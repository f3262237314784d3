// The runner around the real engine (SimulationStepper over bedlab::Simulation), on the
// default demo scene shrunk to 200 particles: steps advance time by exactly dt each, a live
// U reaches the solver at the next step boundary, a reset returns to t = 0.
#include <gtest/gtest.h>

#include <thread>

#include "runner/simulation_stepper.h"
#include "runner/solver_runner.h"

using namespace bedlab;
using namespace std::chrono_literals;

namespace {
Scene small_demo() {
  return load_scene_file(std::string(BEDLAB_RUNNER_SCENES) + "/demo-settle.json",
                         {"particles.count=200", "run.duration_s=0.01"});
}
}  // namespace

TEST(RunnerSimulation, StepsAdvanceTimeByDtAndUIsLive) {
  runner::SolverRunner r(runner::simulation_factory(small_demo()));
  const double dt = r.latest()->stats.dt_s;
  ASSERT_GT(dt, 0.0);
  ASSERT_TRUE(r.wait_applied(r.step(10), 10s));
  auto p = r.latest();
  for (int i = 0; i < 1000 && p->frame->step < 10; ++i) p = r.wait_newer(r.serial(), 10ms);
  EXPECT_EQ(p->frame->step, 10);
  EXPECT_NEAR(p->frame->time_s, 10 * dt, 1e-9 * dt);  // t = n dt
  EXPECT_EQ(p->frame->count(), 200u);

  const auto seq = r.set_inlet_velocity(0.8);
  ASSERT_TRUE(r.wait_applied(seq, 10s));
  EXPECT_DOUBLE_EQ(r.latest()->frame->inlet_velocity_m_per_s, 0.8);
  EXPECT_EQ(r.latest()->frame->step, 10) << "paused: the command applies without stepping";

  ASSERT_TRUE(r.wait_applied(r.reset(), 30s));
  EXPECT_EQ(r.latest()->frame->step, 0);
  EXPECT_DOUBLE_EQ(r.latest()->frame->time_s, 0.0);
}

TEST(RunnerSimulation, RunningFramesAreMonotonic) {
  runner::RunnerOptions o;
  o.start_running = true;
  runner::SolverRunner r(runner::simulation_factory(small_demo()), o);
  double last = -1;
  std::uint64_t seen = 0;
  for (int i = 0; i < 20; ++i) {
    auto p = r.wait_newer(seen, 2s);
    seen = r.serial();
    EXPECT_GE(p->frame->time_s, last);
    EXPECT_EQ(p->frame->pos.size(), 3 * p->frame->count());
    last = p->frame->time_s;
  }
  EXPECT_GT(last, 0.0);
  EXPECT_TRUE(r.latest()->stats.error.empty()) << r.latest()->stats.error;
}
