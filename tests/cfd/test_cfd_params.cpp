// gas.cfd validation, grid derivation, fluid-step resolution and the registry entries.
#include <gtest/gtest.h>

#include "cfd/cfd_params.h"
#include "cfd_test_util.h"
#include "common/errors.h"

namespace bedlab::cfd {
namespace {

std::string field_of_error(const Json& cfd, const std::string& drag = "beetstra") {
  try {
    Scene s = parse_scene(test::table1_json(cfd, drag));
    CfdParams p = parse_cfd_params(s);
    make_grid(s, p);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(CfdParams, DefaultsAndDerivedGrid) {
  Scene s = parse_scene(test::table1_json());
  CfdParams p = parse_cfd_params(s);
  EXPECT_EQ(p.mapping, "divided");
  EXPECT_DOUBLE_EQ(p.min_void_fraction, 0.3);
  Grid g = make_grid(s, p);  // floor(L / 2.7 mm): 28.8 -> 10, 57.6 -> 21, 5.4 -> 2
  EXPECT_EQ(g.n, (std::array<int, 3>{10, 21, 2}));
  Scene t = parse_scene(test::table1_json({{"cells", {10, 20, 2}}}));
  EXPECT_EQ(make_grid(t, parse_cfd_params(t)).n, (std::array<int, 3>{10, 20, 2}));  // Table 1 grid
}

TEST(CfdParams, EveryBadFieldIsNamed) {
  EXPECT_EQ(field_of_error({{"cell_size_diameters", 1.5}}), "gas.cfd.cell_size_diameters");
  EXPECT_EQ(field_of_error({{"cell_size_diameters", 7}}), "gas.cfd.cell_size_diameters");
  EXPECT_EQ(field_of_error({{"cells", {10, 20}}}), "gas.cfd.cells");
  EXPECT_EQ(field_of_error({{"cells", {10.5, 20, 2}}}), "gas.cfd.cells");
  EXPECT_EQ(field_of_error({{"cells", {40, 20, 2}}}), "gas.cfd.cells");  // 0.72 mm cells < 0.9 mm particle
  EXPECT_EQ(field_of_error({{"cells", {10, 1, 2}}}), "gas.cfd.cells");
  EXPECT_EQ(field_of_error({{"cells", {10, 20, 2}}, {"cell_size_diameters", 3}}), "gas.cfd.cells");
  EXPECT_EQ(field_of_error({{"void_fraction_mapping", "nearest"}}), "gas.cfd.void_fraction_mapping");
  EXPECT_EQ(field_of_error({{"min_void_fraction", 0.05}}), "gas.cfd.min_void_fraction");
  EXPECT_EQ(field_of_error({{"wall", "sticky"}}), "gas.cfd.wall");
  EXPECT_EQ(field_of_error({{"particle_void_fraction", "paired"}}), "gas.cfd.particle_void_fraction");
  EXPECT_EQ(field_of_error({{"particle_void_fraction", "paired_box"}}), "(no error)");
  EXPECT_EQ(field_of_error({{"wall", "no_slip"}}), "(no error)");
  EXPECT_EQ(field_of_error({{"fluid_dt_s", 0}}), "gas.cfd.fluid_dt_s");
  EXPECT_EQ(field_of_error({{"fluid_dt_s", 1e-4}, {"dem_substeps", 10}}), "gas.cfd.dem_substeps");
  EXPECT_EQ(field_of_error({{"dem_substeps", 0}}), "gas.cfd.dem_substeps");
  EXPECT_EQ(field_of_error({{"simple", {{"tolerance", 0}}}}), "gas.cfd.simple.tolerance");
  EXPECT_EQ(field_of_error({{"simple", {{"max_iterations", 0}}}}), "gas.cfd.simple.max_iterations");
  EXPECT_EQ(field_of_error({{"simple", {{"velocity_relaxation", 0}}}}), "gas.cfd.simple.velocity_relaxation");
  EXPECT_EQ(field_of_error({{"simple", {{"pressure_relaxation", 1.5}}}}), "gas.cfd.simple.pressure_relaxation");
  EXPECT_EQ(field_of_error({{"simple", {{"sweeps", 3}}}}), "gas.cfd.simple.sweeps");
  EXPECT_EQ(field_of_error({{"polydisperse_correction", true}}, "gidaspow"), "gas.cfd.polydisperse_correction");
  EXPECT_EQ(field_of_error({{"foo", 1}}), "gas.cfd.foo");
  EXPECT_EQ(field_of_error({{"polydisperse_correction", true}}), "(no error)");
}

TEST(CfdEffect, FluidStepFromDemStepAndStabilityCheck) {
  Scene s = parse_scene(test::table1_json());
  Particles p;
  p.resize(1);
  p.set_sphere(0, test::kD, 1000);
  p.pos[0] = Vec3{0.01, 0.01, 0.002};
  World w{s, p};
  w.dt_s = 2.2e-6;
  w.inlet_velocity_m_per_s = 0.3;
  auto gas = test::make_gas(s);
  gas->setup(w);
  EXPECT_EQ(gas->dem_substeps(), 45);  // floor(1e-4 / 2.2e-6)
  EXPECT_NEAR(gas->fluid_dt_s(), 45 * 2.2e-6, 1e-18);
  EXPECT_GT(gas->max_stable_dt_s(), 1.0);

  Scene s2 = parse_scene(test::table1_json({{"fluid_dt_s", 2e-4}}));
  auto gas2 = test::make_gas(s2);
  World w2{s2, p};
  w2.dt_s = 2.2e-6;
  gas2->setup(w2);
  EXPECT_EQ(gas2->dem_substeps(), 91);  // round(2e-4 / 2.2e-6)
  EXPECT_DOUBLE_EQ(gas2->max_stable_dt_s(), 2e-4);
  // A live U is capped at Courant number 1 of this fluid step: h_min eps_min / dt_f, with the
  // Table 1 grid's smallest cell 28.8 / 10 = 2.88, 57.6 / 21 = 2.743, 5.4 / 2 = 2.7 mm.
  EXPECT_NEAR(gas2->max_inlet_velocity_m_per_s(), 2.7e-3 * 0.3 / (91 * 2.2e-6), 1e-9);
  EXPECT_GT(test::make_gas(s2)->max_inlet_velocity_m_per_s(), 1e100);  // no cap before setup

  // Courant number (0.3 / 0.3) * 0.01 / 2.7e-3 = 3.7 > 1 is refused, naming the field.
  Scene s3 = parse_scene(test::table1_json({{"fluid_dt_s", 0.01}}));
  auto gas3 = test::make_gas(s3);
  World w3{s3, p};
  w3.dt_s = 1e-3;
  try {
    gas3->setup(w3);
    FAIL() << "an unstable fluid step was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "gas.cfd.fluid_dt_s");
  }
}

TEST(CfdEntries, GasAndOneDragModifierPerLaw) {
  auto entries = effect_entries();
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].name, "gas:cfd");
  EXPECT_EQ(entries[1].name, "drag:beetstra");
  EXPECT_EQ(entries[2].name, "drag:gidaspow");
  EXPECT_EQ(entries[3].name, "drag:difelice");
  Scene s = parse_scene(test::table1_json(Json::object(), "gidaspow"));
  std::string why;
  EXPECT_TRUE(entries[0].wanted(s, why));
  EXPECT_FALSE(entries[1].wanted(s, why));
  EXPECT_TRUE(entries[2].wanted(s, why));
  EXPECT_FALSE(entries[3].wanted(s, why));
  EXPECT_FALSE(static_cast<bool>(entries[2].make));  // modifier
  auto gas = test::make_gas(s);
  EXPECT_EQ(gas->drag().name(), "gidaspow");
  s.gas.model = GasModel::None;
  EXPECT_FALSE(entries[0].wanted(s, why));
  EXPECT_FALSE(entries[2].wanted(s, why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace bedlab::cfd
