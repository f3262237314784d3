// The single list that assembles the modules. Each module registers its own entries in step
// order (dem: gravity, friction, rotation, contacts, walls; cfd: gas:cfd, drag:*; lbm: gas:lbm);
// a new effect is one file in its module plus one line in that module's register_effects().
#include "engine/effect_list.h"

#include "cfd/cfd_effects.h"
#include "dem/dem_effects.h"
#include "lbm/lbm_effect.h"

namespace bedlab {

const EffectRegistry& effect_registry() {
  static const EffectRegistry registry = [] {
    EffectRegistry r;
    dem::register_effects(r);
    cfd::register_effects(r);
    lbm::register_effects(r);
    return r;
  }();
  return registry;
}

EffectPlanList plan_effects(const Scene& scene) { return effect_registry().plan(scene); }

std::vector<std::unique_ptr<Effect>> build_effects(const Scene& scene, const EffectPlanList& plan) {
  return effect_registry().build(scene, plan);
}

}  // namespace bedlab
