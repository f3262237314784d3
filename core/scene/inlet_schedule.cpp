#include "scene/inlet_schedule.h"

#include <algorithm>
#include <cmath>

#include "scene/fields.h"

namespace bedlab {

namespace {
// Sweep levels 0, s, 2s, ..., n s (= max), ..., s, 0: the seed's Figure 1 (0 -> 0.45 -> 0 in 0.03 steps).
// Level k of the 2n + 1 plateaus, computed directly (no table: at() runs every step).
long long sweep_top(double max, double step) { return static_cast<long long>(std::floor(max / step + 1e-9)); }
double sweep_level(long long k, long long n, double step) {
  if (k <= n) return k * step;
  if (k <= 2 * n) return (2 * n - k) * step;
  return 0;
}
}  // namespace

double InletSchedule::at(double t) const {
  if (kind == "constant") return velocity_m_per_s;
  if (kind == "steps") {
    double u = velocities_m_per_s.front();
    for (std::size_t k = 0; k < times_s.size(); ++k)
      if (t >= times_s[k]) u = velocities_m_per_s[k];
    return u;
  }
  long long n = sweep_top(sweep_max_m_per_s, sweep_step_m_per_s);
  double plateau = std::floor(std::max(0.0, t) / sweep_hold_s);
  if (plateau > 2.0 * n) return 0;
  return sweep_level(static_cast<long long>(plateau), n, sweep_step_m_per_s);
}

double InletSchedule::end_time_s() const {
  if (kind == "constant") return 0;
  if (kind == "steps") return times_s.back();
  return (2 * sweep_top(sweep_max_m_per_s, sweep_step_m_per_s) + 1) * sweep_hold_s;
}

double InletSchedule::max_velocity_m_per_s() const {
  if (kind == "sweep") return sweep_max_m_per_s;
  double u = velocity_m_per_s;
  for (double v : velocities_m_per_s) u = std::max(u, v);
  return u;
}

std::vector<InletSchedule::Plateau> InletSchedule::plateaus(double run_end_s) const {
  std::vector<Plateau> out;
  if (kind == "constant") {
    out.push_back({0, run_end_s, velocity_m_per_s});
  } else if (kind == "steps") {
    for (std::size_t k = 0; k < times_s.size(); ++k) {
      double end = k + 1 < times_s.size() ? times_s[k + 1] : run_end_s;
      if (times_s[k] < run_end_s) out.push_back({times_s[k], std::min(end, run_end_s), velocities_m_per_s[k]});
    }
  } else {
    long long n = sweep_top(sweep_max_m_per_s, sweep_step_m_per_s);
    for (long long k = 0; k <= 2 * n; ++k) {
      double s = k * sweep_hold_s, e = (k + 1) * sweep_hold_s;
      if (s < run_end_s) out.push_back({s, std::min(e, run_end_s), sweep_level(k, n, sweep_step_m_per_s)});
    }
  }
  return out;
}

InletSchedule parse_inlet_schedule(Fields& f) {
  InletSchedule s;
  f.doc("constant: one U; steps: U changes at given times; sweep: 0 -> max -> 0 in equal increments");
  s.kind = f.choice("kind", {"constant", "steps", "sweep"}, std::string("constant"));
  constexpr double kMaxU = kMaxInletVelocity_m_per_s;
  if (s.kind == "constant") {
    f.doc("constant: U, m/s");
    s.velocity_m_per_s = f.number("velocity_m_per_s", 0, kMaxU, 0.0);
  } else if (s.kind == "steps") {
    f.doc("steps: start time of each step, s (the first 0, increasing)");
    s.times_s = f.numbers("times_s", 0, 1e6, 1);
    f.doc("steps: U of each step, m/s (as many as times_s)");
    s.velocities_m_per_s = f.numbers("velocities_m_per_s", 0, kMaxU, 1);
    if (s.times_s.size() != s.velocities_m_per_s.size())
      f.fail("velocities_m_per_s", "must have as many entries as times_s (" + std::to_string(s.times_s.size()) + ")");
    if (s.times_s.front() != 0) f.fail("times_s", "must start at 0");
    for (std::size_t k = 1; k < s.times_s.size(); ++k)
      if (s.times_s[k] <= s.times_s[k - 1]) f.fail("times_s", "must be strictly increasing");
  } else {
    f.doc("sweep: top of the sweep, m/s");
    s.sweep_max_m_per_s = f.number("max_velocity_m_per_s", 0, kMaxU, 0.45, true);
    // At most 1000 levels each way and plateaus of at least 1 microsecond.
    f.doc("sweep: increment between plateaus, m/s", "", "[max_velocity_m_per_s / 1000, max_velocity_m_per_s]");
    s.sweep_step_m_per_s = f.number("step_m_per_s", s.sweep_max_m_per_s / 1000, s.sweep_max_m_per_s, 0.03);
    f.doc("sweep: duration of each plateau, s");
    s.sweep_hold_s = f.number("hold_s", 1e-6, 1e4, 0.1);
  }
  f.finish();
  return s;
}

}  // namespace bedlab
