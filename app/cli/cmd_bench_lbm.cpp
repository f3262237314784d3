// bedlab-cli bench lbm: MLUPS of the LBM kernel on the Table 1 box, fluid only or coupled to the
// Table 1 bed (code in bench/lbm/).
#include <cstdio>
#include <string>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#ifdef BEDLAB_HAVE_LBM_BENCH
#include "lbm_benchmark.h"
#endif

namespace bedlab::cli {

namespace {
const char* kLbmHelp =
    "usage: bedlab-cli bench lbm [--cells-per-diameter N] [--precision float|double] [--threads N]\n"
    "                            [--coupled [--moving [--speed V] [--remap-distance C] [--full-map]]\n"
    "                            [--coupled-only]]\n"
    "                            [--fraction closed_form|sampling] [--sampling-depth S]\n"
    "                            [--solid-term noble_torczynski|owen_sc2|owen_sc3]\n"
    "                            [--steps S] [--collision bgk|trt] [--trt-magic L] [--plain-stores]\n"
    "                            [--cube L [--aa [--aa-storage same|float16]]] [--no-triad]\n"
    "Times the D3Q19 stream-collide on the Table 1 box (32 d x 64 d x 6 d, N cells per diameter,\n"
    "default 6), fluid only or --coupled: the Table 1 bed (6144 spheres), re-mapped every step, plus\n"
    "the partially-saturated pass, each coupled step interleaved with a fluid-only step on the same\n"
    "lattice (coupled_over_fluid: their median ratio; --coupled-only: no fluid steps). --moving: every\n"
    "particle moves (random velocity of rms V per component, default 0.03 m/s, and angular velocity\n"
    "V / radius) and is re-mapped as a run does (once some centre has moved --remap-distance C cells,\n"
    "gas.lbm.remap_distance_cells; 0 = after any move); its defaults are paper-lbm-dem-bubbling's\n"
    "options (N 8, float, TRT Lambda 0.01, sampled fractions, noble_torczynski, C = 0.1);\n"
    "--full-map: a fresh full map every step.\n"
    "--cube L: a periodic L^3 box instead; --aa: also the in-place AA streaming pattern on it (one copy),\n"
    "each of its steps after a two-lattice step (aa_over_two_lattice: their time ratio); --aa-storage\n"
    "float16 stores its populations as IEEE half (float arithmetic) and reports their largest\n"
    "difference from the two-lattice float state, absolute and relative to the largest deviation. The run also\n"
    "measures a STREAM-like triad (--no-triad: not) and states the fluid sweep's bytes per node update\n"
    "as a fraction of it. Prints one JSON line.\n";
}

int cmd_bench_lbm(const ArgList& argv) {
  Args a(argv,
         {"--cells-per-diameter", "--precision", "--threads", "--steps", "--collision", "--cube", "--speed",
          "--fraction", "--sampling-depth", "--solid-term", "--trt-magic", "--remap-distance", "--aa-storage"},
         {"--coupled", "--moving", "--full-map", "--coupled-only", "--plain-stores", "--no-triad", "--aa", "--help"});
  if (a.has("--help")) { std::fputs(kLbmHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1 || a.positional()[0] != "lbm")
    throw InputError("bench", std::string("expects \"lbm\"\n") + kLbmHelp);
  const bool moving = a.has("--moving");
  if (moving && !a.has("--coupled")) throw InputError("--moving", "needs --coupled");
  if (a.has("--full-map") && !moving) throw InputError("--full-map", "needs --coupled --moving");
  auto choice = [&](const char* flag, const std::string& def, std::initializer_list<const char*> allowed) {
    const std::string v = a.value(flag).value_or(def);
    std::string list;
    for (const char* c : allowed) {
      if (v == c) return v;
      list += std::string(list.empty() ? "" : ", ") + "\"" + c + "\"";
    }
    throw InputError(flag, "\"" + v + "\" is not allowed; use " + list);
  };
  const std::string prec = choice("--precision", moving ? "float" : "double", {"float", "double"});
  const std::string col = choice("--collision", moving ? "trt" : "bgk", {"bgk", "trt"});
  const std::string frac = choice("--fraction", moving ? "sampling" : "closed_form", {"closed_form", "sampling"});
  const std::string term =
      choice("--solid-term", "noble_torczynski", {"noble_torczynski", "owen_sc2", "owen_sc3"});
  const double n = a.number("--cells-per-diameter", moving ? 8 : 6, 2, 16);
  const long long threads = a.integer("--threads", 0, 0, 1024);
  const long long steps = a.integer("--steps", 20, 1, 100000);
  const long long cube = a.integer("--cube", 0, 0, 512);
  const double speed = a.number("--speed", 0.03, 0, 10);
  const long long depth = a.integer("--sampling-depth", 4, 2, 16);
  const double magic = a.number("--trt-magic", moving ? 0.01 : 3.0 / 16, 1e-4, 1);
  if (a.value("--remap-distance") && !moving) throw InputError("--remap-distance", "needs --coupled --moving");
  const double remap = a.number("--remap-distance", 0.1, 0, 0.5);
#ifdef BEDLAB_HAVE_LBM_BENCH
  bench::LbmBenchOptions o;
  o.cells_per_diameter = n;
  o.single_precision = prec == "float";
  o.threads = int(threads);
  o.steps = int(steps);
  o.coupled = a.has("--coupled");
  o.moving = moving;
  o.speed_m_per_s = speed;
  o.full_map = a.has("--full-map");
  o.coupled_only = a.has("--coupled-only");
  o.triad = !a.has("--no-triad");
  o.collision = col == "trt" ? lbm::Collision::TRT : lbm::Collision::BGK;
  o.trt_magic = magic;
  o.map.method = frac == "sampling" ? lbm::FractionMethod::Sampling : lbm::FractionMethod::ClosedForm;
  o.map.samples_per_axis = int(depth);
  o.map.remap_distance = moving && !a.has("--full-map") ? remap : 0;
  o.psm.term = term == "owen_sc3"   ? lbm::SolidTerm::OwenSC3
               : term == "owen_sc2" ? lbm::SolidTerm::OwenSC2
                                    : lbm::SolidTerm::NobleTorczynski;
  o.plain_stores = a.has("--plain-stores");
  o.cube = int(cube);
  o.aa = a.has("--aa");
  if (o.aa && o.cube <= 0) throw InputError("--aa", "needs --cube L (the AA pattern is tried on the periodic box)");
  const std::string storage = choice("--aa-storage", "same", {"same", "float16"});
  o.aa_float16 = storage == "float16";
  if (o.aa_float16 && (!o.aa || !o.single_precision))
    throw InputError("--aa-storage", "float16 needs --aa and --precision float (float arithmetic, half storage)");
  std::printf("%s\n", bench::run_lbm_benchmark(o).c_str());
  std::fflush(stdout);
  return kExitOk;
#else
  (void)n; (void)threads; (void)steps; (void)cube; (void)speed; (void)depth; (void)magic; (void)remap;
  throw InputError("bench", "this build has no LBM benchmark (configure with -DBEDLAB_BENCH=ON)");
#endif
}

}  // namespace bedlab::cli
