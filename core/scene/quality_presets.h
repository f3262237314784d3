// Quality presets (draft / standard / accurate) of the gas models, chosen from the accuracy study
// (docs/accuracy-cost.md, "GUI quality presets"). Header-only and free of Qt so that both the GUI
// (ui/qt/control_panel, main_window) and `bedlab-cli study accuracy` (which documents them) use one table.
// A preset only touches the gas model's settings (scene.gas.lbm / scene.gas.cfd); the DEM and the
// packing are left alone, so applying one restarts the gas on the current packing.
#pragma once
#include <array>
#include <cstdio>
#include <string>

#include "scene/scene.h"

namespace bedlab {

struct QualityPreset {
  const char* name;
  // LBM-DEM
  double lbm_cells_per_diameter;
  const char* lbm_precision;   // "float" | "double"
  const char* lbm_collision;   // "bgk" | "trt"
  // CFD-DEM
  double cfd_cell_size_diameters;
  const char* cfd_mapping;     // "centre" | "divided"
  const char* why;             // which study rows chose it
};

inline const std::array<QualityPreset, 3>& quality_presets() {
  static const std::array<QualityPreset, 3> p{{
      {"draft", 4, "float", "trt", 5, "centre",
       "LBM: N = 4 (drag K -22 %, the cheapest row) in float (same K as double, less time); TRT because BGK refuses "
       "N = 4 at the paper scenes' grid Reynolds number. CFD: 5 d cells with centre mapping, the fewest cells (cheapest "
       "fluid step); the study shows what that costs: 17.6 % (5 d) and 20.5 % (centre) off Beetstra's uniform-bed "
       "value, against 11.9 % at 3 d divided"},
      {"standard", 6, "double", "bgk", 3, "divided",
       "the shipped defaults: LBM N = 6 BGK double (drag K -15 %); CFD 3 d cells, divided mapping (the seed's setting)"},
      {"accurate", 8, "double", "bgk", 2, "divided",
       "LBM: N = 8 (drag K -6.7 %; BGK beat TRT, -11 %, at N = 8; N = 12 gives -4.1 % but needs 3.4x the memory of "
       "N = 8, 6 GB for the paper bed). CFD: 2 d divided, the lowest grid error off Beetstra's uniform-bed value "
       "in the study (8.3 %)"},
  }};
  return p;
}

inline const QualityPreset* find_preset(const std::string& name) {
  for (const auto& p : quality_presets())
    if (name == p.name) return &p;
  return nullptr;
}

// Set the preset's gas settings on the scene (other gas keys are kept). Returns false for a scene
// without a gas model (nothing to change).
inline bool apply_preset(Scene& s, const QualityPreset& p) {
  if (s.gas.model == GasModel::Lbm) {
    s.gas.lbm["cells_per_diameter"] = p.lbm_cells_per_diameter;
    s.gas.lbm["precision"] = p.lbm_precision;
    s.gas.lbm["collision"] = p.lbm_collision;
    return true;
  }
  if (s.gas.model == GasModel::Cfd) {
    s.gas.cfd.erase("cells");  // explicit cell counts would override the cell size
    s.gas.cfd["cell_size_diameters"] = p.cfd_cell_size_diameters;
    s.gas.cfd["void_fraction_mapping"] = p.cfd_mapping;
    return true;
  }
  return false;
}

inline std::string presets_markdown() {
  std::string s =
      "Control panel of the GUI (`ui/qt/control_panel.cpp`, table in `core/scene/quality_presets.h`). Choosing a preset "
      "rebuilds the gas model with these settings on the current packing (particles keep their state).\n\n"
      "| preset | LBM cells/d | LBM precision | LBM collision | CFD cell size | CFD mapping | chosen from |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& p : quality_presets()) {
    char row[1024];
    std::snprintf(row, sizeof row, "| %s | %g | %s | %s | %g d | %s | %s |\n", p.name, p.lbm_cells_per_diameter,
                  p.lbm_precision, p.lbm_collision, p.cfd_cell_size_diameters, p.cfd_mapping, p.why);
    s += row;
  }
  return s;
}

}  // namespace bedlab
