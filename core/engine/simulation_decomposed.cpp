// Simulation's step and outputs with a decomposed DEM (dem_mpi/decomposed_dem.h).
#include <chrono>
#include <string>

#include "common/errors.h"
#include "dem/contact_effect.h"
#include "dem/integrator.h"
#include "dem_mpi/decomposed_dem.h"
#include "engine/simulation.h"
#include "parallel/comm.h"

namespace bedlab {

void Simulation::step_decomposed() {
  using clock = std::chrono::steady_clock;
  World& w = *world_;
  auto* contacts = static_cast<dem::ContactEffect*>(fused_);
  auto t0 = clock::now();
  if (!forces_valid_) {  // F(t0) for the first half kick (the ghosts hold their owners' state)
    w.initial_force_pass = true;
    contacts->fused_step(w, false, false);
    w.initial_force_pass = false;
    forces_valid_ = true;
  }
  // The owned particles' first half kick and drift (the fused step's arithmetic), then the
  // ghosts follow (or all ranks rebuild), then forces at the new positions and the second kick.
  // (A non-finite state of the last step stops every rank here, or at the next output.)
  dem::kick_drift(particles_, dt_, rotation_);
  if (!ddem_->after_drift(particles_)) check_finite_all();
  ddem_->end_step(contacts->fused_step(w, false, true));
  fused_->wall_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  ++step_;
  time_ = step_ * dt_;
}

void Simulation::check_finite_all() const {
  // Every rank throws (the driver's outputs after a failure are collective); the rank holding
  // the particle names it.
  check_finite();
  throw NumericalError("non-finite or overflowed particle state on another rank at t = " + std::to_string(time_) + " s (step " +
                       std::to_string(step_) + ")");
}

const Particles& Simulation::output_particles() const {
  if (!ddem_) return particles();
  if (gathered_step_ != step_) {
    if (!ddem_->all_finite()) check_finite_all();
    gathered_ = ddem_->gather(particles_, false);
    gathered_step_ = step_;
  }
  return gathered_;
}

std::size_t Simulation::particle_count() const { return ddem_ ? ddem_->global_count() : particles_.n_local; }

}  // namespace bedlab
