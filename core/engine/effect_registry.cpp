#include "engine/effect_registry.h"

#include "scene/scene.h"

namespace bedlab {

bool plan_has(const EffectPlanList& plan, const std::string& name) {
  for (const auto& p : plan)
    if (p.name == name) return p.built;
  return false;
}

EffectPlanList plan_effects(const Scene& scene) {
  EffectPlanList plan;
  for (const auto& e : effect_registry()) {
    EffectPlan p;
    p.name = e.name;
    p.built = e.wanted(scene, p.why);
    plan.push_back(std::move(p));
  }
  return plan;
}

std::vector<std::unique_ptr<Effect>> build_effects(const Scene& scene, const EffectPlanList& plan) {
  std::vector<std::unique_ptr<Effect>> out;
  const auto& reg = effect_registry();
  for (std::size_t k = 0; k < reg.size(); ++k)
    if (plan[k].built && reg[k].make) out.push_back(reg[k].make(scene, plan));
  return out;
}

}  // namespace bedlab
