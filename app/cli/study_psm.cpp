// Simple-cubic array runs of the PSM convergence study (study_psm.h).
#include "study_psm.h"

#include <numbers>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "common/correlations.h"
#include "lbm/lattice.h"
#include "lbm/lbm_params.h"

namespace bedlab::cli::study {
namespace {
constexpr double kPi = std::numbers::pi;
}

std::string PsmSet::label() const {
  char b[96];
  const char* t = term == lbm::SolidTerm::OwenSC2   ? "SC2"
                  : term == lbm::SolidTerm::OwenSC3 ? "SC3"
                                                    : "NT";
  std::string col = collision == lbm::Collision::BGK ? "BGK" : "TRT";
  if (collision == lbm::Collision::TRT) {
    char m[24];
    std::snprintf(m, sizeof m, " %.3g", trt_magic);
    col += m;
  }
  if (fraction == lbm::FractionMethod::Sampling)
    std::snprintf(b, sizeof b, "%s, %s, sampling %d", col.c_str(), t, sampling_depth);
  else
    std::snprintf(b, sizeof b, "%s, %s, closed form", col.c_str(), t);
  return b;
}

PsmSet study_pick() {
  PsmSet s;
  s.collision = lbm::Collision::BGK;
  s.term = lbm::SolidTerm::NobleTorczynski;
  s.fraction = lbm::FractionMethod::Sampling;
  s.sampling_depth = 4;
  return s;
}

PsmSet default_psm_set() {
  const lbm::LbmParams p = lbm::parse_lbm_params(Json::object(), 0);
  PsmSet s;
  s.collision = p.collision;
  s.trt_magic = p.trt_magic;
  s.term = p.psm.term;
  s.fraction = p.fraction.method;
  s.sampling_depth = p.fraction.samples_per_axis;
  return s;
}

ArrayResult run_array(const ArrayCase& c) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const std::clock_t c0 = std::clock();
  ArrayResult r;
  r.K_ref = zick_homsy_simple_cubic_K(c.phi);
  const int L = std::max(3, int(std::lround(c.N * std::cbrt(kPi / (6 * c.phi)))));
  const double d = L * std::cbrt(6 * c.phi / kPi), a = d / 2, nu = (c.tau - 0.5) / 3;
  r.L = L;
  r.N = d;
  // Stokes regime: particle Reynolds number U d / nu = 0.01 (inertia enters K at O(Re^2) for this
  // symmetric array). g from the reference K, so U lands near that target.
  const double U_guess = 0.01 * nu / d, cells = double(L) * L * L;
  const double g = 6 * kPi * nu * a * r.K_ref * U_guess / cells;
  lbm::LatticeSpec s;
  s.nx = s.ny = s.nz = L;
  s.collision = c.set.collision;
  s.tau = c.tau;
  s.trt_magic = c.set.trt_magic;
  s.body_force = {g, 0, 0};
  lbm::Lattice<double> lat(s);
  lat.fill_equilibrium(0, {U_guess, 0, 0});  // the mean flow starts at the reference's answer
  const double h = std::floor(0.5 * L) + 0.5;  // a node centre near the middle
  std::vector<lbm::ParticleState> parts{{{h + c.offset.x, h + c.offset.y, h + c.offset.z}, {}, {}, a}};
  lbm::SolidMapper mapper;
  lbm::SolidNodes nodes;
  lbm::SolidMapOptions mo;
  mo.method = c.set.fraction;
  mo.samples_per_axis = c.set.sampling_depth;
  mapper.map(s, parts, mo, nodes);
  lbm::PsmOptions po;
  po.term = c.set.term;
  const double wb = lbm::weight_sum(nodes, 0, c.tau, po.weighting);
  std::vector<Vec3> F, Tq;
  // The mean flow relaxes to steady state with the time constant T = L^3 / (6 pi nu a K) (momentum
  // of the box over the drag coefficient); one block is a third of it, and at least two periods
  // of a sound wave across the box, so a block average suppresses the acoustic ringing.
  const double T = cells / (6 * kPi * nu * a * r.K_ref);
  // Even length: some solid terms make the force alternate from step to step (period 2).
  const int block = 2 * std::max({10, int(std::ceil(T / 6)), int(std::ceil(std::sqrt(3.0) * L))});
  const int sample_every = std::max(1, block / 50);
  double K_prev = 0, d_prev = 0, K = 0;
  int ok = 0;
  const long long max_steps = std::max<long long>(2000, (long long)(c.max_time_constants * T));
  for (long long b = 0; r.steps < max_steps; ++b) {
    double fsum = 0, usum = 0, bal = 0;
    int ns = 0;
    for (int k = 0; k < block; ++k) {
      lat.stream_collide();
      lbm::psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
      fsum += F[0].x + g * wb;
      if (k % sample_every == 0 || k == block - 1) {
        double u = 0;
        for (int z = 0; z < L; ++z)
          for (int y = 0; y < L; ++y)
            for (int x = 0; x < L; ++x) u += lat.macroscopic(x, y, z).ux;
        usum += u / cells;
        ++ns;
      }
      if (k >= block - 2) bal += 0.5 * (F[0].x + g * wb - g * cells) / (g * cells);  // over the last 2 steps
    }
    r.steps += block;
    r.balance = bal = std::abs(bal);
    K = (fsum / block) / (6 * kPi * nu * a * (usum / ns));
    if (c.trace) std::fprintf(stderr, "  step %lld K %.6f U/U_guess %.5f balance %.2e\n", r.steps, K, usum / ns / U_guess, bal);
    if (!std::isfinite(K) || (b > 4 && bal > 10)) {
      r.blew_up = true;
      break;
    }
    const double dK = K - K_prev;
    // Stopping rule: two blocks in a row whose predicted remaining change is below tol K, the
    // remainder taken as the geometric tail dK r / (1 - r), r = dK / dK_prev (one decaying mode).
    if (b >= 2) {
      const double q = d_prev != 0 ? dK / d_prev : 0;
      const double tail = (q > 0 && q < 0.9) ? dK * q / (1 - q) : (std::abs(dK) < 0.1 * c.tol * std::abs(K) ? 0 : 1e300);
      if (std::abs(tail) < c.tol * std::abs(K) && std::abs(dK) < 10 * c.tol * std::abs(K)) {
        if (++ok >= 2) {
          K += tail;
          r.steady = true;
          break;
        }
      } else {
        ok = 0;
      }
    }
    d_prev = dK;
    K_prev = K;
  }
  r.K = K;
  r.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  r.cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace bedlab::cli::study
