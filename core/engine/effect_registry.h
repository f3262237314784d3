// The list of effects a scene can call for, and the planner that decides which to build.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/effect.h"

namespace bedlab {

struct Scene;

// One decision of the planner: effect `name` is built or not, and why.
struct EffectPlan {
  std::string name;
  bool built = false;
  std::string why;
};
using EffectPlanList = std::vector<EffectPlan>;
bool plan_has(const EffectPlanList& plan, const std::string& name);

struct EffectEntry {
  std::string name;     // e.g. "gravity", "friction", "gas:lbm"
  std::string summary;  // one line: what it simulates
  // Decide from the scene; write the reason into `why` whether built or not.
  std::function<bool(const Scene&, std::string& why)> wanted;
  // Build the effect object. May be empty for a modifier (e.g. "friction", "rotation"),
  // which changes how another effect is built instead of being an object of its own.
  // May throw InputError for bad effect-specific parameters.
  std::function<std::unique_ptr<Effect>(const Scene&, const EffectPlanList&)> make;
};

// All registered effects, in the order they are applied each step (core/engine/effect_list.cpp).
const std::vector<EffectEntry>& effect_registry();
EffectPlanList plan_effects(const Scene& scene);
std::vector<std::unique_ptr<Effect>> build_effects(const Scene& scene, const EffectPlanList& plan);

}  // namespace bedlab
