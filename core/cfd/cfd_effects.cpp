#include "cfd/cfd_effects.h"

#include "cfd/cfd_gas_effect.h"
#include "cfd/cfd_params.h"
#include "cfd/drag_law.h"
#include "scene/scene.h"

namespace bedlab::cfd {

namespace {
EffectEntry drag_entry(const std::string& law, const std::string& summary) {
  EffectEntry e;
  e.name = "drag:" + law;
  e.summary = summary;
  e.wanted = [law](const Scene& s, std::string& why) {
    if (s.gas.model != GasModel::Cfd) {
      why = "gas.model = \"" + std::string(gas_model_name(s.gas.model)) + "\" (drag laws belong to the CFD-DEM gas)";
      return false;
    }
    if (s.gas.drag != law) {
      why = "gas.drag = \"" + s.gas.drag + "\"";
      return false;
    }
    why = "gas.model = \"cfd\" and gas.drag = \"" + law + "\"";
    return true;
  };
  // No make: a modifier; "gas:cfd" builds its drag from scene.gas.drag.
  return e;
}
}  // namespace

std::vector<EffectEntry> effect_entries() {
  std::vector<EffectEntry> v;
  EffectEntry gas;
  gas.name = "gas:cfd";
  gas.summary = "volume-averaged gas (Anderson & Jackson model A), SIMPLE on a staggered grid, two-way coupled";
  gas.wanted = [](const Scene& s, std::string& why) {
    why = "gas.model = \"" + std::string(gas_model_name(s.gas.model)) + "\"";
    return s.gas.model == GasModel::Cfd;
  };
  gas.make = [](const Scene& s, const EffectPlanList&) -> std::unique_ptr<Effect> {
    CfdParams p = parse_cfd_params(s);
    auto drag = make_drag_law(p.drag, p.polydisperse_correction);
    return std::make_unique<CfdGasEffect>(s, std::move(p), std::move(drag));
  };
  v.push_back(std::move(gas));
  v.push_back(drag_entry("beetstra", "Beetstra, van der Hoef & Kuipers (2007) drag from LBM of random arrays"));
  v.push_back(drag_entry("gidaspow", "Gidaspow (1994) drag: Ergun below eps = 0.8, Wen & Yu above"));
  v.push_back(drag_entry("difelice", "Di Felice (1994) drag: single-sphere drag times eps^-chi"));
  return v;
}

void register_effects(EffectRegistry& r) {
  for (auto& e : effect_entries()) r.add(std::move(e));
}

}  // namespace bedlab::cfd
