// Held-force sub-cycling of a gas model and the DEM (the explicit coupling of Tsuji et al. 1993,
// used by both gas models): the gas advances once every k DEM steps (dt_fluid = k dt_DEM) and
// the force, and optionally the torque, it exerts on each particle at that step is held and
// added to particles.force / torque on every DEM step until the next fluid step.
//
// The gas model keeps its own phase counter (steps since its first coupled step) and asks due();
// it writes the new per-particle values into force() / torque() at each fluid step.
#pragma once
#include <cstddef>
#include <vector>

#include "common/vec3.h"
#include "model/particles.h"

namespace bedlab {

class HeldForceCoupler {
 public:
  explicit HeldForceCoupler(bool with_torque = false) : with_torque_(with_torque) {}

  // k = DEM steps per fluid step (>= 1).
  void set_interval(long long k) { k_ = k < 1 ? 1 : k; }
  long long interval() const { return k_; }

  // A fluid step is due at phase 0, k, 2k, ... and whenever the held arrays do not match the
  // n local particles.
  bool due(long long phase, std::size_t n) const { return phase % k_ == 0 || force_.size() != n; }

  // Held values per particle (SI: N, N m). resize() keeps existing entries; reset() zeroes n.
  std::vector<Vec3>& force() { return force_; }
  const std::vector<Vec3>& force() const { return force_; }
  std::vector<Vec3>& torque() { return torque_; }
  const std::vector<Vec3>& torque() const { return torque_; }
  void resize(std::size_t n);
  void reset(std::size_t n);
  void clear();
  std::size_t size() const { return force_.size(); }

  // particles.force[i] += force[i] (and torque[i] += torque[i] with torques) for i < n_local.
  void apply(Particles& p) const;
  // Sum of the held force's y component (vertical fluid force on the bed).
  double sum_force_y() const;

  // Checkpoint values: per particle the force xyz, followed by the torque xyz with torques.
  std::size_t values_per_particle() const { return with_torque_ ? 6 : 3; }
  void save(std::vector<double>& out) const;
  // Restores from save()'s layout; the particle count is in.size() / values_per_particle().
  void load(const std::vector<double>& in);

 private:
  bool with_torque_;
  long long k_ = 1;
  std::vector<Vec3> force_, torque_;
};

}  // namespace bedlab
