// The "gas:cfd" effect: the CFD-DEM gas of the seed paper (Tsuji et al. 1993 with the
// Anderson & Jackson model A equations, SIMPLE on a staggered grid, Beetstra drag by default).
//
// Coupling (add_forces, every DEM step): on every k-th call (k = dem_substeps) it maps the
// particles to the cell void fraction, linearises their drag, advances the gas one implicit
// fluid step dt_f = k * dt_DEM (SIMPLE to tolerance; continuity includes d(eps)/dt) and
// computes the fluid force on each particle; those forces are held and added on all k DEM
// steps of the fluid step (model/held_force_coupler.h). Frozen particles (inv_mass 0) get forces too, so a fixed bed's
// pressure drop is measurable.
//
// Diagnostics (world.diagnostics):
//   pressure_drop_Pa         p(y = 0) - p(top): cross-section mean of the inlet-plane pressure
//                            (the bottom cells' gradient continued to y = 0, face_interp.h) minus
//                            the outlet pressure (0); dynamic pressure (gas head removed).
//   fluid_force_per_area_Pa  sum over particles of the vertical drag + pressure-gradient force
//                            (hydrostatic buoyancy excluded) / (box width * thickness); equals
//                            (bed weight - buoyancy) / area in a fluidised bed.
//   mean_void_fraction       solid-volume-weighted mean cell void fraction, sum eps (1-eps) / sum (1-eps)
//                            (the void fraction the average particle sees; 1 without particles).
//   gas_simple_iterations, gas_simple_converged (0/1), gas_mass_residual (max relative cell
//   imbalance after the last correction), gas_clamped_cells, gas_courant, gas_fluid_dt_s,
//   gas_solver_wall_s, gas_coupling_wall_s (accumulated wall time of the gas and the coupling).
#pragma once
#include <memory>
#include <vector>

#include "cfd/cfd_params.h"
#include "cfd/coupling.h"
#include "cfd/drag_law.h"
#include "cfd/gas_state.h"
#include "cfd/simple_solver.h"
#include "model/effect.h"
#include "model/held_force_coupler.h"

namespace bedlab::cfd {

// Cells per axis from gas.cfd (explicit cells, or floor(L / (cell_size_diameters d))); checks
// that cells hold at least one largest particle and that ny >= 2. Throws InputError.
Grid make_grid(const Scene& scene, const CfdParams& params);

class CfdGasEffect : public Effect {
 public:
  CfdGasEffect(const Scene& scene, CfdParams params, std::unique_ptr<DragLaw> drag);
  std::string name() const override { return "gas:cfd"; }
  void setup(World& w) override;
  void add_forces(World& w) override;
  void fill_frame(Frame& f) const override;
  // With gas.cfd.fluid_dt_s set, the DEM step must not exceed it.
  double max_stable_dt_s() const override;
  // The Courant limit of check_stability on a live U (GUI slider): h_min eps_min / dt_f, known
  // once setup() has fixed the fluid step (before: no cap).
  double max_inlet_velocity_m_per_s() const override;
  // Checkpoint, one named key per quantity (a resumed run continues bitwise):
  //   gas:cfd/velocity_0..2 (face velocities), gas:cfd/pressure, gas:cfd/void_fraction (of the
  //   last fluid step: the next step's eps_old), gas:cfd/held_forces (3 per particle),
  //   gas:cfd/dem_steps_since_setup (coupling phase), gas:cfd/dem_substeps (must match the
  //   scene), and the last fluid step's report: gas:cfd/clamped_cells, simple_iterations,
  //   simple_converged, simple_residual_predicted, simple_residual_corrected, drag_sum_N,
  //   pressure_force_sum_N, buoyancy_sum_N (3 each), coupled_solid_volume_m3,
  //   coupled_particles, inlet_superficial_m_per_s.
  void save_state(EffectState& st) override;
  void load_state(const EffectState& st) override;
  // A bed fewer than kMinCellsAcrossWithCentredBox cells wide with the centred-box drag void
  // fraction: such beds froze into motionless slabs near U_mf (docs/known-limits.md).
  std::vector<std::string> warnings() const override;
  static constexpr int kMinCellsAcrossWithCentredBox = 10;

  // For the engine's fused DEM step: on a DEM step that takes no fluid step, the held forces
  // the step adds to particles.force (the engine adds them inside its parallel region and
  // calls held_step() instead of add_forces()); nullptr on a fluid step or the initial pass.
  const Vec3* held_forces_without_fluid_step(const World& w) const {
    if (w.initial_force_pass || coupler_.due(calls_, w.particles.n_local)) return nullptr;
    return coupler_.force().data();
  }
  void held_step() { ++calls_; }  // add_forces() less the addition of the held forces
  // The steps from this one on that take no fluid step (0 on a fluid step), whose held forces
  // held_forces_without_fluid_step() gives; held_steps(n) is n held_step() calls.
  long held_steps_ahead(const World& w) const {
    if (!held_forces_without_fluid_step(w)) return 0;
    return static_cast<long>(coupler_.interval() - calls_ % coupler_.interval());
  }
  void held_steps(long n) { calls_ += n; }

  const GasState& state() const { return state_; }
  const CfdParams& params() const { return params_; }
  const DragLaw& drag() const { return *drag_; }
  int dem_substeps() const { return static_cast<int>(coupler_.interval()); }
  double fluid_dt_s() const { return fluid_dt_; }
  const SimpleReport& last_report() const { return report_; }
  const CouplingSums& last_sums() const { return sums_; }
  const std::vector<Vec3>& held_forces() const { return coupler_.force(); }
  double pressure_drop_Pa() const;
  // Per-cell continuity residual of the last fluid step, kg/s, and its reference flow.
  std::vector<double> mass_imbalance_kg_per_s() const;
  double reference_mass_flow_kg_per_s() const { return solver_.flux_scale(state_); }

 private:
  void resolve_time_step(const World& w);
  void check_stability(const World& w) const;
  void fluid_step(World& w);
  void write_diagnostics(World& w) const;

  CfdParams params_;
  Vec3 box_;
  double u_schedule_max_;  // largest U the inlet schedule asks for, m/s
  double rho_ = 0, mu_ = 0;
  std::unique_ptr<DragLaw> drag_;
  Mapping mapping_;
  Grid grid_;
  GasState state_;
  SimpleSolver solver_;
  Coupling coupling_;
  HeldForceCoupler coupler_;  // the particle forces of the last fluid step, held for k DEM steps
  SimpleReport report_;
  CouplingSums sums_;
  int clamped_ = 0;
  double fluid_dt_ = 0;
  long long calls_ = 0;
  double gas_wall_s_ = 0, coupling_wall_s_ = 0;
};

}  // namespace bedlab::cfd
