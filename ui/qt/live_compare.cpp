#include "qt/live_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "common/errors.h"
#include "runner/simulation_stepper.h"
#include "scene/inlet_schedule.h"
#include "views/chart_scene.h"

namespace bedlab::gui {
namespace {
double slider_range(const Scene& s) { return std::max(1.0, 2.0 * s.gas.inlet.max_velocity_m_per_s()); }
}  // namespace

LiveCompare::LiveCompare(Scene a, Scene b, const std::array<std::string, 2>& name)
    : lock_(std::make_shared<runner::LockStep>(kMeetEvery_s)) {
  u_max_ = std::min(std::max(slider_range(a), slider_range(b)), kMaxInletVelocity_m_per_s);
  runner::RunnerOptions o;
  o.lock = lock_;
  // Leave a core for drawing (llvmpipe renders on the CPU); the two solvers share the others.
  o.solver_threads = std::max(1, (int(std::thread::hardware_concurrency()) - 1) / 2);
  o.nice_increment = 10;
  Scene* scene[2] = {&a, &b};
  for (int i = 0; i < 2; ++i) {
    Side& s = side_[std::size_t(i)];
    s.name = name[std::size_t(i)];
    try {
      s.runner = std::make_unique<runner::SolverRunner>(runner::simulation_factory(std::move(*scene[i])), o);
    } catch (const std::exception& e) {
      throw InputError(i == 0 ? "SCENE_A" : "SCENE_B", "\"" + s.name + "\": " + e.what());
    }
    s.latest = s.shown = s.runner->latest();
    s.serial = s.runner->serial();
  }
}

LiveCompare::~LiveCompare() = default;

void LiveCompare::play(bool on) {
  for (auto& s : side_) on ? s.runner->resume() : s.runner->pause();
}

void LiveCompare::step() {
  for (auto& s : side_) s.runner->step();  // locked: on to the next meeting point
}

void LiveCompare::reset(double u) {
  for (auto& s : side_) s.runner->reset();
  set_inlet_velocity(u);
}

void LiveCompare::set_inlet_velocity(double u) {
  for (auto& s : side_) {
    s.u_seq = s.runner->set_inlet_velocity(u);
    s.u_wanted = u;
  }
}

void LiveCompare::take(Side& s) {
  const std::uint64_t serial = s.runner->serial();
  if (serial != s.serial) {
    s.serial = serial;
    s.latest = s.runner->latest();
  }
  for (const auto& h : s.runner->history().read_since(&s.cursor)) {
    if (h.generation != s.generation) {
      s.generation = h.generation;
      s.metrics = {};
    }
    views::add_metrics(s.metrics, h.time_s, h.values);
  }
  views::thin_series(s.metrics.convection);
  views::thin_series(s.metrics.bubbles);
}

void LiveCompare::check_u(int i) {
  Side& s = side_[std::size_t(i)];
  const auto& st = s.latest->stats;
  if (s.u_seq == 0 || st.commands_applied < s.u_seq) return;
  s.u_seq = 0;
  std::string& r = refused_[std::size_t(i)];
  if (std::abs(st.inlet_velocity_m_per_s - s.u_wanted) <= 1e-12 * std::max(1.0, std::abs(s.u_wanted))) {
    r.clear();
  } else {
    char u[64];
    std::snprintf(u, sizeof u, "%.3f", s.u_wanted);
    r = std::string(kSideName[i]) + " bed (" + s.name + ") refused U = " + u + " m/s: " + st.error;
  }
  refusal_ = refused_[0].empty() ? refused_[1] : refused_[1].empty() ? refused_[0] : refused_[0] + "; " + refused_[1];
}

bool LiveCompare::poll() {
  for (auto& s : side_) take(s);
  // A runner is never more than one meeting point ahead of the other's published frame; a
  // larger gap means the other published while this thread read: read it again.
  for (int tries = 0; tries < 3; ++tries) {
    const long long m0 = lock_->meeting(side_[0].latest->frame->time_s), m1 = lock_->meeting(side_[1].latest->frame->time_s);
    if (std::abs(m0 - m1) <= 1) break;
    take(side_[m0 < m1 ? 0 : 1]);
  }
  for (int i = 0; i < 2; ++i) check_u(i);
  // The same meeting point on both sides: a bed one meeting point ahead (it waits there for the
  // other) is shown at the frame of its meeting point before, where the other bed is.
  std::array<std::shared_ptr<const Frame>, 2> pick{side_[0].latest->frame, side_[1].latest->frame};
  const long long m0 = lock_->meeting(pick[0]->time_s), m1 = lock_->meeting(pick[1]->time_s);
  if (m0 != m1) {
    const int ahead = m0 > m1 ? 0 : 1;
    const auto& prev = side_[std::size_t(ahead)].latest->previous_meeting;
    if (prev && lock_->meeting(prev->time_s) == std::min(m0, m1)) pick[std::size_t(ahead)] = prev;
  }
  bool changed = false;
  for (int i = 0; i < 2; ++i) {
    Side& s = side_[std::size_t(i)];
    if (pick[std::size_t(i)] == s.shown->frame) continue;
    changed = true;
    if (pick[std::size_t(i)] == s.latest->frame) {
      s.shown = s.latest;
    } else {  // the earlier frame, with the runner's current stats (speed, errors)
      auto p = std::make_shared<runner::Published>(*s.latest);
      p->frame = pick[std::size_t(i)];
      s.shown = std::move(p);
    }
  }
  return changed;
}

double LiveCompare::clock_s() const {
  return std::min(side_[0].shown->frame->time_s, side_[1].shown->frame->time_s);
}

std::string LiveCompare::clock_text() const {
  const double t[2] = {side_[0].shown->frame->time_s, side_[1].shown->frame->time_s};
  const double dt = std::max(side_[0].shown->stats.dt_s, side_[1].shown->stats.dt_s);
  char buf[160];
  if (std::abs(t[0] - t[1]) <= dt) {
    std::snprintf(buf, sizeof buf, "t = %.4f s (both beds)", std::min(t[0], t[1]));
    return buf;
  }
  const int ahead = t[0] > t[1] ? 0 : 1, behind = 1 - ahead;
  const bool stopped = !side_[std::size_t(behind)].latest->stats.running;
  std::snprintf(buf, sizeof buf, "t = %.4f s | %.4f s: the %s bed is ahead, %s", t[0], t[1], kSideName[ahead],
                stopped ? (std::string("the ") + kSideName[behind] + " has stopped").c_str() : "it waits");
  return buf;
}

std::array<views::CompareSide, 2> LiveCompare::sides() const {
  std::array<views::CompareSide, 2> out;
  for (int i = 0; i < 2; ++i) {
    const Side& s = side_[std::size_t(i)];
    out[std::size_t(i)] = s.metrics;
    out[std::size_t(i)].title = views::compare_title(*s.shown->frame, s.name);
  }
  return out;
}

}  // namespace bedlab::gui
