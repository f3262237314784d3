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
#include "model/effect_registry.h"

namespace bedlab::dem {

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
