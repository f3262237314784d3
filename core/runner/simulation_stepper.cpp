#include "runner/simulation_stepper.h"

#include "common/errors.h"

namespace bedlab::runner {

SimulationStepper::SimulationStepper(Scene scene)
    : scene_(std::move(scene)), sim_(std::make_unique<Simulation>(scene_)) {}

void SimulationStepper::set_inlet_velocity(std::optional<double> u) {
  if (u && !(*u >= 0.0 && *u <= 100.0))
    throw InputError("gas.inlet.velocity", "live inlet velocity must lie in [0, 100] m/s");
  u_override_ = u;
  sim_->set_inlet_velocity(u);
}

void SimulationStepper::set_parameter(const std::string& path, const std::string& value) {
  Json j = scene_.source;
  apply_override(j, path + "=" + value);
  Scene next = parse_scene(j);  // throws InputError naming the field and its range
  auto sim = std::make_unique<Simulation>(next);
  if (sim->particles().size() == sim_->particles().size())
    sim->restore(sim_->particles(), sim_->time_s(), sim_->step_count());
  sim->set_inlet_velocity(u_override_);
  scene_ = std::move(next);
  sim_ = std::move(sim);
}

StepperFactory simulation_factory(Scene scene) {
  return [scene = std::move(scene)]() -> std::unique_ptr<Stepper> {
    return std::make_unique<SimulationStepper>(scene);
  };
}

}  // namespace bedlab::runner
