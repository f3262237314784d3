// Superficial inlet gas velocity U(t): constant, a list of steps, or an up/down sweep.
#pragma once
#include <string>
#include <vector>

namespace bedlab {

class Fields;

// The largest superficial velocity a schedule or a live override may ask for (m/s): far above
// any bed of this kind; each gas model may cap it lower (Effect::max_inlet_velocity_m_per_s).
inline constexpr double kMaxInletVelocity_m_per_s = 20.0;

struct InletSchedule {
  std::string kind = "constant";   // "constant", "steps", "sweep"
  double velocity_m_per_s = 0;     // constant
  std::vector<double> times_s;     // steps: U = velocities[k] for times[k] <= t < times[k+1]
  std::vector<double> velocities_m_per_s;
  double sweep_max_m_per_s = 0.45; // sweep: 0 -> max -> 0 in increments, each held hold_s
  double sweep_step_m_per_s = 0.03;
  double sweep_hold_s = 0.1;

  double at(double t) const;       // m/s
  double end_time_s() const;       // sweep/steps: when the schedule ends (0 for constant)
  // The largest U the schedule asks for over its whole length (a sweep: its max_velocity_m_per_s).
  double max_velocity_m_per_s() const;
  // The plateaus [start, end) with their velocity (for averaging dP over each step).
  struct Plateau { double start_s, end_s, velocity_m_per_s; };
  std::vector<Plateau> plateaus(double run_end_s) const;
};

InletSchedule parse_inlet_schedule(Fields& f);

}  // namespace bedlab
