// LBM benchmark (see lbm_benchmark.h).
// Table 1 box (32 d x 64 d x 6 d), no-slip x/z walls, Zou-He inlet (u = 0.02) and outlet.
// Fluid only: `steps` plain lattice steps. Coupled: the Table 1 bed (6144 spheres, loose random
// packing below 26.1 mm) mapped to solid fractions every step and the partially-saturated step;
// unless coupled_only, each coupled step is preceded by one fluid-only step on the same lattice,
// so the two are timed interleaved in one run (coupled_over_fluid: median over the pairs of
// coupled / fluid wall time). The coupled step splits into map (the solid map), psm (psm_collide:
// the lattice sweep with the PSM update fused in, forces and torques) and rest (the step's other
// work: the split-step calls, the force vectors). Moving: every particle carries a random velocity
// and angular velocity of fluidised-bed size and its centre advances every LBM step (not timed:
// that is the DEM's work), so the map changes each step as in a run.
// cpu_seconds_per_step is the process CPU time (all threads): on a loaded machine
// mlups_per_cpu_thread = cells / (cpu time / threads) estimates the speed with the cores to itself.
// Memory traffic: bytes_per_node_update is the two-lattice sweep's DRAM traffic per fluid node
// (19 populations read and written, plus the write-allocate read with plain stores);
// fluid_fraction_of_triad compares bytes x the fluid node rate with the same run's triad counted
// the same way (non-temporal triad for non-temporal stores, the write-allocate-counted triad for
// plain stores). force_torque_hash: FNV-1a of the bits of all forces and torques after the last
// coupled step (equal = bit-identical).
#include "lbm_benchmark.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <ctime>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "aa_lattice.h"
#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"
#include "random_bed.h"
#include "triad.h"

namespace bedlab::bench {
namespace {

using namespace bedlab::lbm;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

const char* method_name(FractionMethod m) {
  switch (m) {
    case FractionMethod::ClosedForm: return "closed_form";
    case FractionMethod::Sampling: return "sampling";
    default: return "table";
  }
}
const char* term_name(SolidTerm t) {
  switch (t) {
    case SolidTerm::NobleTorczynski: return "noble_torczynski";
    case SolidTerm::OwenSC2: return "owen_sc2";
    default: return "owen_sc3";
  }
}

template <class T>
std::string run(const LbmBenchOptions& o, int threads) {
  const double N = o.cells_per_diameter;
  bool coupled = o.coupled;
  LatticeSpec s;
  s.nx = int(32 * N + 0.5);
  s.ny = int(64 * N + 0.5);
  s.nz = int(6 * N + 0.5);
  s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
  if (o.cube > 0) {
    s.nx = s.ny = s.nz = o.cube;
    s.bc = {Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic};
    coupled = false;
  }
  const bool moving = coupled && o.moving;
  const bool interleave = coupled && !o.coupled_only;
  s.collision = o.collision;
  s.tau = 0.53;
  s.trt_magic = o.trt_magic;
  Lattice<T> lat(s);
  lat.set_streaming_stores(!o.plain_stores);
  lat.fill_equilibrium(0, {0, 0.02, 0});
  lat.set_inlet_velocity({0, 0.02, 0});
  SolidMapper mapper;
  SolidNodes nodes;
  std::vector<ParticleState> parts;
  std::vector<Vec3> F, Tq;
  // Table 1: d = 0.9 mm, box 28.8 x 57.6 x 5.4 mm, 6144 spheres; lattice units x / dx, dx = d / N.
  // The step dt follows from tau and the Table 1 gas (air, mu 1.8e-5 Pa s, rho 1.14 kg/m^3):
  // nu_lat = (tau - 1/2) / 3 = nu dt / dx^2.
  const double d = 0.9e-3, dx = d / N, nu = 1.8e-5 / 1.14, dt = (s.tau - 0.5) / 3 * dx * dx / nu;
  const double v_lat = o.speed_m_per_s * dt / dx, w_lat = o.speed_m_per_s / (0.5 * d) * dt;
  if (coupled) {
    auto centres = bedlab::lbm::testing::random_bed(6144, d, {28.8e-3, 57.6e-3, 5.4e-3}, 7, 300);
    for (const auto& c : centres) parts.push_back({c * (1.0 / dx), {}, {}, 0.5 * N});
    if (moving) {  // Gaussian velocity components (rms speed_m_per_s) and angular velocities (rms speed / radius)
      std::mt19937_64 rng(11);
      std::normal_distribution<double> g(0.0, 1.0);
      for (ParticleState& p : parts) {
        p.v = {v_lat * g(rng), v_lat * g(rng), v_lat * g(rng)};
        p.w = {w_lat * g(rng), w_lat * g(rng), w_lat * g(rng)};
      }
    }
  }
  const int n3[3] = {s.nx, s.ny, s.nz};
  auto advance_particles = [&] {  // x += v dt (lattice units), reflected at the box faces
    for (ParticleState& p : parts)
      for (int a = 0; a < 3; ++a) {
        double& x = p.x[a];
        double& v = p.v[a];
        x += v;
        if ((x < p.r && v < 0) || (x > n3[a] - p.r && v > 0)) v = -v;
      }
  };
  const SolidMapOptions& mo = o.map;
  const PsmOptions& po = o.psm;
  std::vector<double> t_fluid, t_coupled, t_map, t_psm, c_fluid, c_coupled, c_map, c_psm, ratio;
  int step_no = 0, maps = 0;
  auto coupled_step = [&](bool record) {
    const int K = std::abs(o.move_every);  // < 0: the same motion with the full map (cross-check)
    if (moving) {
      advance_particles();
    } else if (K > 0) {  // every K-th particle, a different set each step, back and forth by 1e-3 cell
      const double dxs = (step_no / K) % 2 ? -1e-3 : 1e-3;
      for (std::size_t p = std::size_t(step_no % K); p < parts.size(); p += std::size_t(K)) parts[p].x.x += dxs;
    }
    ++step_no;
    const auto t0 = Clock::now();
    const double cm0 = cpu_now();
    if (moving) {
      if (o.full_map) mapper.map(lat.spec(), parts, mo, nodes);
      else if (mapper.map_if_moved(lat.spec(), parts, mo, nodes) && record) ++maps;  // as GasSolver::advance
    } else if (o.move_every > 0) {
      mapper.remap(lat.spec(), parts, mo, nodes);
    } else {
      mapper.map(lat.spec(), parts, mo, nodes);
    }
    const double tm = since(t0), cm = cpu_now() - cm0;
    lat.stream_collide();
    const auto p0 = Clock::now();
    const double cp0 = cpu_now();
    psm_collide(lat, nodes, parts, po, F, Tq);  // runs the pending sweep with the PSM update fused in
    const double tp = since(p0), cp = cpu_now() - cp0;
    lat.finish_step();
    const double tc = since(t0), cc = cpu_now() - cm0;
    if (!record) return;
    t_coupled.push_back(tc);
    c_coupled.push_back(cc);
    t_map.push_back(tm);
    t_psm.push_back(tp);
    c_map.push_back(cm);
    c_psm.push_back(cp);
  };
  auto fluid_step = [&](bool record) {
    const auto t0 = Clock::now();
    const double c0 = cpu_now();
    lat.step();
    if (!record) return;
    t_fluid.push_back(since(t0));
    c_fluid.push_back(cpu_now() - c0);
  };
  // The AA pattern on the same periodic box, from the same state, one AA step after each two-lattice
  // step (odd and even AA steps alternate, so their mean is the AA rate).
  std::unique_ptr<AaPattern> aa;
  std::vector<double> t_aa;
  if (o.aa && o.cube > 0) {
    std::vector<double> g;
    lat.export_state(g);
    if (o.aa_float16 && std::is_same_v<T, float>) {
      auto half = std::make_unique<AaLattice<T, Half>>(s.nx, s.ny, s.nz, lat.rates(), s.collision);
      half->import_post_collision(g);
      aa = std::move(half);
    } else {
      auto same = std::make_unique<AaLattice<T>>(s.nx, s.ny, s.nz, lat.rates(), s.collision);
      same->import_post_collision(g);
      aa = std::move(same);
    }
  }
  auto aa_step = [&](bool record) {
    if (!aa) return;
    const auto t0 = Clock::now();
    aa->step();
    if (record) t_aa.push_back(since(t0));
  };
  auto one = [&](bool record) {
    if (!coupled) {
      fluid_step(record);
      aa_step(record);
      return;
    }
    if (interleave) fluid_step(record);
    coupled_step(record);
    if (record && interleave) ratio.push_back(t_coupled.back() / t_fluid.back());
  };
  TriadResult tri0;
  if (o.triad) tri0 = measure_triad();
  for (int k = 0; k < (aa ? 4 : 3); ++k) one(false);  // warm-up (an even count keeps the AA lattice comparable)
  const std::clock_t c0 = std::clock();
  auto t0 = Clock::now();
  for (int k = 0; k < o.steps; ++k) one(true);
  const double sec = since(t0);
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  TriadResult tri1;
  if (o.triad) tri1 = measure_triad();
  const double cells = double(lat.cells());
  double load[3] = {0, 0, 0};
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  double fsum = 0;  // sum of the particles' F_y after the last step (a cross-check between variants)
  for (const Vec3& f : F) fsum += f.y;
  // FNV-1a over the bits of every particle's force and torque: equal hashes = bit-identical results
  // (a cross-check between code variants, e.g. the chord and node-by-node PSM paths).
  unsigned long long hash = 1469598103934665603ull;
  auto mix = [&hash](double v) {
    unsigned long long b;
    std::memcpy(&b, &v, sizeof b);
    hash = (hash ^ b) * 1099511628211ull;
  };
  for (const std::vector<Vec3>* v : {&F, &Tq})
    for (const Vec3& f : *v) { mix(f.x); mix(f.y); mix(f.z); }
  // Steps per second: fluid-only steps (interleaved or alone) and coupled steps, medians; means when
  // the moving bed re-maps only on some steps (remap distance > 0), so the maps are counted.
  const bool by_mean = moving && !o.full_map && mo.remap_distance > 0;
  const auto avg = [by_mean](const std::vector<double>& v) { return by_mean ? mean(v) : median(v); };
  const double fluid_s = t_fluid.empty() ? 0 : avg(t_fluid);
  const double coupled_s = t_coupled.empty() ? 0 : avg(t_coupled);
  const double map_s = avg(t_map), psm_s = avg(t_psm);
  const double step_s = coupled ? coupled_s : fluid_s;
  const double bytes = double(sizeof(T)) * Q * (o.plain_stores ? 3 : 2);
  const double fluid_GBs = fluid_s > 0 ? bytes * cells / fluid_s / 1e9 : 0;
  const double tri_nt = std::max(tri0.nt_GB_per_s, tri1.nt_GB_per_s),
               tri_wa = std::max(tri0.plain_wa_GB_per_s, tri1.plain_wa_GB_per_s),
               tri_stream = std::max(tri0.plain_GB_per_s, tri1.plain_GB_per_s);
  const double tri_ref = o.plain_stores ? tri_wa : tri_nt;
  std::string js;
  char buf[640];
  auto add = [&](const char* fmt, auto... v) {
    std::snprintf(buf, sizeof buf, fmt, v...);
    js += buf;
  };
  add("{\"mlups\": %.2f, \"cells_per_diameter\": %g, \"nx\": %d, \"ny\": %d, \"nz\": %d, \"precision\": \"%s\", ",
      step_s > 0 ? cells / step_s / 1e6 : 0.0, N, s.nx, s.ny, s.nz, sizeof(T) == 4 ? "float" : "double");
  add("\"collision\": \"%s\", \"threads\": %d, \"coupled\": %s, \"moving\": %s, \"steps\": %d, ",
      o.collision == Collision::BGK ? "bgk" : "trt", threads, coupled ? "true" : "false", moving ? "true" : "false",
      o.steps);
  add("\"seconds_per_step\": %.5f, \"fluid_seconds_per_step\": %.5f, \"fluid_mlups\": %.2f, ", step_s, fluid_s,
      fluid_s > 0 ? cells / fluid_s / 1e6 : 0.0);
  if (coupled) {
    add("\"coupled_seconds_per_step\": %.5f, \"coupled_over_fluid\": %.3f, ", coupled_s,
        interleave ? (by_mean ? coupled_s / fluid_s : median(ratio)) : 0.0);
    add("\"map_seconds_per_step\": %.5f, \"psm_seconds_per_step\": %.5f, \"rest_seconds_per_step\": %.5f, ", map_s,
        psm_s, std::max(0.0, coupled_s - map_s - psm_s));
    add("\"map_over_fluid\": %.3f, \"psm_over_fluid\": %.3f, ", fluid_s > 0 ? map_s / fluid_s : 0.0,
        fluid_s > 0 ? psm_s / fluid_s : 0.0);
    add("\"map_cpu_seconds_per_step\": %.5f, \"psm_cpu_seconds_per_step\": %.5f, ", avg(c_map), avg(c_psm));
    if (interleave)
      add("\"fluid_cpu_seconds_per_step\": %.5f, \"coupled_cpu_seconds_per_step\": %.5f, \"cpu_coupled_over_fluid\": %.3f, ",
          avg(c_fluid), avg(c_coupled), avg(c_coupled) / std::max(1e-12, avg(c_fluid)));
    add("\"averaging\": \"%s\", ", by_mean ? "mean" : "median");
    add("\"fraction_method\": \"%s\", \"samples_per_axis\": %d, \"solid_term\": \"%s\", \"map\": \"%s\", ",
        method_name(mo.method), mo.samples_per_axis, term_name(po.term),
        moving ? (o.full_map ? "full" : "as_run") : (o.move_every > 0 ? "incremental" : "full"));
    add("\"solid_nodes\": %zu, \"chords\": %zu, \"dropped_fraction\": %.4g, ", nodes.size(), nodes.chords.size(),
        nodes.dropped_fraction);
    if (moving)
      add("\"particle_speed_m_per_s\": %g, \"particle_displacement_cells_per_step\": %.5f, \"dt_s\": %.4g, "
          "\"remap_distance_cells\": %g, \"maps_per_step\": %.3f, ",
          o.speed_m_per_s, v_lat, dt, mo.remap_distance, double(maps) / o.steps);
  }
  add("\"cpu_seconds_per_step\": %.5f, \"mlups_per_cpu_thread\": %.2f, \"stores\": \"%s\", ",
      cpu / o.steps, cells * o.steps * (interleave ? 2 : 1) / (cpu / threads) / 1e6,
      o.plain_stores ? "plain" : "non-temporal");
  add("\"bytes_per_node_update\": %.0f, \"fluid_GB_per_s\": %.2f, ", bytes, fluid_GBs);
  if (aa) {
    // AA: 19 loads + 19 stores per node update into lines just loaded (no write-allocate), one copy.
    const double pb = double(aa->bytes_per_population());
    const double aa_s = mean(t_aa), aa_bytes = pb * Q * 2, aa_GBs = aa_s > 0 ? aa_bytes * cells / aa_s / 1e9 : 0;
    std::vector<double> two_lattice, aa_state;
    if (o.steps % 2 == 0) {  // compare the states (even AA step count)
      lat.export_state(two_lattice);
      aa->export_post_collision(aa_state);
    }
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k < two_lattice.size(); ++k) {
      worst = std::max(worst, std::abs(two_lattice[k] - aa_state[k]));
      scale = std::max(scale, std::abs(two_lattice[k]));
    }
    add("\"aa_mlups\": %.2f, \"aa_seconds_per_step\": %.5f, \"aa_over_two_lattice\": %.3f, \"aa_GB_per_s\": %.2f, ",
        aa_s > 0 ? cells / aa_s / 1e6 : 0.0, aa_s, fluid_s > 0 ? aa_s / mean(t_fluid) : 0.0, aa_GBs);
    if (o.triad) add("\"aa_fraction_of_triad\": %.3f, ", tri_wa > 0 ? aa_GBs / tri_wa : 0.0);  // DRAM traffic: the write-allocate-counted triad
    add("\"aa_storage\": \"%s\", \"aa_memory_GB\": %.3f, \"two_lattice_memory_GB\": %.3f, "
        "\"aa_max_population_difference\": %.3g, \"aa_max_population_difference_relative\": %.3g, ",
        pb < double(sizeof(T)) ? "float16" : "same", pb * Q * cells / 1e9, 2 * double(sizeof(T)) * Q * cells / 1e9, worst,
        scale > 0 ? worst / scale : 0.0);
  }
  if (o.triad)
    add("\"triad_GB_per_s\": %.2f, \"triad_wa_GB_per_s\": %.2f, \"triad_nt_GB_per_s\": %.2f, "
        "\"fluid_fraction_of_triad\": %.3f, ",
        tri_stream, tri_wa, tri_nt, tri_ref > 0 ? fluid_GBs / tri_ref : 0.0);
  add("\"loadavg_1min\": %.2f, \"force_y_sum\": %.9e, \"force_torque_hash\": \"%016llx\", \"move_every\": %d}",
      load[0], fsum, hash, o.move_every);
  return js;
}

}  // namespace

std::string run_lbm_benchmark(const LbmBenchOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const int threads = omp_get_max_threads();
  return o.single_precision ? run<float>(o, threads) : run<double>(o, threads);
}

}  // namespace bedlab::bench
