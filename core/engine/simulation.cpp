#include "engine/simulation.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "common/errors.h"
#include "cfd/cfd_gas_effect.h"
#include "dem/contact_effect.h"
#include "dem/dem_effects.h"
#include "dem/integrator.h"
#include "dem/wall_effect.h"
#include "dem/time_step.h"
#include "dem_mpi/decomposed_dem.h"
#include "engine/effect_list.h"
#include "engine/initial_state.h"
#include "metrics/particle_diagnostics.h"
#include "parallel/comm.h"

namespace bedlab {

std::vector<std::string> Simulation::warnings() const {
  std::vector<std::string> out;
  for (const auto& e : effects_)
    for (std::string& w : e->warnings()) out.push_back(std::move(w));
  return out;
}

namespace {
// Checkpoint keys of the engine's own state: the effects' last diagnostics.
constexpr const char* kDiagnosticsPrefix = "engine/diagnostics/";
}  // namespace

Simulation::Simulation(Scene scene) : scene_(std::move(scene)) {
  load_initial_particles(scene_, particles_);
  init();
}

Simulation::Simulation(Scene scene, const Particles& initial) : scene_(std::move(scene)), particles_(initial) {
  init();
}

void Simulation::init() {
  dt_ = dem::time_step_s(scene_);
  if (!scene_.effects.dem)  // fixed bed: particles keep their place, forces are still computed
    for (std::size_t i = 0; i < particles_.size(); ++i) particles_.inv_mass[i] = particles_.inv_inertia[i] = 0;
  plan_ = plan_effects(scene_);
  effects_ = build_effects(scene_, plan_);
  rotation_ = plan_has(plan_, "rotation");
  for (const auto& e : effects_) {
    double limit = e->max_stable_dt_s();
    if (dt_ > limit) {
      std::ostringstream m;
      m << "= " << dt_ << " s is above the stable limit " << limit << " s of effect \"" << e->name()
        << "\"; use run.dt_s <= " << limit << " (or a smaller run.dt_fraction_of_collision_time)";
      throw InputError("run.dt_s", m.str());
    }
  }
  const double u_max = scene_.gas.inlet.max_velocity_m_per_s();
  for (const auto& e : effects_)
    if (u_max > e->max_inlet_velocity_m_per_s()) {
      std::ostringstream m;
      m << "reaches U = " << u_max << " m/s, above the " << e->max_inlet_velocity_m_per_s() << " m/s that effect \""
        << e->name() << "\" is stable at; allowed [0, " << e->max_inlet_velocity_m_per_s() << "] m/s";
      throw InputError("gas.inlet", m.str());
    }
  // Fused DEM step when the list starts with the DEM effects (gravity, contacts, walls) and
  // holds contacts: they are then stepped together in the contacts' region, others after.
  dem::ContactEffect* contacts = nullptr;
  dem::WallEffect* walls = nullptr;
  {
    dem::FusedDem f;
    std::size_t k = 0;
    for (; k < effects_.size(); ++k) {
      Effect* e = effects_[k].get();
      if (auto* c = dynamic_cast<dem::ContactEffect*>(e)) contacts = c;
      else if (auto* wl = dynamic_cast<dem::WallEffect*>(e)) f.walls = wl;
      else if (auto* g = dynamic_cast<dem::GravityEffect*>(e)) { f.gravity = true; f.g = g->g(); }
      else break;
    }
    if (contacts) {
      walls = f.walls;
      f.rotation = rotation_;
      contacts->attach_fused(f);
      fused_ = contacts;
      for (; k < effects_.size(); ++k) others_.push_back(effects_[k].get());
      if (others_.size() == 1) cfd_ = dynamic_cast<cfd::CfdGasEffect*>(others_[0]);
    }
  }
  world_ = std::make_unique<World>(World{scene_, particles_});
  world_->dt_s = dt_;
  world_->inlet_velocity_m_per_s = inlet_velocity_m_per_s();
  for (auto& e : effects_) e->setup(*world_);
  ddem_ = dem_mpi::DecomposedDem::make(scene_, particles_, contacts, walls, !others_.empty());
  if (ddem_) ddem_->start(particles_);
  // (With a CFD gas alone: resident on the steps it only adds held forces; a fluid step reads
  // the particles, so step_fused writes the state back before it.)
  if (contacts) contacts->allow_resident(!ddem_ && (others_.empty() || cfd_));
}

void Simulation::sync_particles(bool will_write) const {
  if (!fused_) return;
  auto* contacts = static_cast<dem::ContactEffect*>(fused_);
  if (will_write) contacts->particles_changed(particles_);
  else contacts->write_back(particles_);
}

Simulation::~Simulation() = default;

const std::map<std::string, double>& Simulation::diagnostics() const { return world_->diagnostics; }

double Simulation::max_inlet_velocity_m_per_s() const {
  double limit = kMaxInletVelocity_m_per_s;
  for (const auto& e : effects_) limit = std::min(limit, e->max_inlet_velocity_m_per_s());
  return limit;
}

void Simulation::set_inlet_velocity(std::optional<double> u) {
  const double limit = max_inlet_velocity_m_per_s();
  if (u && (!std::isfinite(*u) || *u < 0 || *u > limit)) {
    std::ostringstream m;
    m << "= " << (u ? *u : 0) << " m/s is outside the allowed range [0, " << limit << "] m/s for this scene";
    throw InputError("inlet_velocity_m_per_s", m.str());
  }
  u_override_ = u;
}

double Simulation::inlet_velocity_m_per_s() const {
  return u_override_ ? *u_override_ : scene_.gas.inlet.at(time_);
}

void Simulation::compute_forces() {
  using clock = std::chrono::steady_clock;
  dem::zero_forces(particles_);
  for (auto& e : effects_) {
    auto t0 = clock::now();
    e->add_forces(*world_);
    e->wall_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  }
}

void Simulation::step_fused() {
  using clock = std::chrono::steady_clock;
  World& w = *world_;
  auto* contacts = static_cast<dem::ContactEffect*>(fused_);
  auto others = [&] {
    for (Effect* e : others_) {
      auto t0 = clock::now();
      e->add_forces(w);
      e->wall_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    }
  };
  if (!forces_valid_) {  // F(t0) for the first half kick
    w.initial_force_pass = true;
    auto t0 = clock::now();
    contacts->fused_step(w, false, false);
    fused_->wall_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    if (!others_.empty()) sync_particles(true);
    others();
    w.initial_force_pass = false;
    forces_valid_ = true;
  }
  // A CFD gas between its fluid steps only adds held forces: inside the region, before the kick.
  const Vec3* held = cfd_ ? cfd_->held_forces_without_fluid_step(w) : nullptr;
  auto t0 = clock::now();
  double sum = contacts->fused_step(w, true, others_.empty() || held, held);
  fused_->wall_seconds += std::chrono::duration<double>(clock::now() - t0).count();
  if (held) cfd_->held_step();
  else if (!others_.empty()) {
    sync_particles(true);  // the gas reads the particles and adds its forces to them
    others();
    sum = contacts->fused_kick(particles_, dt_);
  }
  ++step_;
  time_ = step_ * dt_;
  if (!std::isfinite(sum)) {  // check_finite names the field and particle
    check_finite();
    throw NumericalError("particle state overflowed (|x| or |v| ~ 1e308) at t = " + std::to_string(time_) + " s");
  }
}

void Simulation::step() {
  World& w = *world_;
  if (fused_) {
    w.time_s = time_;
    w.step = step_;
    w.dt_s = dt_;
    w.inlet_velocity_m_per_s = inlet_velocity_m_per_s();
    if (ddem_) step_decomposed();
    else step_fused();
    return;
  }
  w.time_s = time_;
  w.step = step_;
  w.dt_s = dt_;
  w.inlet_velocity_m_per_s = inlet_velocity_m_per_s();
  if (!forces_valid_) {  // F(t0) for the first half kick
    w.initial_force_pass = true;
    compute_forces();
    w.initial_force_pass = false;
    forces_valid_ = true;
  }
  dem::kick_drift(particles_, dt_, rotation_);
  compute_forces();
  dem::kick(particles_, dt_, rotation_);
  ++step_;
  time_ = step_ * dt_;  // no accumulated round-off: time is exactly step * dt
  check_finite();
}

void Simulation::steps(long n) {
  // Batched: a DEM with no gas, or with a CFD gas over the steps between its fluid steps.
  if (!fused_ || ddem_ || !(others_.empty() || cfd_)) {
    for (long k = 0; k < n; ++k) step();
    return;
  }
  using clock = std::chrono::steady_clock;
  World& w = *world_;
  auto* contacts = static_cast<dem::ContactEffect*>(fused_);
  while (n > 0) {
    w.time_s = time_;
    w.step = step_;
    w.dt_s = dt_;
    w.inlet_velocity_m_per_s = inlet_velocity_m_per_s();
    long k = n;
    const Vec3* held = nullptr;
    if (cfd_ && forces_valid_) {
      k = std::min(n, cfd_->held_steps_ahead(w));
      held = cfd_->held_forces_without_fluid_step(w);
    }
    if (!forces_valid_ || k < 2) {  // F(t0) first, a fluid step, or a single held step
      step();
      --n;
      continue;
    }
    double sum = 0;
    auto t0 = clock::now();
    const long made = contacts->fused_steps(w, k, sum, held);
    fused_->wall_seconds += std::chrono::duration<double>(clock::now() - t0).count();
    if (cfd_) cfd_->held_steps(made);
    step_ += made;
    time_ = step_ * dt_;
    n -= made;
    if (!std::isfinite(sum)) {  // as step_fused
      check_finite();
      throw NumericalError("particle state overflowed (|x| or |v| ~ 1e308) at t = " + std::to_string(time_) + " s");
    }
  }
}

void Simulation::advance_to(double t_s) {
  // The steps step() would make while time() < t_s - dt/2 (time = step * dt exactly).
  const double lim = t_s - 0.5 * dt_;
  long n = 0;
  if (time_ < lim) {
    const double last = std::floor(lim / dt_);
    if (!(last < 1e15)) throw InputError("t_s", "= " + std::to_string(t_s) + " s is more than 1e15 steps away");
    n = std::max(0L, static_cast<long>(last) - static_cast<long>(step_) - 1);
    while (static_cast<double>(step_ + n) * dt_ < lim) ++n;
  }
  steps(n);
}

void Simulation::check_finite() const {
  sync_particles(false);
  const auto& p = particles_;
  double sum = 0;
  for (std::size_t i = 0; i < p.n_local; ++i)
    sum += p.pos[i].x + p.pos[i].y + p.pos[i].z + p.vel[i].x + p.vel[i].y + p.vel[i].z;
  if (rotation_)
    for (std::size_t i = 0; i < p.n_local; ++i) sum += p.omega[i].x + p.omega[i].y + p.omega[i].z;
  if (std::isfinite(sum)) return;
  for (std::size_t i = 0; i < p.n_local; ++i) {
    const char* field = nullptr;
    const Vec3 *x = &p.pos[i], *v = &p.vel[i], *w = &p.omega[i];
    if (!std::isfinite(x->x + x->y + x->z)) field = "particle position";
    else if (!std::isfinite(v->x + v->y + v->z)) field = "particle velocity";
    else if (!std::isfinite(w->x + w->y + w->z)) field = "particle angular velocity";
    if (field) {
      std::ostringstream m;
      m << "non-finite " << field << " of particle id " << p.id[i] << " at t = " << time_ << " s (step " << step_
        << "); last position (" << x->x << ", " << x->y << ", " << x->z << ") m";
      throw NumericalError(m.str());
    }
  }
  // The sum overflowed although every value is finite: huge but finite values are a blow-up too.
  throw NumericalError("particle state overflowed (|x| or |v| ~ 1e308) at t = " + std::to_string(time_) + " s");
}

void Simulation::restore(const Particles& p, double time_s, long long step) {
  particles_ = p;
  time_ = time_s;
  step_ = step;
  for (auto& e : effects_) e->setup(*world_);
  if (ddem_) ddem_->start(particles_);
  forces_valid_ = false;
  gathered_step_ = -1;
}

void Simulation::restore_checkpoint(const Particles& p, double time_s, long long step, const EffectState& state) {
  particles_ = p;
  time_ = time_s;
  step_ = step;
  for (auto& e : effects_) {
    e->setup(*world_);
    // A decomposed DEM restores the contacts' and walls' state on its ranks (below).
    if (!ddem_ || (e.get() != fused_ && !dynamic_cast<dem::WallEffect*>(e.get()))) e->load_state(state);
  }
  if (ddem_) ddem_->restore(particles_, p, state);
  gathered_step_ = -1;
  // The diagnostics the effects last reported (a gas model updates some only when it advances).
  world_->diagnostics.clear();
  for (auto it = state.lower_bound(kDiagnosticsPrefix); it != state.end() && it->first.rfind(kDiagnosticsPrefix, 0) == 0; ++it)
    if (it->second.size() == 1) world_->diagnostics[it->first.substr(std::string(kDiagnosticsPrefix).size())] = it->second[0];
  forces_valid_ = true;  // the checkpoint carries F(t)
}

EffectState Simulation::save_state() {
  EffectState s;
  for (auto& e : effects_) e->save_state(s);
  if (ddem_) {  // the one-rank layout; the ranks then go on from it as a resumed run would
    gathered_ = ddem_->save_state(particles_, s);
    if (!parallel::is_root()) gathered_ = Particles{};
    gathered_step_ = step_;
  }
  for (const auto& [k, v] : world_->diagnostics) s[kDiagnosticsPrefix + k] = {v};
  return s;
}

Frame Simulation::make_frame(bool gas_fields) const {
  Frame f;
  f.time_s = time_;
  f.step = step_;
  f.inlet_velocity_m_per_s = inlet_velocity_m_per_s();
  f.method = gas_method_name(scene_.gas.model);
  f.box = scene_.box_m;
  const auto& p = output_particles();
  std::size_t n = p.n_local;
  f.pos.resize(3 * n);
  f.vel.resize(3 * n);
  f.omega.resize(3 * n);
  f.diameter.resize(n);
  f.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      f.pos[3 * i + c] = static_cast<float>(p.pos[i][c]);
      f.vel[3 * i + c] = static_cast<float>(p.vel[i][c]);
      f.omega[3 * i + c] = static_cast<float>(p.omega[i][c]);
    }
    f.diameter[i] = static_cast<float>(2 * p.radius[i]);
    f.id[i] = p.id[i];
  }
  f.diagnostics = world_->diagnostics;
  for (const auto& [k, v] : particle_diagnostics(scene_, p)) f.diagnostics[k] = v;
  if (gas_fields)
    for (const auto& e : effects_) e->fill_frame(f);
  return f;
}

}  // namespace bedlab
