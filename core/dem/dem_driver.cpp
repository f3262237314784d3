#include "dem/dem_driver.h"

#include <cmath>

#include "common/errors.h"
#include "dem/contact_effect.h"
#include "dem/dem_effects.h"
#include "dem/integrator.h"
#include "dem/packing.h"
#include "dem/wall_effect.h"

namespace bedlab::dem {

double dem_time_step_s(const Scene& s) {
  if (s.run.dt_s > 0) return s.run.dt_s;
  constexpr double kPi = 3.14159265358979323846;
  const double m = s.particles.density_kg_per_m3 * kPi * std::pow(s.particles.diameter_m, 3) / 6.0;
  return s.run.dt_fraction_of_collision_time * kPi * std::sqrt(0.5 * m / s.particles.material.kn_N_per_m);
}

DemDriver::DemDriver(const Scene& s) : scene_(s) {
  build_packing(scene_, p_);
  init();
}

DemDriver::DemDriver(const Scene& s, Particles particles) : scene_(s), p_(std::move(particles)) { init(); }

void DemDriver::init() {
  const std::vector<EffectEntry> entries{gravity_entry(), contacts_entry(), friction_entry(), rotation_entry(),
                                         walls_entry()};
  for (const EffectEntry& e : entries) {
    EffectPlan pl{e.name, false, ""};
    pl.built = e.wanted(scene_, pl.why);
    plan_.push_back(pl);
  }
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (plan_[k].built && entries[k].make) effects_.push_back(entries[k].make(scene_, plan_));
  for (const EffectPlan& pl : plan_)
    if (pl.name == "rotation") rotation_ = pl.built;
  dt_ = dem_time_step_s(scene_);
  for (const auto& e : effects_)
    if (dt_ > e->max_stable_dt_s())
      throw InputError("run.dt_s", "dt = " + format_number(dt_) + " s exceeds the stable limit " +
                                       format_number(e->max_stable_dt_s()) + " s of effect " + e->name());
  world_ = std::make_unique<World>(World{scene_, p_, 0.0, 0, dt_, 0.0, {}});
  zero_forces(p_);
  for (auto& e : effects_) e->setup(*world_);
  for (auto& e : effects_) e->add_forces(*world_);  // F(t = 0) for the first half kick
}

void DemDriver::step() {
  World& w = *world_;
  w.time_s = time_;
  w.step = step_;
  kick_drift(p_, dt_, rotation_);
  zero_forces(p_);
  for (auto& e : effects_) e->add_forces(w);
  kick(p_, dt_, rotation_);
  for (auto& e : effects_) e->end_step(w);
  ++step_;
  time_ = step_ * dt_;
}

double DemDriver::kinetic_energy_J() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    e += 0.5 * p_.mass[i] * dot(p_.vel[i], p_.vel[i]);
    if (p_.inv_inertia[i] > 0) e += 0.5 * dot(p_.omega[i], p_.omega[i]) / p_.inv_inertia[i];
  }
  return e;
}

double DemDriver::potential_energy_J() const {
  double e = 0;
  for (const EffectPlan& pl : plan_)
    if (pl.name == "gravity" && pl.built)
      for (std::size_t i = 0; i < p_.size(); ++i) e -= p_.mass[i] * dot(scene_.gravity_m_per_s2, p_.pos[i]);
  return e;
}

double DemDriver::elastic_energy_J() const {
  double e = 0;
  for (const auto& eff : effects_) {
    if (auto* c = dynamic_cast<const ContactEffect*>(eff.get())) e += c->elastic_energy_J(p_);
    if (auto* w = dynamic_cast<const WallEffect*>(eff.get())) e += w->elastic_energy_J(p_);
  }
  return e;
}

}  // namespace bedlab::dem
