// gas.lbm.inlet_gap_cells: the Zou-He inlet of a column lies below the particle floor, so a bed
// resting on the floor meets a uniform approach flow. With the inlet on the floor itself the inlet
// imposes U on the nodes the bottom spheres cover and overloads them.
//
// Rig: frozen simple-cubic layers (solid fraction 0.343, 2 x 2 spheres per layer, x and z
// periodic) resting on the floor, 4 layers, gas above; Stokes flow (U = 0.01 m/s, Re_p = 0.57),
// TRT Lambda 3/16, 10 cells per sphere spacing (8.7 cells per diameter), tau 1.26 so that the
// flow settles in ~3000 steps. Reference: the layers above, which meet the flow of the array. In a
// uniform approach flow the first layer carries their force within its entrance effect; the
// absolute K (0.58 of Zick & Homsy at this tau and N: the PSM error grows with tau,
// docs/accuracy/psm-convergence.md) is not what this test is about.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "common/errors.h"
#include "lbm/lbm_effect.h"
#include "model/effect.h"
#include "model/particles.h"
#include "scene/scene.h"
#include "fcc_bed.h"

using namespace bedlab;

namespace {
constexpr double kD = 0.9e-3, kPhi = 0.343, kU = 0.01, kMu = 1.8e-5;  // Table 1 sphere and gas
constexpr int kLayers = 4;

struct Rig {
  Scene scene;
  Particles particles;
  double spacing = 0;
};

Rig sc_layers_on_floor(Json lbm) {
  Rig r;
  r.spacing = kD * std::cbrt(std::numbers::pi / 6 / kPhi);
  const double s = r.spacing;
  Scene& sc = r.scene;
  sc.particles.diameter_m = kD;
  sc.gas.density_kg_per_m3 = 1.14;
  sc.gas.viscosity_Pa_s = kMu;
  sc.box_m = {2 * s, (kLayers + 3) * s, 2 * s};
  sc.walls.face = {"open", "open", "wall", "wall", "open", "open"};
  sc.gas.model = GasModel::Lbm;
  lbm["cells_per_diameter"] = 10 * kD / s;  // 10 cells per spacing: the periodic box is 20 cells wide
  lbm["collision"] = "trt";
  lbm["expected_max_velocity_m_per_s"] = 0.06;  // tau ~ 1: the Stokes flow settles in a few thousand steps
  lbm["coupling_interval"] = 1;
  sc.gas.lbm = lbm;
  Particles& P = r.particles;
  P.resize(4 * kLayers);
  std::size_t k = 0;
  for (int j = 0; j < kLayers; ++j)
    for (int kz = 0; kz < 2; ++kz)
      for (int i = 0; i < 2; ++i) {
        P.pos[k] = {(i + 0.5) * s, 0.5 * kD + j * s, (kz + 0.5) * s};  // the bottom layer rests on the floor
        P.set_sphere(k, kD, 1000);
        P.inv_mass[k] = P.inv_inertia[k] = 0;
        P.id[k] = std::int64_t(k);
        ++k;
      }
  return r;
}

// Steady K = F_y / (3 pi mu d U) of each layer (bottom first).
std::vector<double> layer_K(Json lbm) {
  Rig r = sc_layers_on_floor(lbm);
  Particles P = r.particles;
  World w{r.scene, P};
  auto eff = test::set_up_gas(w, kU);
  long long steps = 0;
  test::run_to_steady_pressure_drop(*eff, w, P, 20000, &steps, 2000);
  std::vector<double> K(kLayers, 0);
  for (std::size_t i = 0; i < P.n_local; ++i)
    K[std::size_t(std::lround((P.pos[i].y - 0.5 * kD) / r.spacing))] += P.force[i].y / 4;
  for (double& k : K) k /= 3 * std::numbers::pi * kMu * kD * kU;
  std::printf("inlet_gap_cells %s: K per layer (bottom first) %.3f %.3f %.3f %.3f after %lld steps\n",
              lbm.contains("inlet_gap_cells") ? lbm["inlet_gap_cells"].dump().c_str() : "default", K[0], K[1], K[2], K[3],
              steps);
  return K;
}
}  // namespace

// Default gap (2 cells): the bottom layer, resting on the floor, carries the force of the layer
// above within 10 % (measured 1.07), and doubling the gap changes it by < 5 % (measured 4 %: the
// inlet's remaining pull on one layer, 0.3 % of a 15-layer bed). With the inlet on the floor
// (gap 0) the bottom layer is overloaded by more than 30 % (measured 67 %): the inlet forces its
// flux through the nodes the spheres cover.
TEST(LbmInletGap, BedRestingOnTheFloorMeetsAUniformApproachFlow) {
  const std::vector<double> def = layer_K(Json::object());
  EXPECT_NEAR(def[2] / def[1], 1, 0.02);  // the inner layers agree: the flow through the array is established
  EXPECT_NEAR(def[0] / def[1], 1, 0.10);
  const std::vector<double> wide = layer_K(Json{{"inlet_gap_cells", 4}});
  EXPECT_NEAR(wide[0] / def[0], 1, 0.05);
  EXPECT_NEAR(wide[1] / def[1], 1, 0.01);
  const std::vector<double> none = layer_K(Json{{"inlet_gap_cells", 0}});
  EXPECT_GT(none[0] / none[1], 1.3);
}

// The gap belongs to a column: asked for without a gas inlet (a periodic box) it is refused,
// naming the field.
TEST(LbmInletGap, GapWithoutAColumnIsRefusedNamingTheField) {
  Rig r = sc_layers_on_floor(Json{{"inlet_gap_cells", 2}});
  r.scene.walls.face = {"open", "open", "periodic", "periodic", "open", "open"};
  World w{r.scene, r.particles};
  try {
    test::set_up_gas(w, kU);
    FAIL() << "inlet_gap_cells was accepted without an inlet";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gas.lbm.inlet_gap_cells"), std::string::npos) << e.what();
  }
}
