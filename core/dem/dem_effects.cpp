#include "dem/dem_effects.h"

#include "dem/contact_effect.h"
#include "dem/wall_effect.h"
#include "scene/scene.h"

namespace bedlab::dem {

namespace {

bool in_plan(const EffectPlanList& plan, const char* name) {
  for (const EffectPlan& e : plan)
    if (e.name == name) return e.built;
  return false;
}

std::string num(double v) { return format_number(v); }

bool dem_off(const Scene& s, std::string& why) {
  if (s.effects.dem) return false;
  why = "effects.dem = false: every particle is frozen";
  return true;
}

}  // namespace

bool friction_wanted(const Scene& s, std::string& why) {
  const Material& m = s.particles.material;
  if (dem_off(s, why)) return false;  // frozen bed: no contact forces at all (study: scene explain)
  if (!s.effects.friction) { why = "effects.friction = false -> no tangential force code path"; return false; }
  if (!(m.friction > 0)) { why = "material.friction = 0 -> no tangential force code path"; return false; }
  if (!(m.kt_N_per_m > 0)) { why = "material.kt_N_per_m = 0 -> no tangential spring, no tangential force code path"; return false; }
  why = "material.friction = " + num(m.friction) + ", kt = " + num(m.kt_N_per_m) +
        " N/m: tangential spring" + (m.tangential_damping == 0 ? "" : "-dashpot") + " with Coulomb cap";
  return true;
}

bool rotation_wanted(const Scene& s, std::string& why) {
  if (!s.effects.rotation) { why = "effects.rotation = false -> no torques, omega not integrated"; return false; }
  std::string fw;
  if (!friction_wanted(s, fw)) { why = "no friction (" + fw + ") -> no contact torques, omega stays constant"; return false; }
  why = "effects.rotation = true: contact torques, I = m d^2 / 10";
  return true;
}

void register_effects(EffectRegistry& r) {
  r.add(gravity_entry());
  r.add(friction_entry());
  r.add(rotation_entry());
  r.add(contacts_entry());
  r.add(walls_entry());
}

EffectEntry gravity_entry() {
  EffectEntry e;
  e.name = "gravity";
  e.summary = "body force m g on every particle";
  e.wanted = [](const Scene& s, std::string& why) {
    if (dem_off(s, why)) return false;
    if (!s.effects.gravity) { why = "effects.gravity = false"; return false; }
    const Vec3& g = s.gravity_m_per_s2;
    if (g.x == 0 && g.y == 0 && g.z == 0) { why = "gravity_m_per_s2 = 0"; return false; }
    why = "g = [" + num(g.x) + ", " + num(g.y) + ", " + num(g.z) + "] m/s^2";
    return true;
  };
  e.make = [](const Scene& s, const EffectPlanList&) -> std::unique_ptr<Effect> {
    return std::make_unique<GravityEffect>(s.gravity_m_per_s2);
  };
  return e;
}

EffectEntry contacts_entry() {
  EffectEntry e;
  e.name = "contacts";
  e.summary = "particle-particle soft-sphere contacts: F_n = max(0, kn d - 2 eta_n sqrt(m kn) v_n), Verlet list";
  e.wanted = [](const Scene& s, std::string& why) {
    if (dem_off(s, why)) return false;
    if (!s.effects.contacts) { why = "effects.contacts = false"; return false; }
    if (s.particles.count < 2) { why = "fewer than 2 particles"; return false; }
    why = "kn = " + num(s.particles.material.kn_N_per_m) + " N/m, e = " + num(s.particles.material.restitution) +
          " (" + s.particles.material.normal_damping + " eta_n)";
    return true;
  };
  e.make = [](const Scene& s, const EffectPlanList& plan) -> std::unique_ptr<Effect> {
    return std::make_unique<ContactEffect>(s, in_plan(plan, "friction"), in_plan(plan, "rotation"));
  };
  return e;
}

EffectEntry friction_entry() {
  EffectEntry e;
  e.name = "friction";
  e.summary = "modifier: tangential spring-dashpot on delta_t = int v_t dt, Coulomb cap mu kn delta";
  e.wanted = friction_wanted;
  return e;
}

EffectEntry rotation_entry() {
  EffectEntry e;
  e.name = "rotation";
  e.summary = "modifier: contact torques and angular velocity (I = m d^2 / 10)";
  e.wanted = rotation_wanted;
  return e;
}

EffectEntry walls_entry() {
  EffectEntry e;
  e.name = "walls";
  e.summary = "particle-wall contacts (same law, m_ij = m) on faces of kind \"wall\"";
  e.wanted = [](const Scene& s, std::string& why) {
    if (dem_off(s, why)) return false;
    if (!s.effects.walls) { why = "effects.walls = false"; return false; }
    std::string list;
    for (int f = 0; f < 6; ++f)
      if (s.walls.face[f] == "wall") list += (list.empty() ? "" : ", ") + std::string(Walls::kNames[f]);
    if (list.empty()) { why = "no face of kind \"wall\""; return false; }
    why = "walls at " + list;
    return true;
  };
  e.make = [](const Scene& s, const EffectPlanList& plan) -> std::unique_ptr<Effect> {
    return std::make_unique<WallEffect>(s, in_plan(plan, "friction"), in_plan(plan, "rotation"));
  };
  return e;
}

}  // namespace bedlab::dem
