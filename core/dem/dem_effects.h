// Registry entries of the DEM effects; register_effects() adds them in step order.
//   "gravity"  : F += m g
//   "contacts" : particle-particle soft-sphere contacts (contact_effect.h)
//   "friction" : modifier: tangential spring-dashpot + Coulomb in contacts and walls
//   "rotation" : modifier: contact torques and contact-point velocities from omega
//   "walls"    : particle-wall contacts on faces of kind "wall" (wall_effect.h)
// "friction" and "rotation" have no make(): "contacts" and "walls" look them up in the plan
// and pick a kernel without the corresponding code path when they are not built. The engine
// integrates omega (integrator.h, rotation = true) exactly when "rotation" is built.
#pragma once
#include "model/effect.h"
#include "model/effect_registry.h"

namespace bedlab::dem {

// F_i += m_i g (frozen particles get it too; the integrator ignores them). Serial: a few
// microseconds for 10^4 particles, less than a fork/join of the threads costs. The engine's
// fused DEM step (ContactEffect::attach_fused) adds m_i g itself and does not call add_forces.
class GravityEffect : public Effect {
 public:
  explicit GravityEffect(const Vec3& g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  void add_forces(World& w) override {
    Particles& p = w.particles;
    const long n = static_cast<long>(p.size());
    const Vec3 g = g_;
    for (long i = 0; i < n; ++i) p.force[i] += p.mass[i] * g;
  }
  const Vec3& g() const { return g_; }

 private:
  Vec3 g_;
};

// Adds "gravity", "friction", "rotation", "contacts", "walls" (in this order).
void register_effects(EffectRegistry& r);

EffectEntry gravity_entry();
EffectEntry contacts_entry();
EffectEntry friction_entry();
EffectEntry rotation_entry();
EffectEntry walls_entry();

// The same decisions as the entries' wanted() (for drivers that build effects themselves).
bool friction_wanted(const Scene& s, std::string& why);
bool rotation_wanted(const Scene& s, std::string& why);

}  // namespace bedlab::dem
