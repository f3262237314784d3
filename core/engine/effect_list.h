// The effects of all gas and particle models, assembled into one registry, and the planner that
// runs it for a scene.
#pragma once
#include "model/effect_registry.h"

namespace bedlab {

// Every module's entries, in the order they are applied within a step (effect_list.cpp).
const EffectRegistry& effect_registry();
EffectPlanList plan_effects(const Scene& scene);
std::vector<std::unique_ptr<Effect>> build_effects(const Scene& scene, const EffectPlanList& plan);

}  // namespace bedlab
