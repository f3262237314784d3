// Hard CFD-DEM cases (gas.model = "cfd") through the public Simulation. The scene's y_min face is
// the gas inlet; for the particles it is turned into a wall after parsing (as tests/cfd do), so
// that they rest on the distributor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "stability_util.h"

namespace bedlab::stability {
namespace {

Scene cfd_scene(const Vec3& box, int n, double U, const Json& cfd, bool floor_wall = true,
                double rho_gas = 1.14, double mu_gas = 1.8e-5) {
  Json j = dem_scene(box, n, 0.9, 0.1);
  j["walls"] = {{"y_min", "open"}, {"y_max", "open"}};
  j["gas"] = {{"model", "cfd"}, {"density_kg_per_m3", rho_gas}, {"viscosity_Pa_s", mu_gas},
              {"inlet", {{"velocity_m_per_s", U}}}, {"cfd", cfd}};
  Scene s = parse_scene(j);
  if (floor_wall) s.walls.face[2] = "wall";
  return s;
}

const cfd::CfdGasEffect& gas(const Simulation& sim) {
  auto* g = find_effect<cfd::CfdGasEffect>(sim);
  if (!g) throw std::runtime_error("gas:cfd not built");
  return *g;
}

// Superficial gas flux through the horizontal face layer y = m h_y (m^3/s).
double layer_flux(const cfd::GasState& s, int m) {
  const cfd::Grid& g = s.grid;
  double q = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int i = 0; i < g.n[0]; ++i) {
      const int f = (k * (g.n[1] + 1) + m) * g.n[0] + i;
      q += s.face_eps(1, f) * s.vel[1][f] * g.h[0] * g.h[2];
    }
  return q;
}

// A cubic lattice of particles in the bottom of the box, spacing 1.25 d.
std::vector<Vec3> bottom_lattice(const Vec3& box, int nx, int ny, int nz) {
  std::vector<Vec3> pos;
  const double a = 1.25 * kD;
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i)
        pos.push_back({0.5 * box.x + (i - 0.5 * (nx - 1)) * a, 0.6 * kD + j * a, 0.5 * box.z + (k - 0.5 * (nz - 1)) * a});
  return pos;
}

// U = 1 m/s, ~5 U_mf for 1 mm / 1000 kg/m^3 in air: the bed is blown out of the open top.
// Expectation: no exception; SIMPLE converges on every sampled step; gas mass conserved (the
// superficial flux through the top face layer equals U A within 1e-4); every particle either in
// the box or above it (none through the bottom wall or the sides); particle speed bounded by
// the fastest interstitial gas U / eps_min plus g t.
TEST(StabilityCfd, InletOneMeterPerSecondStaysBounded) {
  const Vec3 box{0.009, 0.018, 0.009};
  const std::vector<Vec3> pos = bottom_lattice(box, 4, 3, 4);
  Scene s = cfd_scene(box, int(pos.size()), 1.0, Json::object());
  Simulation sim(s, place(pos));
  const double area = box.x * box.z;
  for (int k = 0; k < 8000; ++k) {  // 20 ms
    sim.step();
    if (k % 500 != 0) continue;
    const auto& d = sim.diagnostics();
    ASSERT_EQ(d.at("gas_simple_converged"), 1.0) << "step " << k;
    ASSERT_TRUE(finite_diagnostics(sim));
    const auto& st = gas(sim).state();
    ASSERT_NEAR(layer_flux(st, st.grid.n[1]) / (1.0 * area), 1.0, 1e-4) << "step " << k;
  }
  const Particles& p = sim.particles();
  ASSERT_TRUE(finite_state(p));
  const double vmax = 1.0 / 0.3 + kG * sim.time_s();
  for (std::size_t i = 0; i < p.n_local; ++i) {
    EXPECT_GT(p.pos[i].y, 0.0);
    EXPECT_GT(p.pos[i].x, 0.0);
    EXPECT_LT(p.pos[i].x, box.x);
    EXPECT_GT(p.pos[i].z, 0.0);
    EXPECT_LT(p.pos[i].z, box.z);
    EXPECT_LT(norm(p.vel[i]), vmax);
  }
}

// Void fraction -> 0: 60 frozen particles stacked on one cell centre (raw eps = 1 - 60 V_p / V_cell
// = -0.16). Expectation: eps clamped at gas.cfd.min_void_fraction = 0.3 exactly in that cell
// (gas_clamped_cells = 1), other cells 1; SIMPLE converges; fluid forces and the pressure drop
// finite and positive.
TEST(StabilityCfd, OverPackedCellIsClamped) {
  const Vec3 box{0.009, 0.018, 0.009};
  std::vector<Vec3> pos(60, Vec3{0.0045, 0.0045, 0.0045});  // centre of cell (1, 1, 1)
  for (std::size_t i = 0; i < pos.size(); ++i) pos[i].x += 1e-6 * double(i);  // not exactly coincident
  Json j = dem_scene(box, 60, 0.9, 0.1);
  j["walls"] = {{"y_min", "open"}, {"y_max", "open"}};
  j["effects"] = {{"dem", false}};
  j["gas"] = {{"model", "cfd"}, {"inlet", {{"velocity_m_per_s", 0.3}}}};
  Simulation sim(parse_scene(j), place(pos));
  for (int k = 0; k < 400; ++k) sim.step();
  const auto& g = gas(sim);
  const auto& eps = g.state().eps;
  const int c = g.state().grid.cell(1, 1, 1);
  EXPECT_EQ(eps[c], 0.3);
  for (std::size_t k = 0; k < eps.size(); ++k)
    if (int(k) != c) EXPECT_EQ(eps[k], 1.0) << "cell " << k;
  EXPECT_EQ(sim.diagnostics().at("gas_clamped_cells"), 1.0);
  EXPECT_EQ(sim.diagnostics().at("gas_simple_converged"), 1.0);
  EXPECT_TRUE(finite_diagnostics(sim));
  EXPECT_GT(sim.diagnostics().at("pressure_drop_Pa"), 0.0);
  EXPECT_TRUE(finite_state(sim.particles()));
  EXPECT_GT(sim.diagnostics().at("fluid_force_per_area_Pa"), 0.0);
}

// Void fraction -> 1: a two-layer bed under a freeboard of empty cells. Expectation: eps = 1
// exactly above the bed, no drag there; gas mass conserved layer by layer (each horizontal face
// layer carries U A within 1e-4); all finite.
TEST(StabilityCfd, EmptyFreeboardHasUnitVoidFraction) {
  const Vec3 box{0.009, 0.018, 0.009};
  const std::vector<Vec3> pos = bottom_lattice(box, 4, 2, 4);
  Scene s = cfd_scene(box, int(pos.size()), 0.2, Json::object());
  Simulation sim(s, place(pos));
  for (int k = 0; k < 2000; ++k) sim.step();
  const auto& st = gas(sim).state();
  const cfd::Grid& g = st.grid;
  for (int j = 2; j < g.n[1]; ++j)
    for (int k = 0; k < g.n[2]; ++k)
      for (int i = 0; i < g.n[0]; ++i) {
        EXPECT_EQ(st.eps[g.cell(i, j, k)], 1.0) << i << " " << j << " " << k;
        EXPECT_EQ(st.drag_coef[g.cell(i, j, k)], 0.0);
      }
  for (int m = 0; m <= g.n[1]; ++m) EXPECT_NEAR(layer_flux(st, m) / (0.2 * box.x * box.z), 1.0, 1e-4) << "layer " << m;
  EXPECT_TRUE(finite_diagnostics(sim));
  EXPECT_TRUE(finite_state(sim.particles()));
}

// A particle reaching the outlet: launched upwards at 1 m/s through the open top in a gas at
// U = 0.2 m/s. Expectation: it leaves (y > box height), is no longer coupled (held force 0 once
// its centre is outside), the run goes on with finite gas and the empty column's eps = 1.
TEST(StabilityCfd, ParticleLeavesThroughOutlet) {
  const Vec3 box{0.009, 0.018, 0.009};
  Scene s = cfd_scene(box, 1, 0.2, Json::object());
  Simulation sim(s, place({{0.0045, 0.016, 0.0045}}));
  Particles& p = sim.particles();
  p.vel[0] = {0, 1.0, 0};
  sim.restore(p, 0, 0);
  for (int k = 0; k < 4000; ++k) sim.step();
  const Particles& q = sim.particles();
  ASSERT_TRUE(finite_state(q));
  EXPECT_GT(q.pos[0].y, box.y + 0.5 * kD);
  const auto& g = gas(sim);
  EXPECT_EQ(norm(g.held_forces()[0]), 0.0);
  for (double e : g.state().eps) EXPECT_EQ(e, 1.0);
  EXPECT_TRUE(finite_diagnostics(sim));
}

// Density ratio rho_p / rho_g = 10 and 10^4: one particle settling from rest in still fluid
// (U = 0) of viscosity 5.6e-3 Pa s (Stokes relaxation time tau_p = rho_p d^2 / (18 mu) = 10 ms,
// Re < 2). Expectation: the held explicit drag stays stable -- the fall speed rises monotonically
// (no overshoot) and never exceeds the Stokes terminal speed u_St = (rho_p - rho_g) g d^2 / (18 mu)
// by more than 1 % (hindrance by the cell's void fraction, the return flow and Re > 0 only slow
// it); after 6 tau_p it is above 0.5 u_St; all finite.
void check_density_ratio(double ratio) {
  const double mu = 5.6e-3, rho_g = kRho / ratio;
  const Vec3 box{0.004, 0.016, 0.004};
  Json cfd = {{"cells", {2, 8, 2}}, {"min_void_fraction", 0.6}, {"dem_substeps", 20}};
  Scene s = cfd_scene(box, 1, 0.0, cfd, true, rho_g, mu);
  Simulation sim(s, place({{0.002, 0.014, 0.002}}));
  const double u_st = (kRho - rho_g) * kG * kD * kD / (18 * mu);
  double prev = 0, worst_drop = 0;
  const double tau_p = kRho * kD * kD / (18 * mu);
  while (sim.time_s() < 6 * tau_p) {
    sim.step();
    const double v = -sim.particles().vel[0].y;
    ASSERT_LE(v, 1.01 * u_st) << "t = " << sim.time_s() << " ratio " << ratio;
    worst_drop = std::max(worst_drop, prev - v);
    prev = v;
  }
  ASSERT_TRUE(finite_state(sim.particles()));
  EXPECT_GT(prev, 0.5 * u_st) << "ratio " << ratio;
  EXPECT_LT(worst_drop, 1e-3 * u_st) << "fall speed oscillates, ratio " << ratio;
  EXPECT_TRUE(finite_diagnostics(sim));
  std::printf("[ info ] density ratio %g: v(6 tau_p) / u_Stokes = %.4f\n", ratio, prev / u_st);
}
TEST(StabilityCfd, DensityRatio10) { check_density_ratio(10); }
TEST(StabilityCfd, DensityRatio1e4) { check_density_ratio(1e4); }

// A fluid step too long for the held explicit drag at a dense, viscous state is refused with
// the field to change and the allowed value.
TEST(StabilityCfd, TooLongFluidStepIsRefusedNamingTheField) {
  const Vec3 box{0.004, 0.016, 0.004};
  Json cfd = {{"cells", {2, 8, 2}}, {"dem_substeps", 400}};
  Scene s = cfd_scene(box, 1, 0.0, cfd, true, 100, 5.6e-3);
  InputError e = expect_input_error([&] { Simulation sim(s, place({{0.002, 0.014, 0.002}})); });
  EXPECT_EQ(e.field(), "gas.cfd.dem_substeps");
  EXPECT_NE(std::string(e.what()).find("particle drag relaxation time"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace bedlab::stability
