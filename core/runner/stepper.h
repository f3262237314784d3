// What the solver thread drives: anything that advances in steps and makes Frames.
// SimulationStepper adapts bedlab::Simulation; tests use small fakes.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "model/frame.h"

namespace bedlab::runner {

class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step() = 0;                       // one solver step (may throw NumericalError)
  virtual Frame make_frame() const = 0;
  virtual double time_s() const = 0;
  virtual long long step_count() const = 0;
  virtual double dt_s() const = 0;
  // Live inlet velocity override; nullopt returns to the scene's schedule.
  virtual void set_inlet_velocity(std::optional<double> u_m_per_s) = 0;
  virtual double inlet_velocity_m_per_s() const = 0;
  // Change a scene parameter ("a.b.c", value as JSON text). Throws InputError if refused.
  virtual void set_parameter(const std::string& path, const std::string& value) = 0;
};

// Builds a fresh stepper (the initial one, and again on Reset). May throw InputError.
using StepperFactory = std::function<std::unique_ptr<Stepper>()>;

}  // namespace bedlab::runner
