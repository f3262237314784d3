// Quality presets (core/scene/quality_presets.h), applied as the GUI does: one set_parameter command
// on the live stepper. Checks: the gas is rebuilt at the preset's resolution (lattice nodes per
// axis = box / (d / N), CFD cells = floor(box / (cell size d)), both analytic) and the packing
// carries over unchanged (positions bitwise equal, the step count kept).
#include <gtest/gtest.h>

#include <cmath>

#include "runner/simulation_stepper.h"
#include "scene/scene.h"
#include "scene/quality_presets.h"

using namespace bedlab;

namespace {

Json small_gas_scene(const std::string& model) {
  Json j = {{"version", 1},
            {"name", "preset-test"},
            {"domain", {{"size_m", {14.4e-3, 9e-3, 3.6e-3}}}},
            {"walls", {{"y_max", "open"}}},
            {"particles", {{"count", 60}, {"diameter_m", 0.9e-3}, {"size_distribution", {{"kind", "mono"}}}}},
            {"packing", {{"kind", "random_fill"}, {"seed", 5}, {"fill_height_m", 4e-3}}},
            {"gas", {{"model", model}, {"inlet", {{"velocity_m_per_s", 0.1}}}}},
            {"run", {{"duration_s", 1.0}}},
            {"output", {{"hdf5", false}}}};
  if (model == "lbm") j["gas"]["lbm"] = {{"cells_per_diameter", 6}, {"wall", "free_slip"}};
  return j;
}

void check_preset(const std::string& model, const QualityPreset& p) {
  SCOPED_TRACE(model + " / " + p.name);
  Scene sc = parse_scene(small_gas_scene(model));
  runner::SimulationStepper st(sc);
  for (int i = 0; i < 30; ++i) st.step();
  const Particles before = st.simulation().particles();
  const long long steps = st.step_count();
  Scene applied = sc;
  ASSERT_TRUE(apply_preset(applied, p));
  const bool lbm = model == "lbm";
  st.set_parameter(lbm ? "gas.lbm" : "gas.cfd", (lbm ? applied.gas.lbm : applied.gas.cfd).dump());
  const Particles& after = st.simulation().particles();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after.pos[i].x, before.pos[i].x);
    EXPECT_EQ(after.pos[i].y, before.pos[i].y);
    EXPECT_EQ(after.vel[i].y, before.vel[i].y);
  }
  EXPECT_EQ(st.step_count(), steps);
  st.step();
  Frame f = st.make_frame();
  ASSERT_TRUE(f.slice);
  const double d = 0.9e-3;
  if (lbm) {
    EXPECT_EQ(f.slice->nu, std::lround(14.4e-3 / (d / p.lbm_cells_per_diameter)));
    const Json& g = st.simulation().scene().gas.lbm;
    EXPECT_EQ(g.at("precision"), p.lbm_precision);
    EXPECT_EQ(g.at("collision"), p.lbm_collision);
    EXPECT_EQ(g.at("wall"), "free_slip");  // the scene's other gas keys are kept
  } else {
    EXPECT_EQ(f.slice->nu, int(std::floor(14.4e-3 / (p.cfd_cell_size_diameters * d) + 1e-9)));
    EXPECT_EQ(st.simulation().scene().gas.cfd.at("void_fraction_mapping"), p.cfd_mapping);
  }
  for (int i = 0; i < 20; ++i) st.step();  // the rebuilt gas runs
  EXPECT_TRUE(std::isfinite(st.make_frame().diagnostics.at("pressure_drop_Pa")));
}

}  // namespace

TEST(QualityPresets, RebuildTheGasOnTheCurrentPacking) {
  ASSERT_EQ(quality_presets().size(), 3u);
  for (const auto& p : quality_presets()) {
    check_preset("lbm", p);
    check_preset("cfd", p);
  }
}

TEST(QualityPresets, ResolutionRisesFromDraftToAccurate) {
  const auto* d = find_preset("draft");
  const auto* s = find_preset("standard");
  const auto* a = find_preset("accurate");
  ASSERT_TRUE(d && s && a);
  EXPECT_LT(d->lbm_cells_per_diameter, s->lbm_cells_per_diameter);
  EXPECT_LT(s->lbm_cells_per_diameter, a->lbm_cells_per_diameter);
  EXPECT_GT(d->cfd_cell_size_diameters, s->cfd_cell_size_diameters);
  EXPECT_GT(s->cfd_cell_size_diameters, a->cfd_cell_size_diameters);
  EXPECT_EQ(find_preset("ultra"), nullptr);
  Scene dem = parse_scene({{"version", 1}, {"domain", {{"size_m", {0.01, 0.01, 0.01}}}},
                           {"particles", {{"count", 1}, {"diameter_m", 1e-3}}}, {"run", {{"duration_s", 0.1}}}});
  EXPECT_FALSE(apply_preset(dem, *d));  // no gas model: nothing to change
}
