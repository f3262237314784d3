#include "runner/lock_step.h"

#include <cmath>

#include "common/errors.h"

namespace bedlab::runner {

LockStep::LockStep(double interval_s) : interval_s_(interval_s) {
  if (!(interval_s > 0) || !std::isfinite(interval_s))
    throw InputError("lock_interval_s", "must be a positive number of simulated seconds");
}

long long LockStep::meeting(double t_s) const {
  // Times are step * dt: a relative 1e-9 keeps t = k * interval on meeting point k.
  return static_cast<long long>(std::floor(t_s / interval_s_ * (1 + 1e-9)));
}

int LockStep::join() {
  std::lock_guard<std::mutex> lock(mu_);
  members_.push_back({});
  return int(members_.size()) - 1;
}

void LockStep::report(int who, double t_s, State state) {
  std::lock_guard<std::mutex> lock(mu_);
  members_[std::size_t(who)] = {t_s, state};
}

bool LockStep::may_step(int who, double t_s) const {
  const long long mine = meeting(t_s);
  std::lock_guard<std::mutex> lock(mu_);
  for (std::size_t j = 0; j < members_.size(); ++j) {
    if (int(j) == who) continue;
    const Member& m = members_[j];
    if (m.state == State::Running && meeting(m.t_s) < mine) return false;
    if (m.state == State::Paused && meeting(m.t_s) <= mine) return false;
  }
  return true;
}

}  // namespace bedlab::runner
