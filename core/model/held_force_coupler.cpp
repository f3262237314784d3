#include "model/held_force_coupler.h"

namespace bedlab {

void HeldForceCoupler::resize(std::size_t n) {
  force_.resize(n);
  if (with_torque_) torque_.resize(n);
}

void HeldForceCoupler::reset(std::size_t n) {
  force_.assign(n, Vec3{});
  if (with_torque_) torque_.assign(n, Vec3{});
}

void HeldForceCoupler::clear() {
  force_.clear();
  torque_.clear();
}

void HeldForceCoupler::apply(Particles& p) const {
  const std::size_t n = p.n_local;
  for (std::size_t i = 0; i < n; ++i) p.force[i] += force_[i];
  if (with_torque_)
    for (std::size_t i = 0; i < n; ++i) p.torque[i] += torque_[i];
}

double HeldForceCoupler::sum_force_y() const {
  double fy = 0;
  for (const Vec3& f : force_) fy += f.y;
  return fy;
}

void HeldForceCoupler::save(std::vector<double>& out) const {
  out.clear();
  out.reserve(values_per_particle() * force_.size());
  for (std::size_t i = 0; i < force_.size(); ++i) {
    out.insert(out.end(), {force_[i].x, force_[i].y, force_[i].z});
    if (with_torque_) out.insert(out.end(), {torque_[i].x, torque_[i].y, torque_[i].z});
  }
}

void HeldForceCoupler::load(const std::vector<double>& in) {
  const std::size_t m = values_per_particle(), n = in.size() / m;
  resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double* q = &in[m * i];
    force_[i] = {q[0], q[1], q[2]};
    if (with_torque_) torque_[i] = {q[3], q[4], q[5]};
  }
}

}  // namespace bedlab
