// A deterministic Stepper for the runner tests: time = step * dt exactly, particle arrays
// filled from the step number, and a checksum of the arrays in the frame's diagnostics so a
// consumer can prove a frame is not torn. Records which inlet velocity each step used.
#pragma once
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/errors.h"
#include "runner/stepper.h"

namespace bedlab::fakes {

struct FakeLog {  // written by the solver thread only; read by the test after joining/pausing
  std::vector<double> u_per_step;          // u_per_step[k] = U used by step k+1
  std::vector<long long> u_set_at_steps;   // step count when set_inlet_velocity was called
};

inline double frame_checksum(const Frame& f) {
  double s = 0;
  for (float x : f.pos) s += x;
  for (float x : f.vel) s += 0.5 * x;
  for (float d : f.diameter) s += d;
  return s;
}

class FakeStepper : public runner::Stepper {
 public:
  FakeStepper(std::size_t n, double dt, std::chrono::microseconds cost, FakeLog* log = nullptr,
              long long fail_at_step = -1)
      : n_(n), dt_(dt), cost_(cost), log_(log), fail_at_(fail_at_step) {}
  void step() override {
    if (cost_.count() > 0) std::this_thread::sleep_for(cost_);
    if (step_ + 1 == fail_at_) throw NumericalError("fake blow-up at step " + std::to_string(fail_at_));
    ++step_;
    if (log_) log_->u_per_step.push_back(u_);
  }
  Frame make_frame() const override {
    Frame f;
    f.step = step_;
    f.time_s = time_s();
    f.inlet_velocity_m_per_s = u_;
    f.method = "fake";
    f.box = {0.01, 0.02, 0.003};
    f.pos.resize(3 * n_); f.vel.resize(3 * n_); f.omega.assign(3 * n_, 0.f);
    f.diameter.assign(n_, 1e-3f); f.id.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      for (int c = 0; c < 3; ++c) {
        f.pos[3 * i + c] = float(std::fmod(1e-4 * double(step_ + i + c), 0.01));
        f.vel[3 * i + c] = float(1e-3 * double((step_ * 7 + i) % 13));
      }
      f.id[i] = std::int64_t(i);
    }
    f.diagnostics["checksum"] = frame_checksum(f);
    f.diagnostics["pressure_drop_Pa"] = 100.0 * u_;
    return f;
  }
  double time_s() const override { return double(step_) * dt_; }
  long long step_count() const override { return step_; }
  double dt_s() const override { return dt_; }
  void set_inlet_velocity(std::optional<double> u) override {
    u_ = u.value_or(0.5);
    if (log_) log_->u_set_at_steps.push_back(step_);
  }
  double inlet_velocity_m_per_s() const override { return u_; }
  void set_parameter(const std::string& path, const std::string& value) override {
    if (path != "fake.cost_us") throw InputError(path, "unknown parameter; allowed: fake.cost_us");
    cost_ = std::chrono::microseconds(std::stoll(value));
  }

 private:
  std::size_t n_;
  double dt_;
  std::chrono::microseconds cost_;
  FakeLog* log_;
  long long fail_at_;
  long long step_ = 0;
  double u_ = 0.5;
};

}  // namespace bedlab::fakes
