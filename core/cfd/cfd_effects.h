// Registry entries of the CFD-DEM gas model, added by register_effects() in this order:
//   "gas:cfd"        the volume-averaged gas, built when scene.gas.model is GasModel::Cfd ("cfd");
//   "drag:beetstra", "drag:gidaspow", "drag:difelice"
//                    the closure named by scene.gas.drag (modifiers: no object of their own,
//                    the gas effect is built with the chosen law).
#pragma once
#include <vector>

#include "model/effect_registry.h"

namespace bedlab::cfd {

std::vector<EffectEntry> effect_entries();
void register_effects(EffectRegistry& r);

}  // namespace bedlab::cfd
