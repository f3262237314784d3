// A minimal DEM stepping loop over the DEM effects, for tests, benchmarks and tools that run
// the DEM without the full engine. It plans and builds the effects through the same registry
// entries (dem_effects.h) and steps in the engine's order (model/effect.h):
//   kick_drift, zero_forces, add_forces of gravity / contacts / walls, kick.
#pragma once
#include <memory>
#include <vector>

#include "model/particles.h"
#include "model/effect.h"
#include "model/effect_registry.h"
#include "scene/scene.h"

namespace bedlab::dem {

class DemDriver {
 public:
  // Builds the packing from the scene unless `particles` is given (then it is used as is).
  explicit DemDriver(const Scene& s);
  DemDriver(const Scene& s, Particles particles);

  void step();
  void run(long steps) { for (long k = 0; k < steps; ++k) step(); }
  void advance_to(double t_s) { while (time_ < t_s - 0.5 * dt_) step(); }

  double dt_s() const { return dt_; }
  double time_s() const { return time_; }
  long long steps() const { return step_; }
  Particles& particles() { return p_; }
  const Scene& scene() const { return scene_; }
  const EffectPlanList& plan() const { return plan_; }
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  bool rotation() const { return rotation_; }

  // Energies (J): translational + rotational kinetic, gravitational (-m g . x), elastic springs.
  double kinetic_energy_J() const;
  double potential_energy_J() const;
  double elastic_energy_J() const;

 private:
  void init();
  Scene scene_;
  Particles p_;
  EffectPlanList plan_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::unique_ptr<World> world_;
  double dt_ = 0, time_ = 0;
  long long step_ = 0;
  bool rotation_ = false;
};

// dt the DEM uses for a scene: run.dt_s, or run.dt_fraction_of_collision_time x the undamped
// collision time pi sqrt(m/2 / k_n) of the nominal pair.
double dem_time_step_s(const Scene& s);

}  // namespace bedlab::dem
