// The registry type: the effects a scene can call for, and the planner that decides which to
// build. Each model folder owns its entries and adds them in its register_effects()
// (dem/dem_effects.h, cfd/cfd_effects.h, lbm/lbm_effect.h), LAMMPS-style; the one list that
// assembles the modules, in step order, is core/engine/effect_list.cpp.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/effect.h"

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

// Entries in the order they are applied each step (the order of add()).
class EffectRegistry {
 public:
  // Appends an entry; a second entry with the same name is a programming error (std::logic_error).
  void add(EffectEntry entry);
  const std::vector<EffectEntry>& entries() const { return entries_; }
  // One decision per entry, in registry order.
  EffectPlanList plan(const Scene& scene) const;
  // The objects of the built entries that have a make(), in registry order.
  std::vector<std::unique_ptr<Effect>> build(const Scene& scene, const EffectPlanList& plan) const;

 private:
  std::vector<EffectEntry> entries_;
};

}  // namespace bedlab
