// Drag closures against independent numbers: Stokes and single-sphere limits, Ergun, values of
// Beetstra's eq. (11) evaluated separately (Python, straight from the printed formula).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/correlations.h"
#include "cfd/beetstra_drag.h"
#include "cfd/difelice_drag.h"
#include "cfd/drag_law.h"
#include "cfd/gidaspow_drag.h"
#include "common/errors.h"

namespace bedlab::cfd {
namespace {

constexpr double kRho = 1.14, kMu = 1.8e-5, kD = 0.9e-3;

DragInput input(double eps, double re) {  // slip chosen so that rho eps slip d / mu = re
  DragInput in;
  in.eps = eps;
  in.d = kD;
  in.rho = kRho;
  in.mu = kMu;
  in.slip = re * kMu / (kRho * eps * kD);
  return in;
}

TEST(Beetstra, StokesLimitOfASingleSphereIsStokesDrag) {
  BeetstraDrag b;
  // F(phi = 0, Re -> 0) = 1: F_d = 3 pi mu d (u - v). Tolerance 1e-12 relative.
  EXPECT_NEAR(b.coefficient(input(1.0, 0.0)) / (3 * std::numbers::pi * kMu * kD), 1.0, 1e-12);
  EXPECT_NEAR(BeetstraDrag::normalised(1.0, 0.0), 1.0, 1e-15);
}

TEST(Beetstra, MatchesSeparatelyEvaluatedFormula) {
  // Python evaluation of eq. (11) (numbers in the comments of beetstra_drag.h), 1e-12 relative.
  EXPECT_NEAR(BeetstraDrag::normalised(0.427, 13.68) / 36.73479248005029, 1.0, 1e-12);
  EXPECT_NEAR(BeetstraDrag::normalised(0.42, 1.0) / 33.277802065056875, 1.0, 1e-12);
  EXPECT_NEAR(BeetstraDrag::normalised(0.8, 50.0) / 8.915849379951062, 1.0, 1e-12);
  // beta_p = 3 pi mu d eps F.
  BeetstraDrag b;
  EXPECT_NEAR(b.coefficient(input(0.427, 13.68)) / (3 * std::numbers::pi * kMu * kD * 0.427 * 36.73479248005029), 1.0, 1e-12);
}

TEST(Beetstra, FiniteAtZeroSlipAndInTheClampedRange) {
  BeetstraDrag b;
  for (double eps : {0.05, 0.3, 0.42, 0.9, 1.0})
    for (double re : {0.0, 1e-300, 1e-8, 1.0, 1e3, 1e5}) EXPECT_TRUE(std::isfinite(b.coefficient(input(eps, re))));
}

TEST(Beetstra, PolydisperseCorrectionIsNeutralForTheMeanSize) {
  BeetstraDrag poly(true), mono(false);
  DragInput in = input(0.42, 5.0);
  in.d_mean = in.d;
  EXPECT_NEAR(poly.coefficient(in) / mono.coefficient(in), 1.0, 1e-14);
  // Larger particles than the mean feel more drag per Stokes drag (g(y) increasing in y).
  EXPECT_GT(BeetstraDrag::size_factor(0.42, 1.05), 1.0);
  EXPECT_LT(BeetstraDrag::size_factor(0.42, 0.95), 1.0);
}

TEST(Gidaspow, DenseBranchGivesErgunPressureGradient) {
  // Uniform bed: -dp/dy = n F_d / eps must be Ergun's 150 mu phi^2 U/(eps^3 d^2) + 1.75 phi rho U^2/(eps^3 d).
  GidaspowDrag g;
  for (double eps : {0.36, 0.42, 0.6, 0.8})
    for (double U : {0.01, 0.1, 0.3}) {
      DragInput in = input(eps, 0);
      in.slip = U / eps;
      const double phi = 1 - eps, vp = std::numbers::pi * kD * kD * kD / 6, n = phi / vp;
      const double dpdl = n * g.coefficient(in) * in.slip / eps;
      const double ergun = ergun_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRho);
      EXPECT_NEAR(dpdl / ergun, 1.0, 1e-12) << "eps " << eps << " U " << U;
    }
}

TEST(Gidaspow, DiluteLimitIsSchillerNaumannSingleSphere) {
  GidaspowDrag g;
  const double re = 50;
  DragInput in = input(1.0, re);
  const double cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
  const double f_single = cd * std::numbers::pi * kD * kD / 8 * kRho * in.slip * in.slip;
  EXPECT_NEAR(g.coefficient(in) * in.slip / f_single, 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(g.coefficient(input(1.0, 0.0))));
}

TEST(DiFelice, SingleSphereIsDallavalleDrag) {
  DiFeliceDrag df;
  const double re = 100;
  DragInput in = input(1.0, re);
  const double cd = dallavalle_drag_coefficient(re);
  EXPECT_NEAR(df.coefficient(in) * in.slip / (cd * std::numbers::pi * kD * kD / 8 * kRho * in.slip * in.slip), 1.0, 1e-12);
}

TEST(DiFelice, VoidageExponentAtItsMaximumHindrance) {
  // At log10 Re = 1.5 the exponent is chi = 3.7 - 0.65 = 3.05; drag part F_d = eps F_total.
  DiFeliceDrag df;
  const double re = std::pow(10.0, 1.5), eps = 0.5;
  DragInput in = input(eps, re);
  const double U = eps * in.slip;
  const double cd = dallavalle_drag_coefficient(re);
  const double f_total = 0.5 * cd * kRho * std::numbers::pi * kD * kD / 4 * U * U * std::pow(eps, -3.05);
  EXPECT_NEAR(df.coefficient(in) * in.slip / (eps * f_total), 1.0, 1e-12);
}

TEST(DragFactory, PicksByNameAndRejectsOthers) {
  EXPECT_EQ(make_drag_law("beetstra")->name(), "beetstra");
  EXPECT_EQ(make_drag_law("gidaspow")->name(), "gidaspow");
  EXPECT_EQ(make_drag_law("difelice")->name(), "difelice");
  try {
    make_drag_law("stokes");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "gas.drag");
  }
  EXPECT_THROW(make_drag_law("gidaspow", true), InputError);
}

}  // namespace
}  // namespace bedlab::cfd
