// bedlab-cli study accuracy: error vs measured wall time for each accuracy knob (app/cli/study_*.cpp).
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "study_psm_report.h"
#include "study_report.h"

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli study accuracy [--quick] [--out DIR] [--threads N] [--models dem,lbm,cfd,psm,timestep] [--doc FILE]\n"
    "       bedlab-cli study convergence --help   (PSM drag on simple-cubic arrays against Zick & Homsy)\n"
    "Runs each accuracy knob over its range on a fixed reference problem and writes DIR/accuracy.csv,\n"
    "DIR/accuracy.md and (with the headless renderer) DIR/pareto_<model>.png: error vs wall time.\n"
    "  --quick   reduced ranges (a few minutes)\n"
    "  --out     output folder (default out/study)\n"
    "  --doc     also write this Markdown document (e.g. docs/accuracy-cost.md); its charts are\n"
    "            copied next to it into accuracy/\n"
    "  --keep CSV    take the rows of the models not run from an earlier accuracy.csv (the doc\n"
    "                says so), e.g. --models psm --keep docs/accuracy/accuracy.csv\n"
    "  --keep-note T what the doc says about the kept rows (e.g. the options they were measured with)\n"
    "  --replot CSV  draw the charts of an earlier run's accuracy.csv into --out (runs nothing)\n"
    "  --models  comma-separated subset of dem, lbm, cfd, psm, timestep (default dem,lbm,cfd,psm; psm:\n"
    "            the PSM drag on simple-cubic arrays against Zick & Homsy vs cells per diameter;\n"
    "            timestep: the LBM-DEM time step on a moving bed, read from the runs of\n"
    "            bench/lbm/timestep/run.sh, ~2 h of one core, which this does not rerun)\n"
    "  --timestep-csv FILE  that study's table (default out/timestep/timestep.csv)\n";
}

int cmd_study(const ArgList& argv) {
  if (!argv.empty() && argv[0] == "convergence") return study::cmd_study_convergence(argv);
  Args a(argv, {"--out", "--threads", "--models", "--doc", "--replot", "--keep", "--keep-note", "--timestep-csv"},
         {"--help", "--quick"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1 || a.positional()[0] != "accuracy")
    throw InputError("study", std::string("expects \"accuracy\"\n") + kHelp);
  const int threads = static_cast<int>(a.integer("--threads", 0, 0, 1024));
  if (threads > 0) omp_set_num_threads(threads);
  const std::string models = a.value("--models").value_or("dem,lbm,cfd,psm");
  for (std::size_t p = 0; p <= models.size();) {
    std::size_t q = models.find(',', p);
    std::string m = models.substr(p, q == std::string::npos ? std::string::npos : q - p);
    if (m != "dem" && m != "lbm" && m != "cfd" && m != "psm" && m != "timestep")
      throw InputError("--models", "\"" + m + "\" is not one of dem, lbm, cfd, psm, timestep");
    if (q == std::string::npos) break;
    p = q + 1;
  }
  auto want = [&](const char* m) { return ("," + models + ",").find(std::string(",") + m + ",") != std::string::npos; };
  const std::filesystem::path out = a.value("--out").value_or("out/study");
  std::filesystem::create_directories(out);
  if (auto csv = a.value("--replot")) {
    auto charts = study::write_charts(study::read_csv(*csv), out);
    for (const auto& c : charts) std::printf("wrote %s\n", (out / c).string().c_str());
    return kExitOk;
  }

  study::Options o;
  o.quick = a.has("--quick");
  o.on_point = [](const study::Point& p) {
    std::printf("%-8s %-28s %-12s %-34s error %8.3f %%  wall %8.3f s  (%lld steps)\n", p.model.c_str(), p.knob.c_str(),
                p.setting.c_str(), p.error_name.c_str(), 100 * p.error, p.wall_s, p.steps);
    std::fflush(stdout);
  };
  study::Machine m = study::describe_machine();
  std::printf("study accuracy%s on %s, %d OpenMP threads, load %s\n", o.quick ? " --quick" : "", m.cpu.c_str(),
              m.omp_threads, m.load_start.c_str());
  std::vector<study::Point> pts;
  int failed = 0;
  // A model whose run throws loses only its own rows (the others are still written); exit 1.
  auto add = [&](const char* name, std::vector<study::Point> (*run)(const study::Options&)) {
    try {
      auto v = run(o);
      pts.insert(pts.end(), v.begin(), v.end());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bedlab-cli study: %s study failed: %s\n", name, e.what());
      ++failed;
    }
  };
  if (want("dem")) add("dem", study::run_dem);
  if (want("lbm")) add("lbm", study::run_lbm);
  if (want("cfd")) add("cfd", study::run_cfd);
  if (want("psm")) add("psm", study::run_psm);
  if (want("timestep")) {
    const std::string csv = a.value("--timestep-csv").value_or("out/timestep/timestep.csv");
    auto v = study::read_timestep(o, csv);  // bad input: InputError naming --timestep-csv
    pts.insert(pts.end(), v.begin(), v.end());
  }
  m.load_end = study::load_average_text();
  if (auto keep = a.value("--keep")) {
    std::vector<study::Point> kept;
    for (auto& p : study::read_csv(*keep)) {
      const std::string id = p.model == "DEM"                  ? "dem"
                             : p.model == "LBM-DEM"            ? "lbm"
                             : p.model == "CFD-DEM"            ? "cfd"
                             : p.model == "LBM-DEM moving bed" ? "timestep"
                                                               : "psm";
      if (!want(id.c_str())) kept.push_back(p);
    }
    std::printf("kept %zu rows of the models not run from %s\n", kept.size(), keep->c_str());
    pts.insert(pts.begin(), kept.begin(), kept.end());
    m.kept_from = *keep + (a.has("--keep-note") ? "; " + *a.value("--keep-note") : "");
  }

  study::write_csv(pts, m, out / "accuracy.csv");
  auto charts = study::write_charts(pts, out);
  {
    std::ofstream md(out / "accuracy.md");
    md << "# Accuracy vs wall time\n\n" << study::machine_markdown(m, o.quick) << study::markdown_tables(pts);
    for (const auto& c : charts) md << "\n![" << c << "](" << c << ")\n";
  }
  std::printf("wrote %s/accuracy.csv, accuracy.md and %zu charts\n", out.string().c_str(), charts.size());
  if (auto doc = a.value("--doc")) {
    std::filesystem::path d(*doc);
    std::vector<std::string> rel;
    if (!d.parent_path().empty()) std::filesystem::create_directories(d.parent_path());
    std::filesystem::create_directories(d.parent_path() / "accuracy");
    // the rows as CSV next to the charts: a later run of some models can --keep the others
    std::filesystem::copy_file(out / "accuracy.csv", d.parent_path() / "accuracy" / "accuracy.csv",
                               std::filesystem::copy_options::overwrite_existing);
    for (const auto& c : charts) {
      std::filesystem::copy_file(out / c, d.parent_path() / "accuracy" / c,
                                 std::filesystem::copy_options::overwrite_existing);
      rel.push_back("accuracy/" + c);
    }
    std::ofstream f(d);
    if (!f) throw InputError("--doc", "cannot write " + d.string());
    f << study::accuracy_doc(pts, m, o.quick, rel);
    std::printf("wrote %s\n", d.string().c_str());
  }
  return failed ? 1 : kExitOk;
}

}  // namespace bedlab::cli
