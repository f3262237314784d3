// Registry entries of the CFD-DEM gas model (one line in core/engine/effect_list.cpp adds them):
//   "gas:cfd"        the volume-averaged gas, built when scene.gas.model == "cfd";
//   "drag:beetstra", "drag:gidaspow", "drag:difelice"
//                    the closure named by scene.gas.drag (modifiers: no object of their own,
//                    the gas effect is built with the chosen law).
#pragma once
#include <vector>

#include "engine/effect_registry.h"

namespace bedlab::cfd {

std::vector<EffectEntry> effect_entries();

}  // namespace bedlab::cfd
