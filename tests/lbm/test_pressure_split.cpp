// The pressure split (core/lbm/pressure_split.h): p = p_ref(y) + p', the x-z-mean gradient carried
// by a layer body force G(y) and its solid share given to the particles. The continuum problem is
// unchanged, so on the frozen FCC bed (fcc_bed.h; x/z periodic, Zou-He inlet and outlet) the split
// and unsplit lattices must give the same force where the unsplit lattice is valid, the total gas
// pressure drop (p' + p_ref) must equal the force on the particles over the cross-section (momentum
// balance of a steady periodic bed), and the gas leaves as fast as it enters (mass conservation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "model/frame.h"
#include "lbm/lbm_effect.h"
#include "lbm/pressure_split.h"
#include "scene/scene.h"
#include "fcc_bed.h"

using namespace bedlab;

// The transfer's bookkeeping: the layer means move into p_ref = (dbar - dbar_outlet) / 3, the shift
// removes exactly that from the lattice (none at the outlet layer): a linear density profile gives
// p_ref(0) = its drop / 3, and a checkpoint restores it bitwise.
TEST(LbmPressureSplit, TransferMovesTheLayerMeanDensityIntoTheReferencePressure) {
  const int ny = 12;
  lbm::PressureSplit ps(ny);
  std::vector<double> d(ny);
  for (int y = 0; y < ny; ++y) d[y] = 0.02 - 0.001 * y;
  int transfers = 0;
  for (int k = 0; k < 2 * lbm::PressureSplit::kTransferEvery; ++k) transfers += ps.step();
  EXPECT_EQ(transfers, 2);
  ps.transfer(d);
  EXPECT_NEAR(ps.p_ref(0), 0.011 / 3, 1e-15);
  EXPECT_EQ(ps.p_ref(ny - 1), 0.0);
  EXPECT_EQ(ps.shift()[ny - 1], 0.0);
  for (int y = 0; y < ny; ++y) {
    EXPECT_NEAR(ps.shift()[y], d[y] - d[ny - 1], 1e-15);
    EXPECT_NEAR(ps.p_ref(y), (d[y] - d[ny - 1]) / 3, 1e-15) << "layer " << y;
  }
  std::vector<double> st;
  ps.export_state(st);
  lbm::PressureSplit back(ny);
  back.import_state(st);
  for (int y = 0; y < ny; ++y) EXPECT_EQ(back.p_ref(y), ps.p_ref(y));
  EXPECT_THROW(back.import_state(std::vector<double>(3)), std::invalid_argument);
}

namespace {
struct SplitPoint {
  double force_per_area, gas_dp, outflow, p_ref, density_range;
  long long steps;
};

// Steady frozen FCC bed at U with gas.lbm options `lbm`: force / area, the gas pressure drop from the
// slice (x mean, one FCC cell below the bed to 1.5 cells above; p' + p_ref), outflow / inflow.
SplitPoint fcc_point(double U, Json lbm, long long max_steps = 30000) {
  const double eps = 0.427;
  const test::FccBed bed = test::frozen_fcc_bed(eps, 10, lbm);
  Particles P = bed.particles;
  World w{bed.scene, P};
  auto eff = test::set_up_gas(w, U);
  SplitPoint out{};
  out.force_per_area = test::run_to_steady_pressure_drop(*eff, w, P, max_steps, &out.steps);
  Frame fr;
  eff->fill_frame(fr);
  const GasSlice& sl = *fr.slice;
  const auto& pr = sl.values.at("pressure_Pa");
  auto row_mean = [&](double y) {
    const int j = int((y - sl.origin_v) / sl.dv);
    double s = 0;
    for (int i = 0; i < sl.nu; ++i) s += pr[std::size_t(j) * sl.nu + i];
    return s / sl.nu;
  };
  const double a = bed.a_m;
  out.gas_dp = row_mean(1.0 * a) - row_mean((2 + 6 + 1.5) * a);
  const GasField3D& fd = *fr.field;
  const int jo = int((2 + 6 + 1.5) * a / fd.spacing.y);
  double flux = 0;
  for (int k = 0; k < fd.nz; ++k)
    for (int i = 0; i < fd.nx; ++i)
      flux += fd.values.at("gas_velocity_y_m_per_s")[(std::size_t(k) * fd.ny + jo) * fd.nx + i];
  out.outflow = U > 0 ? flux / (fd.nx * fd.nz) / U : flux / (fd.nx * fd.nz);
  out.p_ref = w.diagnostics.count("lbm_pressure_ref_Pa") ? w.diagnostics.at("lbm_pressure_ref_Pa") : 0.0;
  out.density_range = w.diagnostics.count("lbm_lattice_density_range") ? w.diagnostics.at("lbm_lattice_density_range") : 0.0;
  std::printf("  %-8s U %.3f: F/A %.5f Pa, gas dP %.5f Pa, p_ref %.5f Pa, outflow/inflow %.5f, lattice drho range %.2e, %lld steps\n",
              lbm.value("pressure_split", "none").c_str(), U, out.force_per_area, out.gas_dp, out.p_ref, out.outflow,
              out.density_range, out.steps);
  return out;
}

Json options(const char* split) {
  return Json{{"solid_term", "owen_sc3"}, {"solid_fraction", "sampling"}, {"collision", "trt"},
              {"trt_magic", 0.01},        {"max_lattice_velocity", 0.05}, {"pressure_split", split}};
}
}  // namespace

// At U = 0.05 m/s the bed needs 2.9 Pa, a lattice density change of 0.2 % unsplit: there the split
// must reproduce the unsplit force within 0.5 %. Split: gas dP = F/A within 1 %, outflow = inflow
// within 0.1 %, and p_ref carries the pressure drop (the lattice's own p' keeps < 5 % of it).
TEST(LbmPressureSplit, FrozenFccBedSplitMatchesUnsplitAndBalancesMomentumAndMass) {
  const SplitPoint none = fcc_point(0.05, options("none"));
  const SplitPoint split = fcc_point(0.05, options("feedback"));
  EXPECT_NEAR(split.force_per_area / none.force_per_area, 1, 0.005);
  EXPECT_NEAR(split.gas_dp / split.force_per_area, 1, 0.01);
  EXPECT_NEAR(split.outflow, 1, 0.001);
  EXPECT_NEAR(split.p_ref / split.gas_dp, 1, 0.05);
}

// At U = 0 nothing pushes the gas: with the split on, the velocity stays at round-off and neither
// p' nor p_ref builds up.
TEST(LbmPressureSplit, FrozenFccBedAtRestStaysAtRest) {
  const SplitPoint rest = fcc_point(0.0, options("feedback"), 2000);
  EXPECT_LT(std::abs(rest.outflow), 1e-9);
  EXPECT_LT(std::abs(rest.p_ref), 1e-9);
  EXPECT_LT(std::abs(rest.gas_dp), 1e-9);
}

// Mass through the particles: on the frozen FCC bed at U = 0.2 m/s with the Noble-Torczynski term
// and sampled fractions, the outflow must equal the inflow within 0.5 % (with g^eq_-i(u) on fully
// covered nodes the particle interiors kept 9 % of the gas), and the gas dP must equal F/A.
TEST(LbmPressureSplit, FrozenFccBedNobleTorczynskiKeepsNoGasInsideParticles) {
  const SplitPoint nt = fcc_point(0.2, Json{{"solid_term", "noble_torczynski"}, {"solid_fraction", "sampling"}});
  EXPECT_NEAR(nt.outflow, 1, 0.005);
  EXPECT_NEAR(nt.gas_dp / nt.force_per_area, 1, 0.01);
}
