// Stepper over the real engine (bedlab::Simulation).
#pragma once
#include <memory>

#include "engine/simulation.h"
#include "runner/stepper.h"

namespace bedlab::runner {

class SimulationStepper : public Stepper {
 public:
  explicit SimulationStepper(Scene scene);
  void step() override { sim_->step(); }
  Frame make_frame() const override { return sim_->make_frame(); }
  double time_s() const override { return sim_->time_s(); }
  long long step_count() const override { return sim_->step_count(); }
  double dt_s() const override { return sim_->dt_s(); }
  void set_inlet_velocity(std::optional<double> u) override;
  double inlet_velocity_m_per_s() const override { return sim_->inlet_velocity_m_per_s(); }
  // Re-parses the scene with "path=value" applied and rebuilds the simulation; when the
  // particle count is unchanged the current particle state, time and step carry over.
  void set_parameter(const std::string& path, const std::string& value) override;
  const Simulation& simulation() const { return *sim_; }

 private:
  Scene scene_;
  std::unique_ptr<Simulation> sim_;
  std::optional<double> u_override_;
};

// A factory for SolverRunner: each call (start, Reset) builds the scene's simulation afresh.
StepperFactory simulation_factory(Scene scene);

}  // namespace bedlab::runner
