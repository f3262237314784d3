// gas.lbm.outlet_height_m: the gas lattice ends at a Zou-He outlet below the box top. The lattice
// is then that much shorter, the gas above is not simulated, and a particle that would leave the
// gas is an error naming the field, never a particle silently left without gas.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/errors.h"
#include "lbm/lbm_effect.h"
#include "model/frame.h"
#include "fcc_bed.h"

using namespace bedlab;

namespace {
// The frozen FCC bed (fcc_bed.h: 2 FCC cells of gas below the 6-cell bed, 3 above) with its outlet
// at `cells_above_bed_bottom` FCC cells (of the 11-cell box).
test::FccBed bed_with_outlet(double fcc_cells) {
  test::FccBed probe = test::frozen_fcc_bed(0.427, 10);
  return test::frozen_fcc_bed(0.427, 10, Json{{"outlet_height_m", fcc_cells * probe.a_m}});
}
}  // namespace

// Outlet at 9.5 FCC cells: the lattice is 95 nodes tall (10 nodes per cell) instead of 110, and
// the trimmed bed still carries the same force as the full box within 1 % after 1500 steps at
// U = 0.05 m/s (the freeboard is plug flow).
TEST(LbmOutletHeight, TrimmedLatticeEndsAtTheOutletAndCarriesTheSameForce) {
  auto force_after = [](test::FccBed bed, int* ny) {
    Particles P = bed.particles;
    World w{bed.scene, P};
    auto eff = test::set_up_gas(w, 0.05);
    long long steps = 0;
    const double fa = test::run_to_steady_pressure_drop(*eff, w, P, 1500, &steps, 1500);
    Frame fr;
    eff->fill_frame(fr);
    *ny = fr.slice->nv;
    return fa;
  };
  int ny_full = 0, ny_trim = 0;
  const double full = force_after(test::frozen_fcc_bed(0.427, 10), &ny_full);
  const double trim = force_after(bed_with_outlet(9.5), &ny_trim);
  EXPECT_EQ(ny_full, 110);
  EXPECT_EQ(ny_trim, 95);
  EXPECT_NEAR(trim / full, 1, 0.01);
}

// A packing that already reaches the outlet is refused at set-up (exit 2), naming the field; a
// particle that rises to it during the run stops the run (exit 3, outputs kept), naming the
// particle and the field.
TEST(LbmOutletHeight, ParticleAtTheOutletIsAClearErrorNamingTheField) {
  {
    test::FccBed bed = bed_with_outlet(7.0);  // the bed reaches 8 cells
    World w{bed.scene, bed.particles};
    try {
      test::set_up_gas(w, 0.05);
      FAIL() << "a packing above the outlet was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("gas.lbm.outlet_height_m"), std::string::npos) << e.what();
    }
  }
  {
    test::FccBed bed = bed_with_outlet(10.0);
    Particles P = bed.particles;
    World w{bed.scene, P};
    auto eff = test::set_up_gas(w, 0.05);
    eff->add_forces(w);
    P.pos[5].y = 9.9 * bed.a_m;
    w.step = 1;
    try {
      eff->add_forces(w);
      FAIL() << "a particle at the outlet was left without gas";
    } catch (const NumericalError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("gas.lbm.outlet_height_m"), std::string::npos) << m;
      EXPECT_NE(m.find("particle 5"), std::string::npos) << m;
    }
  }
  {
    test::FccBed bed = bed_with_outlet(12.0);  // above the 11-cell box
    World w{bed.scene, bed.particles};
    EXPECT_THROW(test::set_up_gas(w, 0.05), InputError);
  }
}

// A particle that crosses more than a lattice cell per LBM step (the gas diverged around it) stops
// the run before it reaches the outlet, naming the particle and the fields to change.
TEST(LbmOutletHeight, ParticleOutrunningTheLatticeIsNamedAsADivergence) {
  test::FccBed bed = bed_with_outlet(10.0);
  Particles P = bed.particles;
  World w{bed.scene, P};
  auto eff = test::set_up_gas(w, 0.05);
  eff->add_forces(w);
  P.vel[5] = {0, 1e3, 0};  // 1 km/s: thousands of cells per LBM step
  w.step = 1;
  try {
    eff->add_forces(w);
    FAIL() << "a particle outrunning the lattice was not stopped";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 5"), std::string::npos) << m;
    EXPECT_NE(m.find("diverged"), std::string::npos) << m;
    EXPECT_NE(m.find("gas.lbm.max_lattice_velocity"), std::string::npos) << m;
  }
}
