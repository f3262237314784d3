// The effects a scene can call for, one registration line each, in the order they are applied
// within a step. A new effect is one file (its class + entry) plus one line here.
#include "cfd/cfd_effects.h"
#include "dem/dem_effects.h"
#include "lbm/lbm_effect.h"
#include "engine/effect_registry.h"

namespace bedlab {

const std::vector<EffectEntry>& effect_registry() {
  static const std::vector<EffectEntry> list = [] {
    std::vector<EffectEntry> v;
    v.push_back(dem::gravity_entry());
    v.push_back(dem::friction_entry());
    v.push_back(dem::rotation_entry());
    v.push_back(dem::contacts_entry());
    v.push_back(dem::walls_entry());
    for (auto& e : cfd::effect_entries()) v.push_back(std::move(e));  // "gas:cfd", "drag:*"
    v.push_back(lbm::gas_entry());                                       // "gas:lbm"
    return v;
  }();
  return list;
}

}  // namespace bedlab
