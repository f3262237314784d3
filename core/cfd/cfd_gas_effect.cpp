#include "cfd/cfd_gas_effect.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "cfd/face_interp.h"
#include "common/errors.h"
#include "scene/scene.h"

namespace bedlab::cfd {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

std::vector<std::string> CfdGasEffect::warnings() const {
  std::vector<std::string> w;
  if (params_.particle_void_fraction == "centred_box" && grid_.n[0] < kMinCellsAcrossWithCentredBox)
    w.push_back("gas.cfd.particle_void_fraction: the bed is " + std::to_string(grid_.n[0]) +
                " gas cells wide; with \"centred_box\" beds this narrow (5 cells: the half Table 1 bed, the "
                "KeepsMoving test bed) froze into motionless slabs at 1.1-1.3 U_mf, while the Table 1 width (10 "
                "cells) bubbles; \"paired_box\" keeps them moving (docs/known-limits.md)");
  return w;
}

Grid make_grid(const Scene& scene, const CfdParams& params) {
  Grid g;
  const double d = scene.particles.diameter_m;
  const double dmax = d * (scene.particles.sizes.kind == "mono" ? 1.0 : scene.particles.sizes.max_factor);
  const char* field = params.cells[0] > 0 ? "gas.cfd.cells" : "gas.cfd.cell_size_diameters";
  for (int a = 0; a < 3; ++a) {
    const double L = scene.box_m[a];
    g.n[a] = params.cells[a] > 0 ? params.cells[a]
                                 : std::max(1, static_cast<int>(std::floor(L / (params.cell_size_diameters * d) + 1e-9)));
    g.h[a] = L / g.n[a];
    if (g.h[a] < dmax) {
      std::ostringstream m;
      m << "gives cells of " << g.h[a] << " m along axis " << a << ", smaller than the largest particle (" << dmax
        << " m); CFD-DEM cells must hold whole particles (use at most " << static_cast<int>(L / dmax) << " cells)";
      throw InputError(field, m.str());
    }
  }
  if (g.n[1] < 2)
    throw InputError(field, "gives " + std::to_string(g.n[1]) + " cell in y; at least 2 are needed");
  return g;
}

CfdGasEffect::CfdGasEffect(const Scene& scene, CfdParams params, std::unique_ptr<DragLaw> drag)
    : params_(std::move(params)),
      box_(scene.box_m),
      u_schedule_max_(scene.gas.inlet.max_velocity_m_per_s()),
      drag_(std::move(drag)),
      mapping_(mapping_from_name(params_.mapping)),
      grid_(make_grid(scene, params_)),
      solver_(grid_, scene.gas.density_kg_per_m3, scene.gas.viscosity_Pa_s, params_.simple),
      coupling_(scene.gas.density_kg_per_m3, scene.gas.viscosity_Pa_s, scene.gravity_m_per_s2, scene.effects.gravity) {
  rho_ = scene.gas.density_kg_per_m3;
  mu_ = scene.gas.viscosity_Pa_s;
  state_.resize(grid_);
  coupling_.set_particle_void_fraction(particle_void_fraction_from_name(params_.particle_void_fraction), grid_,
                                       0.5 * scene.particles.diameter_m);
}

double CfdGasEffect::max_stable_dt_s() const { return params_.fluid_dt_s > 0 ? params_.fluid_dt_s : 1e300; }

double CfdGasEffect::max_inlet_velocity_m_per_s() const {
  if (!(fluid_dt_ > 0)) return 1e300;
  const double h_min = *std::min_element(grid_.h.begin(), grid_.h.end());
  return h_min * params_.min_void_fraction / fluid_dt_;
}

void CfdGasEffect::resolve_time_step(const World& w) {
  const double dt = w.dt_s;
  if (!(dt > 0)) throw InputError("run.dt_s", "gas:cfd needs a positive DEM time step");
  if (params_.fluid_dt_s > 0)
    coupler_.set_interval(std::max(1LL, std::llround(params_.fluid_dt_s / dt)));
  else if (params_.dem_substeps > 0)
    coupler_.set_interval(params_.dem_substeps);
  else
    coupler_.set_interval(std::max(1, static_cast<int>(std::floor(kDefaultFluidDt_s / dt + 1e-9))));
  fluid_dt_ = dem_substeps() * dt;
}

// Two limits of the explicit, held-force coupling with the implicit gas:
//  - Courant number (U_max / eps_min) dt_f / h_min <= 1: the gas and the void fraction field
//    move less than a cell per fluid step (the implicit gas is stable beyond, but the lagged
//    void fraction and drag are not accurate).
//  - dt_f <= 0.1 tau_p, tau_p = m / beta_p at eps_min and Re = 0 for the smallest free particle:
//    forces held over dt_f are explicit in the particle velocity (stable below 2 tau_p).
// The default dt_f (<= 1e-4 s) gives 0.06 and ~1e-3 of these limits for Table 1.
void CfdGasEffect::check_stability(const World& w) const {
  const char* field = params_.dem_substeps > 0 ? "gas.cfd.dem_substeps" : "gas.cfd.fluid_dt_s";
  const double u_max = std::max(u_schedule_max_, std::abs(w.inlet_velocity_m_per_s));
  const double h_min = *std::min_element(grid_.h.begin(), grid_.h.end());
  const double courant = u_max / params_.min_void_fraction * fluid_dt_ / h_min;
  if (courant > 1.0) {
    std::ostringstream m;
    m << "gives a fluid step of " << fluid_dt_ << " s with Courant number " << courant << " > 1 at U = " << u_max
      << " m/s; use a fluid step <= " << h_min * params_.min_void_fraction / std::max(u_max, 1e-12) << " s";
    throw InputError(field, m.str());
  }
  const Particles& p = w.particles;
  double tau_min = 1e300;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    if (p.inv_mass[i] <= 0) continue;
    DragInput in;
    in.eps = params_.min_void_fraction;
    in.d = 2 * p.radius[i];
    in.rho = rho_;
    in.mu = mu_;
    in.d_mean = in.d;
    tau_min = std::min(tau_min, p.mass[i] / drag_->coefficient(in));
  }
  if (fluid_dt_ > 0.1 * tau_min) {
    std::ostringstream m;
    m << "gives a fluid step of " << fluid_dt_ << " s, above 0.1 of the particle drag relaxation time " << tau_min
      << " s; use a fluid step <= " << 0.1 * tau_min << " s";
    throw InputError(field, m.str());
  }
}

void CfdGasEffect::setup(World& w) {
  resolve_time_step(w);
  const Particles& p = w.particles;
  double d2 = 0, d3 = 0, dmax = 0;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const double d = 2 * p.radius[i];
    d2 += d * d;
    d3 += d * d * d;
    dmax = std::max(dmax, d);
  }
  for (int a = 0; a < 3; ++a)
    if (grid_.h[a] < dmax)
      throw InputError(params_.cells[0] > 0 ? "gas.cfd.cells" : "gas.cfd.cell_size_diameters",
                       "gives cells smaller than the largest particle (" + format_number(dmax) + " m)");
  coupling_.set_mean_diameter(d2 > 0 ? d3 / d2 : 0.0);
  check_stability(w);
  state_.resize(grid_);
  clamped_ = coupling_.map(mapping_, params_.min_void_fraction, p, state_);
  state_.eps_old = state_.eps;
  // Start from plug flow eps v = U (the first fluid step finds the pressure).
  const double U = w.inlet_velocity_m_per_s;
  for (int f = 0; f < grid_.faces(1); ++f) state_.vel[1][f] = U / state_.face_eps(1, f);
  state_.inlet_superficial_m_per_s = U;
  coupler_.reset(p.n_local);
  calls_ = 0;
  write_diagnostics(w);  // the t = 0 frame (before the first force pass) carries the gas keys too
}

void CfdGasEffect::fluid_step(World& w) {
  const Particles& p = w.particles;
  auto t0 = Clock::now();
  std::swap(state_.eps_old, state_.eps);
  clamped_ = coupling_.map(mapping_, params_.min_void_fraction, p, state_);
  coupling_.drag_sources(*drag_, p, state_);
  coupling_wall_s_ += seconds_since(t0);
  t0 = Clock::now();
  state_.inlet_superficial_m_per_s = w.inlet_velocity_m_per_s;
  report_ = solver_.step(state_, fluid_dt_);
  gas_wall_s_ += seconds_since(t0);
  t0 = Clock::now();
  sums_ = coupling_.particle_forces(*drag_, p, state_, coupler_.force());
  const Vec3 tot = sums_.drag + sums_.pressure;
  if (!std::isfinite(tot.x + tot.y + tot.z)) {
    std::ostringstream m;
    m << "gas:cfd: non-finite fluid force on the particles at t = " << w.time_s << " s (step " << w.step << ")";
    throw NumericalError(m.str());
  }
  coupling_wall_s_ += seconds_since(t0);
}

void CfdGasEffect::add_forces(World& w) {
  Particles& p = w.particles;
  if (w.initial_force_pass) {
    // F(t0) for the first half kick: the forces of the present gas state on the particles where
    // they are now; the gas does not advance and the coupling counter does not move, so the
    // first regular step takes the first fluid step.
    clamped_ = coupling_.map(mapping_, params_.min_void_fraction, p, state_);
    state_.eps_old = state_.eps;
    coupling_.drag_sources(*drag_, p, state_);
    sums_ = coupling_.particle_forces(*drag_, p, state_, coupler_.force());
    coupler_.apply(p);
    write_diagnostics(w);
    return;
  }
  if (coupler_.due(calls_, p.n_local)) {
    fluid_step(w);
    write_diagnostics(w);  // they change only when the gas advances; world.diagnostics keeps them
  }
  coupler_.apply(p);
  ++calls_;
}

namespace {
// Checkpoint keys of the gas:cfd effect (each one value unless noted).
constexpr const char* kKeyCalls = "gas:cfd/dem_steps_since_setup";        // coupling phase: DEM steps taken
constexpr const char* kKeySubsteps = "gas:cfd/dem_substeps";              // DEM steps per fluid step
constexpr const char* kKeyClamped = "gas:cfd/clamped_cells";
constexpr const char* kKeyIterations = "gas:cfd/simple_iterations";
constexpr const char* kKeyConverged = "gas:cfd/simple_converged";         // 0 / 1
constexpr const char* kKeyResPredicted = "gas:cfd/simple_residual_predicted";
constexpr const char* kKeyResCorrected = "gas:cfd/simple_residual_corrected";
constexpr const char* kKeyDrag = "gas:cfd/drag_sum_N";                    // 3 values
constexpr const char* kKeyPressure = "gas:cfd/pressure_force_sum_N";      // 3 values
constexpr const char* kKeyBuoyancy = "gas:cfd/buoyancy_sum_N";            // 3 values
constexpr const char* kKeySolidVolume = "gas:cfd/coupled_solid_volume_m3";
constexpr const char* kKeyCoupled = "gas:cfd/coupled_particles";
constexpr const char* kKeyInlet = "gas:cfd/inlet_superficial_m_per_s";
}  // namespace

void CfdGasEffect::save_state(EffectState& st) {
  for (int a = 0; a < 3; ++a) st["gas:cfd/velocity_" + std::to_string(a)] = state_.vel[a];
  st["gas:cfd/pressure"] = state_.p;
  st["gas:cfd/void_fraction"] = state_.eps;
  coupler_.save(st["gas:cfd/held_forces"]);
  st[kKeyCalls] = {double(calls_)};
  st[kKeySubsteps] = {double(dem_substeps())};
  st[kKeyClamped] = {double(clamped_)};
  st[kKeyIterations] = {double(report_.iterations)};
  st[kKeyConverged] = {report_.converged ? 1.0 : 0.0};
  st[kKeyResPredicted] = {report_.residual_predicted};
  st[kKeyResCorrected] = {report_.residual_corrected};
  st[kKeyDrag] = {sums_.drag.x, sums_.drag.y, sums_.drag.z};
  st[kKeyPressure] = {sums_.pressure.x, sums_.pressure.y, sums_.pressure.z};
  st[kKeyBuoyancy] = {sums_.buoyancy.x, sums_.buoyancy.y, sums_.buoyancy.z};
  st[kKeySolidVolume] = {sums_.solid_volume};
  st[kKeyCoupled] = {double(sums_.coupled)};
  st[kKeyInlet] = {state_.inlet_superficial_m_per_s};
}

void CfdGasEffect::load_state(const EffectState& st) {
  auto get = [&](const std::string& k, std::size_t size) -> const std::vector<double>& {
    auto it = st.find(k);
    if (it == st.end()) throw InputError("checkpoint", "has no \"" + k + "\" (written by gas:cfd)");
    if (it->second.size() != size)
      throw InputError("checkpoint", "\"" + k + "\" has " + std::to_string(it->second.size()) + " values, gas:cfd needs " +
                                         std::to_string(size) + " for this scene");
    return it->second;
  };
  auto scalar = [&](const char* k) { return get(k, 1)[0]; };
  auto vec3 = [&](const char* k) {
    const auto& v = get(k, 3);
    return Vec3{v[0], v[1], v[2]};
  };
  const int substeps = static_cast<int>(scalar(kKeySubsteps));
  if (substeps != dem_substeps())
    throw InputError("checkpoint", std::string("\"") + kKeySubsteps + "\" = " + std::to_string(substeps) +
                                       " DEM sub-steps per fluid step, this scene gives " + std::to_string(dem_substeps()));
  for (int a = 0; a < 3; ++a) state_.vel[a] = get("gas:cfd/velocity_" + std::to_string(a), grid_.faces(a));
  state_.p = get("gas:cfd/pressure", grid_.cells());
  state_.eps = get("gas:cfd/void_fraction", grid_.cells());
  state_.eps_old = state_.eps;
  coupler_.load(get("gas:cfd/held_forces", coupler_.values_per_particle() * coupler_.size()));
  calls_ = static_cast<long long>(scalar(kKeyCalls));
  clamped_ = static_cast<int>(scalar(kKeyClamped));
  report_.iterations = static_cast<int>(scalar(kKeyIterations));
  report_.converged = scalar(kKeyConverged) != 0;
  report_.residual_predicted = scalar(kKeyResPredicted);
  report_.residual_corrected = scalar(kKeyResCorrected);
  sums_.drag = vec3(kKeyDrag);
  sums_.pressure = vec3(kKeyPressure);
  sums_.buoyancy = vec3(kKeyBuoyancy);
  sums_.solid_volume = scalar(kKeySolidVolume);
  sums_.coupled = static_cast<int>(scalar(kKeyCoupled));
  state_.inlet_superficial_m_per_s = scalar(kKeyInlet);
}

double CfdGasEffect::pressure_drop_Pa() const {
  const Grid& g = grid_;
  double sum = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int i = 0; i < g.n[0]; ++i) sum += face_pressure(state_, 1, g.face(1, {i, 0, k}));  // p(y = 0)
  return sum / (g.n[0] * g.n[2]) - 0.0;  // minus the outlet pressure, 0
}

std::vector<double> CfdGasEffect::mass_imbalance_kg_per_s() const {
  std::vector<double> r;
  solver_.mass_imbalance(state_, fluid_dt_, r);
  return r;
}

void CfdGasEffect::write_diagnostics(World& w) const {
  auto& d = w.diagnostics;
  d["pressure_drop_Pa"] = pressure_drop_Pa();
  d["fluid_force_per_area_Pa"] = (sums_.drag.y + sums_.pressure.y) / (box_.x * box_.z);
  double e = 0, wsum = 0;  // solid-weighted: the void fraction the average particle sees
  for (double x : state_.eps) {
    e += x * (1 - x);
    wsum += 1 - x;
  }
  d["mean_void_fraction"] = wsum > 0 ? e / wsum : 1.0;
  d["gas_simple_iterations"] = report_.iterations;
  d["gas_simple_converged"] = report_.converged ? 1 : 0;
  d["gas_mass_residual"] = report_.residual_corrected;
  d["gas_clamped_cells"] = clamped_;
  double umax = 0;
  for (int a = 0; a < 3; ++a)
    for (double u : state_.vel[a]) umax = std::max(umax, std::abs(u) / grid_.h[a]);
  d["gas_courant"] = umax * fluid_dt_;
  d["gas_fluid_dt_s"] = fluid_dt_;
  d["gas_solver_wall_s"] = gas_wall_s_;
  d["gas_coupling_wall_s"] = coupling_wall_s_;
}

}  // namespace bedlab::cfd
