// An effect is one piece of physics a scene can ask for (gravity, particle contacts, wall
// contacts, a gas model, a drag law...). Like a LAMMPS style it is a small class picked by
// name: each model folder registers its entries (model/effect_registry.h).
//
// Before the first step (and after a restore) the engine evaluates F(t0): zero forces, then
// add_forces with world.initial_force_pass = true. Each DEM step then does (velocity Verlet):
//   kick half + drift            (dem/integrator)
//   zero forces
//   for each effect: add_forces(world)     <- effects accumulate into particles.force/torque
//   kick half                    (dem/integrator)
// A gas model advances its fluid inside add_forces every `coupling interval` DEM steps and
// re-applies its held particle forces on the steps in between (DEM sub-cycling).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "model/particles.h"
#include "model/frame.h"

namespace bedlab {

struct Scene;

// Arrays an effect saves into a checkpoint to continue bitwise (same type as io's ExtraState).
using EffectState = std::map<std::string, std::vector<double>>;

// What an effect may read and write during a step.
struct World {
  const Scene& scene;
  Particles& particles;
  double time_s = 0;                 // time at the start of the step
  long long step = 0;
  double dt_s = 0;                   // DEM step
  double inlet_velocity_m_per_s = 0; // U now (schedule or live override)
  std::map<std::string, double> diagnostics;  // filled by effects: "pressure_drop_Pa", ...
  // True during the one force evaluation before the first step (velocity Verlet needs F(t=0)).
  // Gas models then return forces of their current state without advancing the fluid.
  bool initial_force_pass = false;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;
  // Called once after all effects are built and particles exist.
  virtual void setup(World&) {}
  virtual void add_forces(World& w) = 0;
  // Gas models add their slice/field and diagnostics to outgoing frames.
  virtual void fill_frame(Frame&) const {}
  // Largest dt this effect tolerates (s); the engine refuses a scene whose dt exceeds it.
  virtual double max_stable_dt_s() const { return 1e300; }
  // Largest inlet velocity (m/s) this effect stays stable at (the LBM's lattice-velocity limit).
  // The engine refuses schedules and live overrides above it.
  virtual double max_inlet_velocity_m_per_s() const { return 1e300; }
  // Checkpoints: save what this effect needs to continue bitwise (keys prefixed "<name>/").
  // It may also drop caches here (e.g. force a neighbour-list rebuild on the next step) so that
  // the run going on from this point and a run resumed from the checkpoint take identical steps.
  virtual void save_state(EffectState&) {}
  // Called after setup() on a resumed run, with what save_state wrote.
  virtual void load_state(const EffectState&) {}
  // Settings this effect runs with but that are known to misbehave in a measured case: one line
  // each, naming the field, what was seen and what to change (docs/known-limits.md). Not errors.
  virtual std::vector<std::string> warnings() const { return {}; }
  // Accumulated wall time spent in this effect (filled by the engine).
  double wall_seconds = 0;
};

}  // namespace bedlab
