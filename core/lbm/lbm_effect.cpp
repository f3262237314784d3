// "gas:lbm" effect (behaviour described in lbm_effect.h).
#include "lbm/lbm_effect.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/errors.h"
#include "lbm/block_decomposition.h"
#include "lbm/gas_solver.h"
#include "lbm/lbm_params.h"
#include "lbm/units.h"
#include "model/held_force_coupler.h"
#include "scene/scene.h"

namespace bedlab::lbm {
namespace {

UnitInputs unit_inputs(const Scene& sc, const LbmParams& p, double dem_dt) {
  UnitInputs in;
  in.diameter_m = sc.particles.diameter_m;
  in.cells_per_diameter = p.cells_per_diameter;
  in.viscosity_Pa_s = sc.gas.viscosity_Pa_s;
  in.density_kg_per_m3 = sc.gas.density_kg_per_m3;
  in.expected_max_velocity_m_per_s = p.expected_max_velocity_m_per_s;
  in.max_lattice_velocity = p.max_lattice_velocity;
  in.dem_dt_s = dem_dt;
  in.coupling_interval = p.coupling_interval;
  in.collision = p.collision;
  in.open_column = sc.walls.face[2] != "periodic";  // y inlet and outlet (Zou-He), see setup()
  return in;
}

// Whether a column (y inlet and outlet) without gas.lbm.pressure_split gets the split: not yet
// (the time-step study on a moving bed is not complete; docs/known-limits.md).
constexpr bool kSplitColumnsByDefault = false;

class LbmEffect final : public Effect {
 public:
  LbmEffect(const Scene& sc, LbmParams p)
      : p_(p), mach_dt_(mach_limited_dt_s(unit_inputs(sc, p, 1))), w_diameter_(sc.particles.diameter_m),
        moving_(sc.effects.dem) {
    // The lattice's dt is set for U_max = expected_max_velocity; a faster inlet breaks the Mach limit.
    const double u = sc.gas.inlet.max_velocity_m_per_s();
    if (u > p.expected_max_velocity_m_per_s)
      throw InputError("gas.lbm.expected_max_velocity_m_per_s",
                       "= " + format_number(p.expected_max_velocity_m_per_s) +
                           " m/s is below the inlet velocity the schedule reaches (" + format_number(u) +
                           " m/s); allowed [" + format_number(u) + ", " + format_number(kMaxExpectedVelocity_m_per_s) + "] m/s");
  }
  std::string name() const override { return "gas:lbm"; }
  double max_stable_dt_s() const override { return mach_dt_; }
  // A moving bed on a lattice step above the one the time-step study justifies
  // (kMovingBedLatticeVelocity; bench/lbm/timestep, docs/validation.md).
  std::vector<std::string> warnings() const override {
    if (!moving_ || u_.dx_m <= 0 || u_.lattice_velocity_max <= kMovingBedLatticeVelocity) return {};
    return {"gas.lbm.max_lattice_velocity: the lattice velocity is " + format_number(u_.lattice_velocity_max) +
            " (tau " + format_number(u_.tau) + ") on a moving bed; on the quarter Table 1 bed at 8 cells per diameter "
            "0.048 (tau 0.5226) gave a calmer bed than 0.016 (bed height and particle rms speed 2.5-3.9 standard "
            "errors lower) and 0.096 stopped on the gas speed guard, while 0.032 agreed within 2 standard errors "
            "(max_lattice_velocity 0.036 there; docs/validation.md)"};
  }
  static constexpr double kMovingBedLatticeVelocity = 0.04;
  // Live slider: the lattice keeps its Mach limit only up to the velocity it was set up for.
  double max_inlet_velocity_m_per_s() const override { return p_.expected_max_velocity_m_per_s; }

  void setup(World& w) override {
    const Scene& sc = w.scene;
    u_ = derive_units(unit_inputs(sc, p_, w.dt_s));
    LatticeSpec s;
    const double box[3] = {sc.box_m.x, sc.box_m.y, sc.box_m.z};
    int n[3];
    for (int a = 0; a < 3; ++a) n[a] = std::max(3, int(std::lround(box[a] / u_.dx_m)));
    if (p_.outlet_height_m > 0) {
      // The gas lattice ends below the box top; the freeboard above it is plug flow.
      if (p_.outlet_height_m > sc.box_m.y * (1 + 1e-12))
        throw InputError("gas.lbm.outlet_height_m", "= " + format_number(p_.outlet_height_m) +
                                                        " m is above the box top; allowed (0, " +
                                                        format_number(sc.box_m.y) + "] m, or 0 for the box top");
      n[1] = std::max(3, int(std::lround(p_.outlet_height_m / u_.dx_m)));
    }
    s.nx = n[0]; s.nz = n[2];
    const Bc wall = p_.free_slip_walls ? Bc::FreeSlip : Bc::NoSlip;
    for (int f = 0; f < 6; ++f) {
      if (sc.walls.face[f] == "periodic") { s.bc[f] = Bc::Periodic; continue; }
      // The bottom is always the gas inlet and the top the outlet; their wall kind only says
      // what the particles do there ("wall" = distributor plate / mesh, "open" = they leave).
      if (f == 2) { s.bc[f] = Bc::VelocityInlet; continue; }
      if (f == 3) { s.bc[f] = Bc::PressureOutlet; continue; }
      const bool open = sc.walls.face[f] == "open";
      if (!open) { s.bc[f] = wall; continue; }
      if (f == 2) s.bc[f] = Bc::VelocityInlet;
      else if (f == 3) s.bc[f] = Bc::PressureOutlet;
      else if (sc.walls.face[f ^ 1] == "open") s.bc[f] = Bc::Periodic;
      else
        throw InputError(std::string("walls.") + Walls::kNames[f],
                         "gas.lbm needs an open x or z face to be open on both sides (periodic), or a wall");
    }
    s.collision = p_.collision;
    s.tau = u_.tau;
    s.trt_magic = p_.trt_magic;
    // Body force: f_lat = f_SI dx^3 / force_to_si (force per cell per step, rho0 = 1).
    s.body_force = p_.body_force_Pa_per_m * (u_.dx_m * u_.dx_m * u_.dx_m / u_.force_to_si());
    all_periodic_ = true;
    for (int f = 0; f < 6; ++f) all_periodic_ = all_periodic_ && s.bc[f] == Bc::Periodic;
    const bool column = s.bc[2] == Bc::VelocityInlet && s.bc[3] == Bc::PressureOutlet;
    if (p_.pressure_split.value_or(false) && !column)
      throw InputError("gas.lbm.pressure_split",
                       "\"feedback\" needs a column (a gas inlet at y_min and an outlet at y_max; y is periodic here); "
                       "allowed here: \"none\"");
    if (p_.outlet_height_m > 0 && !column)
      throw InputError("gas.lbm.outlet_height_m", "needs a column (gas inlet at y_min, outlet at y_max); allowed here: 0");
    if (p_.inlet_gap_cells.value_or(0) > 0 && !column)
      throw InputError("gas.lbm.inlet_gap_cells", "needs a column (gas inlet at y_min, outlet at y_max); allowed here: 0");
    split_ = p_.pressure_split.value_or(column && kSplitColumnsByDefault);
    // Lattice layers [0, gap_) lie below the particle floor y = 0 (the inlet under the distributor).
    gap_ = column ? p_.inlet_gap_cells.value_or(kInletGapCells) : 0;
    s.ny = n[1] + gap_;
    outlet_top_m_ = n[1] * u_.dx_m;
    trimmed_ = p_.outlet_height_m > 0 && outlet_top_m_ < sc.box_m.y * (1 - 1e-9);
    if (trimmed_) check_below_outlet(w.particles, w.time_s, true);
    solver_ = make_gas_solver(s, p_.single_precision, p_.fraction, p_.psm, split_, layer_load(s, w.particles));
    area_ = sc.box_m.x * sc.box_m.z;
    density_swing_ = bed_density_swing(sc, w.particles);
    first_step_ = w.step;
    held_.clear();
    held_.set_interval(u_.dem_steps_per_lbm_step);
  }

  void add_forces(World& w) override {
    Particles& P = w.particles;
    const std::size_t n = P.n_local;
    if (w.initial_force_pass) {
      // F(t0): forces of the current gas state on the particles where they are now; the lattice
      // does not advance. The first regular step (same w.step) then takes the first LBM step.
      first_step_ = w.step;
      lbm_step(w, false);
    } else if (held_.due(w.step - first_step_, n)) {
      lbm_step(w, true);
    }
    held_.apply(P);
    w.diagnostics["pressure_drop_Pa"] = held_.sum_force_y() / area_;
    w.diagnostics["lbm_tau"] = u_.tau;
    w.diagnostics["lbm_mach"] = u_.mach();
    w.diagnostics["lbm_density_swing"] = density_swing_;
    if (const PressureSplit* ps = solver_->pressure_split()) {
      w.diagnostics["lbm_pressure_ref_Pa"] = u_.pressure_to_si(3 * ps->p_ref(0));
      w.diagnostics["lbm_lattice_density_range"] = ps->lattice_density_range();
    }
    w.diagnostics["lbm_dem_steps_per_lbm_step"] = u_.dem_steps_per_lbm_step;
    w.diagnostics["lbm_peak_gas_lattice_velocity"] = peak_speed_lat_;
    w.diagnostics["lbm_peak_grid_reynolds"] = peak_speed_lat_ / u_.nu_lattice;
    w.diagnostics["lbm_solid_nodes"] = solid_nodes_;
    w.diagnostics["solid_fraction"] = solid_fraction_;
    if (drag_K_) w.diagnostics["drag_K"] = *drag_K_;
    if (drag_K_) w.diagnostics["superficial_velocity_m_per_s"] = superficial_m_per_s_;
  }

  // Checkpoint (keys "gas:lbm/..."): populations, lattice step count, the phase of the coupling
  // interval, the held SI forces/torques, the particles the solid map was last built from (it is
  // rebuilt from them on load) and the diagnostics derived at the last LBM step.
  void save_state(EffectState& st) override {
    if (!solver_) return;
    long long steps = 0;
    solver_->export_state(st["gas:lbm/populations"], steps);
    st["gas:lbm/counters"] = {double(steps), double(first_step_), solid_fraction_, drag_K_ ? 1.0 : 0.0,
                              drag_K_.value_or(0.0), superficial_m_per_s_, peak_speed_lat_};
    held_.save(st["gas:lbm/held_force_torque"]);
    auto& lp = st["gas:lbm/last_particles"];
    lp.clear();
    for (const ParticleState& p : solver_->mapped_particles())
      lp.insert(lp.end(), {p.x.x, p.x.y, p.x.z, p.v.x, p.v.y, p.v.z, p.w.x, p.w.y, p.w.z, p.r});
    if (const PressureSplit* ps = solver_->pressure_split()) ps->export_state(st["gas:lbm/pressure_split"]);
  }

  void load_state(const EffectState& st) override {
    auto get = [&](const char* k) -> const std::vector<double>& {
      auto it = st.find(k);
      if (it == st.end()) throw InputError("checkpoint", std::string("has no \"") + k + "\" (written by gas:lbm)");
      return it->second;
    };
    const auto& c = get("gas:lbm/counters");
    const auto& hf = get("gas:lbm/held_force_torque");
    const auto& lp = get("gas:lbm/last_particles");
    // Counters: 7 (6 in checkpoints written before the peak gas speed was kept; it restarts at 0).
    if ((c.size() != 6 && c.size() != 7) || hf.size() % 6 != 0 || lp.size() % 10 != 0)
      throw InputError("checkpoint", "gas:lbm state has the wrong layout (counters 7, forces 6 per particle, particles 10)");
    try {
      solver_->import_state(get("gas:lbm/populations"), (long long)c[0]);
    } catch (const std::invalid_argument& e) {
      throw InputError("checkpoint", std::string("gas:lbm lattice does not match the scene: ") + e.what());
    }
    first_step_ = (long long)c[1];
    solid_fraction_ = c[2];
    drag_K_.reset();
    if (c[3] != 0) drag_K_ = c[4];
    superficial_m_per_s_ = c[5];
    peak_speed_lat_ = c.size() > 6 ? c[6] : 0.0;
    held_.load(hf);
    parts_.resize(lp.size() / 10);
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      const double* q = &lp[10 * i];
      parts_[i] = {{q[0], q[1], q[2]}, {q[3], q[4], q[5]}, {q[6], q[7], q[8]}, q[9]};
    }
    solver_->remap(parts_);
    refresh_solid_sums();  // the diagnostics of the map, before the next LBM step
    if (split_) {
      try {
        solver_->import_split_state(get("gas:lbm/pressure_split"));
      } catch (const std::invalid_argument& e) {
        throw InputError("checkpoint", std::string("gas:lbm pressure split does not match the scene: ") + e.what());
      }
    }
  }

  void fill_frame(Frame& fr) const override {
    if (!solver_) return;
    const LatticeSpec& s = solver_->spec();
    const double dx = u_.dx_m, vs = u_.velocity_to_si();
    auto slice = std::make_shared<GasSlice>();
    const int kz = s.nz / 2;
    slice->normal_axis = 2; slice->u_axis = 0; slice->v_axis = 1;
    slice->position_m = (kz + 0.5) * dx;
    // The frame covers the box (y >= 0): lattice layers from gap_ up.
    const int ny = s.ny - gap_;
    slice->nu = s.nx; slice->nv = ny;
    slice->du = slice->dv = dx;
    const std::size_t m = std::size_t(s.nx) * ny;
    auto& uy = slice->values["gas_velocity_y_m_per_s"];
    auto& sp = slice->values["gas_speed_m_per_s"];
    auto& pr = slice->values["pressure_Pa"];
    auto& sf = slice->values["solid_fraction"];
    uy.resize(m); sp.resize(m); pr.resize(m);
    std::vector<NodeIndex> at(m);
    for (int v = 0; v < ny; ++v)
      for (int x = 0; x < s.nx; ++x) at[std::size_t(v) * s.nx + x] = {x, v + gap_, kz};
    std::vector<Moments<double>> q;
    solver_->sample(at, q);
    for (std::size_t c = 0; c < m; ++c) {
      uy[c] = float(q[c].uy * vs);
      sp[c] = float(std::sqrt(q[c].ux * q[c].ux + q[c].uy * q[c].uy + q[c].uz * q[c].uz) * vs);
      pr[c] = float(u_.pressure_to_si(q[c].drho) + p_ref_si(at[c].y));
    }
    solver_->plane_solid_fraction(kz, gap_, sf);
    fr.slice = slice;

    auto field = std::make_shared<GasField3D>();
    const double cells = double(s.nx) * ny * s.nz;
    const int st = std::max(1, int(std::ceil(std::cbrt(cells / double(p_.field_max_cells)))));
    field->nx = (s.nx + st - 1) / st; field->ny = (ny + st - 1) / st; field->nz = (s.nz + st - 1) / st;
    field->spacing = {st * dx, st * dx, st * dx};
    field->origin = {0, 0, 0};
    const std::size_t fm = std::size_t(field->nx) * field->ny * field->nz;
    auto& fx = field->values["gas_velocity_x_m_per_s"];
    auto& fy = field->values["gas_velocity_y_m_per_s"];
    auto& fz = field->values["gas_velocity_z_m_per_s"];
    auto& fp = field->values["pressure_Pa"];
    fx.resize(fm); fy.resize(fm); fz.resize(fm); fp.resize(fm);
    std::vector<NodeIndex> fat(fm);
    for (int k = 0; k < field->nz; ++k)
      for (int j = 0; j < field->ny; ++j)
        for (int i = 0; i < field->nx; ++i) {
          // Cell (i, j, k) covers nodes [i st, i st + st); its value is the node nearest its centre.
          fat[(std::size_t(k) * field->ny + j) * field->nx + i] = {std::min(s.nx - 1, i * st + st / 2),
                                                                   gap_ + std::min(ny - 1, j * st + st / 2),
                                                                   std::min(s.nz - 1, k * st + st / 2)};
        }
    std::vector<Moments<double>> fq;
    solver_->sample(fat, fq);
    for (std::size_t c = 0; c < fm; ++c) {
      fx[c] = float(fq[c].ux * vs); fy[c] = float(fq[c].uy * vs); fz[c] = float(fq[c].uz * vs);
      fp[c] = float(u_.pressure_to_si(fq[c].drho) + p_ref_si(fat[c].y));
    }
    fr.field = field;
  }

  // The lattice gas is compressible, p = rho c_s^2 (rho0 = 1): holding a bed up takes a pressure drop
  // of its buoyant weight per cross-section, i.e. a lattice density change of W / (A rho c_s^2). He &
  // Luo's model is incompressible only while that stays << 1; it also sets how slowly the bed's
  // pressure field settles (porous diffusion, time ~ u_lat^2): docs/known-limits.md (LBM-DEM).
  double bed_density_swing(const Scene& sc, const Particles& P) const {
    const double g = std::sqrt(sc.gravity_m_per_s2.x * sc.gravity_m_per_s2.x + sc.gravity_m_per_s2.y * sc.gravity_m_per_s2.y +
                               sc.gravity_m_per_s2.z * sc.gravity_m_per_s2.z);
    const double drho = sc.particles.density_kg_per_m3 - sc.gas.density_kg_per_m3;
    double volume = 0;
    for (std::size_t i = 0; i < P.n_local; ++i) volume += 4.0 / 3 * std::numbers::pi * P.radius[i] * P.radius[i] * P.radius[i];
    return volume * drho * g / area_ / u_.pressure_to_si(1.0);
  }

 private:
  // The x-z-mean pressure at lattice node layer y that the pressure split carries (Pa; 0 unsplit).
  double p_ref_si(int y) const {
    const PressureSplit* ps = solver_->pressure_split();
    return ps ? u_.pressure_to_si(3 * ps->p_ref(y)) : 0.0;
  }

  // Work per lattice layer for the automatic rank grid of a decomposed run (block_decomposition.h).
  std::vector<double> layer_load(const LatticeSpec& s, const Particles& P) const {
    std::vector<double> y(P.n_local), r(P.n_local);
    for (std::size_t i = 0; i < P.n_local; ++i) {
      y[i] = P.pos[i].y / u_.dx_m + gap_;
      r[i] = P.radius[i] / u_.dx_m;
    }
    return lbm::layer_load(s.nx, s.ny, s.nz, y, r);
  }

  // With the outlet below the box top, every particle must stay in the gas: y + r below the
  // outlet node's layer (one cell of gas above it).
  void check_below_outlet(const Particles& P, double t, bool at_setup) const {
    const double limit = outlet_top_m_ - u_.dx_m;
    for (std::size_t i = 0; i < P.n_local; ++i) {
      const double top = P.pos[i].y + P.radius[i];
      if (top <= limit) continue;
      const std::string msg = "particle " + std::to_string(P.id[i]) + " reaches y = " + format_number(top) +
                              " m at t = " + format_number(t) + " s, above the gas lattice's last layer below the outlet (" +
                              format_number(limit) + " m); raise gas.lbm.outlet_height_m (now " +
                              format_number(p_.outlet_height_m) + " m) or set it to 0 (the box top)";
      if (at_setup) throw InputError("gas.lbm.outlet_height_m", msg);
      throw NumericalError("gas:lbm: " + msg);
    }
  }

  // A particle that crosses a whole cell per LBM step has left everything the coupling assumes (a
  // solid map that moves by a fraction of a cell, a Mach number well below 1): the coupled gas has
  // diverged, as it did on the half Table 1 bed with free-slip walls (docs/known-limits.md). Stops the
  // run naming the particle, instead of letting it fly to the outlet check.
  void check_particle_speeds(const Particles& P, double t) const {
    constexpr double kCellsPerStep = 1;
    const double vmax = kCellsPerStep * u_.velocity_to_si();
    for (std::size_t i = 0; i < P.n_local; ++i) {
      const double v = norm(P.vel[i]);
      if (v <= vmax) continue;
      throw NumericalError("gas:lbm: particle " + std::to_string(P.id[i]) + " moves at " + format_number(v) +
                           " m/s at t = " + format_number(t) + " s (y = " + format_number(P.pos[i].y) +
                           " m), more than one lattice cell per LBM step (" + format_number(vmax) +
                           " m/s): the coupled gas diverged there; lower "
                           "gas.lbm.max_lattice_velocity or raise gas.lbm.cells_per_diameter (or "
                           "gas.lbm.expected_max_velocity_m_per_s if particles are meant to move this fast)");
    }
  }

  // The gas's peak speed (units.h: kMaxGasLatticeSpeed, kDivergentGridReynolds*): kept for the
  // summary, and past either limit the run stops naming the node, both numbers and the fields to change.
  void check_gas_speed(double t) {
    const double u = solver_->max_speed();  // the node is looked up only when a limit is passed
    peak_speed_lat_ = std::max(peak_speed_lat_, u);
    const bool bgk = p_.collision == Collision::BGK;
    const double re = u / u_.nu_lattice, re_lim = bgk ? kDivergentGridReynoldsBgk : kDivergentGridReynoldsTrt;
    if (u <= kMaxGasLatticeSpeed && re <= re_lim && std::isfinite(u)) return;
    std::size_t c = 0;
    solver_->max_speed(&c);
    const LatticeSpec& s = solver_->spec();
    const std::size_t nxy = std::size_t(s.nx) * s.ny;
    const double dx = u_.dx_m;
    const int x = int(c % std::size_t(s.nx)), y = int(c / std::size_t(s.nx) % std::size_t(s.ny)), z = int(c / nxy);
    const bool mach = !(u <= kMaxGasLatticeSpeed);
    throw NumericalError(
        "gas:lbm: the gas reaches " + format_number(u * u_.velocity_to_si()) + " m/s at (" + format_number((x + 0.5) * dx) +
        ", " + format_number((y - gap_ + 0.5) * dx) + ", " + format_number((z + 0.5) * dx) + ") m at t = " + format_number(t) +
        " s: lattice speed " + format_number(u) + " (limit " + format_number(kMaxGasLatticeSpeed) +
        "), grid Reynolds number u dx/nu = " + format_number(re) + " (limit " + format_number(re_lim) + " for \"" +
        (bgk ? "bgk" : "trt") + "\"); the lattice gas diverges past these. " +
        (mach ? "Lower gas.lbm.max_lattice_velocity (now " + format_number(p_.max_lattice_velocity) +
                    ") or raise gas.lbm.expected_max_velocity_m_per_s (now " +
                    format_number(p_.expected_max_velocity_m_per_s) + " m/s)"
              : std::string("Raise gas.lbm.cells_per_diameter (now ") + format_number(p_.cells_per_diameter) + ")" +
                    (bgk ? " or use gas.lbm.collision \"trt\"" : "") +
                    "; a smaller time step does not lower u dx/nu"));
  }

  void lbm_step(World& w, bool advance) {
    const Particles& P = w.particles;
    const std::size_t n = P.n_local;
    check_particle_speeds(P, w.time_s);
    if (trimmed_) check_below_outlet(P, w.time_s, false);
    const double inv_dx = 1 / u_.dx_m, vl = u_.dt_s / u_.dx_m;
    parts_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      parts_[i] = {P.pos[i] * inv_dx + Vec3{0, double(gap_), 0}, P.vel[i] * vl, P.omega[i] * u_.dt_s, P.radius[i] * inv_dx};
    const Vec3 u_in{0, w.inlet_velocity_m_per_s * vl, 0};
    if (advance) solver_->advance(parts_, u_in, f_lat_, t_lat_);
    else solver_->probe_forces(parts_, u_in, f_lat_, t_lat_);
    if (advance && solver_->steps_done() % kGasSpeedCheckSteps == 0) check_gas_speed(w.time_s);
    update_fraction_and_drag();
    held_.resize(n);
    std::vector<Vec3>&hf = held_.force(), &ht = held_.torque();
    const double fs = u_.force_to_si(), ts = u_.torque_to_si();
    for (std::size_t i = 0; i < n; ++i) {
      hf[i] = f_lat_[i] * fs;
      ht[i] = t_lat_[i] * ts;
      if (!std::isfinite(hf[i].x + hf[i].y + hf[i].z))
        throw NumericalError("gas:lbm: fluid force on particle " + std::to_string(P.id[i]) + " is not finite at t = " +
                             std::to_string(w.time_s) + " s (tau " + std::to_string(u_.tau) +
                             "); try a finer lattice, collision \"trt\" or a lower max_lattice_velocity");
    }
    const LatticeSpec& s = solver_->spec();
    Moments<double> c = solver_->macroscopic(s.nx / 2, s.ny / 2, s.nz / 2);
    if (!std::isfinite(c.drho + c.ux + c.uy + c.uz))
      throw NumericalError("gas:lbm: gas velocity is not finite at the box centre at t = " + std::to_string(w.time_s) + " s");
  }

  // Solid fraction of the lattice (sum of eps over all nodes / nodes) and, in a fully periodic box
  // driven by a body force g, the dimensionless drag K = F / (6 pi mu a U) per particle (the
  // Zick & Homsy 1982 definition): F = hydrodynamic force + g sum B (the body force acting through
  // the solid term; = g V_box / n at steady state), a the nominal radius, U the superficial velocity
  // (mean of u over all nodes, particles at rest) along g.
  // The sums over the solid nodes are redone only when the map was rebuilt.
  void update_fraction_and_drag() {
    const LatticeSpec& s = solver_->spec();
    refresh_solid_sums();
    const double bsum = bsum_;
    const double g = norm(s.body_force);
    if (!all_periodic_ || g <= 0 || f_lat_.empty()) return;
    const Vec3 e = s.body_force * (1 / g);
    Vec3 fsum;
    for (const Vec3& f : f_lat_) fsum += f;
    const Vec3 um = solver_->mean_velocity();
    const double U = dot(um, e), F = (dot(fsum, e) + g * bsum) / double(f_lat_.size());
    const double a = 0.5 * w_diameter_ / u_.dx_m;
    superficial_m_per_s_ = U * u_.velocity_to_si();
    drag_K_ = std::abs(U) > 0 ? F / (6 * std::numbers::pi * u_.nu_lattice * a * U) : 0.0;
  }

  // The sums over the solid nodes (count, B, eps) of the current map, when it changed.
  void refresh_solid_sums() {
    if (solver_->map_count() == summed_map_) return;
    const LatticeSpec& s = solver_->spec();
    summed_map_ = solver_->map_count();
    const SolidSums sums = solver_->solid_sums(p_.psm.weighting);
    solid_nodes_ = sums.nodes;
    bsum_ = sums.b;
    const double ncell = double(s.nx) * (s.ny - gap_) * s.nz;  // the box's nodes (y >= 0)
    solid_fraction_ = sums.eps / ncell;
  }

  LbmParams p_;
  double mach_dt_;
  bool all_periodic_ = false;
  double solid_fraction_ = 0, superficial_m_per_s_ = 0, w_diameter_ = 0;
  double bsum_ = 0;            // sum of B over the solid nodes of map number summed_map_
  double solid_nodes_ = 0;     // their count
  long long summed_map_ = -1;
  double peak_speed_lat_ = 0;  // largest gas lattice speed seen by check_gas_speed
  bool moving_ = true;         // effects.dem: the particles move
  std::optional<double> drag_K_;
  Units u_;
  std::unique_ptr<GasSolver> solver_;
  std::vector<ParticleState> parts_;
  std::vector<Vec3> f_lat_, t_lat_;
  HeldForceCoupler held_{true};  // SI force and torque of the last LBM step, held between LBM steps
  double density_swing_ = 0;
  double area_ = 1;
  bool split_ = false, trimmed_ = false;
  int gap_ = 0;  // lattice layers below the particle floor (gas.lbm.inlet_gap_cells)
  double outlet_top_m_ = 0;
  long long first_step_ = 0;
};

}  // namespace

EffectEntry gas_entry() {
  EffectEntry e;
  e.name = "gas:lbm";
  e.summary = "lattice Boltzmann gas (D3Q19, He-Luo incompressible) coupled by Noble-Torczynski partially saturated cells";
  e.wanted = [](const Scene& sc, std::string& why) {
    bool on = sc.gas.model == GasModel::Lbm;
    why = on ? "gas.model is \"lbm\"" : "gas.model is \"" + std::string(gas_model_name(sc.gas.model)) + "\", not \"lbm\"";
    return on;
  };
  e.make = [](const Scene& sc, const EffectPlanList&) -> std::unique_ptr<Effect> {
    LbmParams p = parse_lbm_params(sc.gas.lbm, sc.gas.inlet.max_velocity_m_per_s());
    return std::make_unique<LbmEffect>(sc, p);
  };
  return e;
}

void register_effects(EffectRegistry& r) { r.add(gas_entry()); }

}  // namespace bedlab::lbm
