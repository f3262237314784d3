#include "model/effect_registry.h"

#include <stdexcept>

namespace bedlab {

bool plan_has(const EffectPlanList& plan, const std::string& name) {
  for (const auto& p : plan)
    if (p.name == name) return p.built;
  return false;
}

void EffectRegistry::add(EffectEntry entry) {
  for (const auto& e : entries_)
    if (e.name == entry.name) throw std::logic_error("effect \"" + entry.name + "\" registered twice");
  entries_.push_back(std::move(entry));
}

EffectPlanList EffectRegistry::plan(const Scene& scene) const {
  EffectPlanList plan;
  for (const auto& e : entries_) {
    EffectPlan p;
    p.name = e.name;
    p.built = e.wanted(scene, p.why);
    plan.push_back(std::move(p));
  }
  return plan;
}

std::vector<std::unique_ptr<Effect>> EffectRegistry::build(const Scene& scene, const EffectPlanList& plan) const {
  std::vector<std::unique_ptr<Effect>> out;
  for (std::size_t k = 0; k < entries_.size(); ++k)
    if (plan[k].built && entries_[k].make) out.push_back(entries_[k].make(scene, plan));
  return out;
}

}  // namespace bedlab
