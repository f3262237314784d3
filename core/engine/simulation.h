// The engine: owns the particles and the built effects and advances them step by step.
// Not thread-aware itself; ui/ runs it in a solver thread and publishes its frames.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "model/particles.h"
#include "model/effect.h"
#include "model/effect_registry.h"
#include "model/frame.h"
#include "scene/scene.h"

namespace bedlab {

namespace cfd {
class CfdGasEffect;
}
namespace dem_mpi {
class DecomposedDem;
}

class Simulation {
 public:
  // Builds particles (initial packing) and the effects the scene calls for.
  // Throws InputError for an invalid scene or a dt above an effect's stable limit.
  explicit Simulation(Scene scene);
  // Resume: start from these particles (a checkpoint) instead of the scene's packing.
  Simulation(Scene scene, const Particles& initial);
  ~Simulation();

  void step();                       // one DEM step
  // n DEM steps, as n step() calls bit for bit; a DEM with no gas, or with a CFD gas between
  // its fluid steps, makes them several to one parallel region (ContactEffect::fused_steps).
  void steps(long n);
  void advance_to(double t_s);       // steps until time() >= t_s
  // The particles and diagnostics; with gas_fields also each effect's gas slice and 3-D field
  // (fill_frame), which a time-series sample does not need.
  Frame make_frame(bool gas_fields = true) const;

  double time_s() const { return time_; }
  long long step_count() const { return step_; }
  double dt_s() const { return dt_; }
  // Live override of U (GUI slider); nullopt returns to the scene's schedule.
  void set_inlet_velocity(std::optional<double> u_m_per_s);
  // The live-U bound: kMaxInletVelocity_m_per_s (scene/inlet_schedule.h), or lower where a built
  // effect caps it (Effect::max_inlet_velocity_m_per_s).
  double max_inlet_velocity_m_per_s() const;
  double inlet_velocity_m_per_s() const;

  const Scene& scene() const { return scene_; }
  // This rank's particles: all of them, or with a decomposed DEM the owned ones [0, n_local)
  // followed by ghosts.
  Particles& particles() {
    sync_particles(true);
    return particles_;
  }
  const Particles& particles() const {
    sync_particles(false);
    return particles_;
  }
  // The particles the outputs write, the same as one rank's: particles(), or with a decomposed
  // DEM every rank's owned particles by id on rank 0 (other ranks: none). Collective then.
  const Particles& output_particles() const;
  // Particles in the run over all ranks.
  std::size_t particle_count() const;
  // The decomposed DEM, or nullptr when every rank steps every particle (dem_mpi/decomposed_dem.h).
  const dem_mpi::DecomposedDem* decomposed_dem() const { return ddem_.get(); }
  dem_mpi::DecomposedDem* decomposed_dem() { return ddem_.get(); }
  const EffectPlanList& plan() const { return plan_; }
  // Every built effect's warnings() (Effect::warnings): settings known to misbehave.
  std::vector<std::string> warnings() const;
  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  const std::map<std::string, double>& diagnostics() const;
  // Restore state from a saved snapshot (forces are re-evaluated before the next step).
  void restore(const Particles& p, double time_s, long long step);
  // Restore a checkpoint exactly: particles incl. the forces F(t) they were saved with, and the
  // effects' state. Continuing then repeats the uninterrupted run bitwise (fixed thread count).
  void restore_checkpoint(const Particles& p, double time_s, long long step, const EffectState& state);
  // Collect every effect's state for a checkpoint (see Effect::save_state).
  EffectState save_state();

 private:
  void init();                // effects, dt checks, world; after particles_ are in place
  void compute_forces();      // zero forces, then every effect's add_forces (timed)
  void check_finite() const;  // NaN/Inf watchdog: throws NumericalError naming field, particle, time
  void step_fused();          // step() when fused_ (gravity, contacts, walls in one region)
  void step_decomposed();     // step() with a decomposed DEM (simulation_decomposed.cpp)
  void check_finite_all() const;  // check_finite() over the ranks of a decomposed DEM
  // The contacts' resident state (ContactEffect::allow_resident) written into particles_
  // before they are read; `will_write`: they may be changed too, so it is gathered again.
  void sync_particles(bool will_write) const;
  Scene scene_;
  mutable Particles particles_;  // (mutable: brought up to date by reads, sync_particles)
  EffectPlanList plan_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::unique_ptr<World> world_;  // handed to the effects every step; holds their diagnostics
  std::map<std::string, double> diagnostics_;
  std::optional<double> u_override_;
  double time_ = 0, dt_ = 0;
  long long step_ = 0;
  bool rotation_ = true;
  bool forces_valid_ = false;  // F(t) of the current state has been evaluated
  // The fused DEM step (ContactEffect::attach_fused): the DEM effects at the head of the list
  // run inside the contacts' parallel region; `others_` (gas models) follow as usual.
  Effect* fused_ = nullptr;  // the contacts effect (its wall_seconds holds the fused step's)
  std::vector<Effect*> others_;
  cfd::CfdGasEffect* cfd_ = nullptr;  // others_ is this gas alone: its held forces go in the region
  std::unique_ptr<dem_mpi::DecomposedDem> ddem_;  // DEM-only scenes under mpirun (nullptr: replicated)
  mutable Particles gathered_;         // output_particles() of step gathered_step_
  mutable long long gathered_step_ = -1;
};

}  // namespace bedlab
