// bedlab-cli run SCENE: run a scene headless, writing snapshots, time series, PNGs and summary.json.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "engine/run_recorder.h"
#include "engine/simulation.h"
#include "io/csv_writer.h"
#include "io/hdf5_snapshots.h"
#include "io/summary_json.h"
#include "png_output.h"
#include "progress.h"
#include "run_summary.h"

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli run SCENE [--set path.to.key=value ...] [--out DIR] [--threads N]\n"
    "                  [--png-every DT] [--png-size WxH] [--quiet]\n"
    "Writes into DIR (default out/<scene name>): snapshots.h5 (+ .xmf for ParaView),\n"
    "timeseries.csv, png/*.png (with --png-every or output.png_every_s), summary.json.\n"
    "--set overrides any scene field, e.g. --set gas.inlet.velocity_m_per_s=0.25\n";

// Sampling interval of the time series: 1000 samples per run, at least one per step.
double sample_interval(const Scene& s, double dt) { return std::max(dt, s.run.duration_s / 1000.0); }
}  // namespace

int cmd_run(const ArgList& argv) {
  Args a(argv, {"--set", "--out", "--threads", "--png-every", "--png-size"}, {"--help", "--quiet"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("run", std::string("expects one SCENE file\n") + kHelp);
  Scene scene = load_scene_file(a.positional()[0], a.values("--set"));
  int threads = static_cast<int>(a.integer("--threads", scene.run.threads, 0, 1024));
  if (threads > 0) omp_set_num_threads(threads);
  double png_every = a.number("--png-every", scene.output.png_every_s, 0, 1e6);
  PngOptions png = parse_png_size(a.value("--png-size"));
  namespace fs = std::filesystem;
  fs::path out = a.value("--out").value_or((fs::path("out") / scene.name).string());
  fs::create_directories(out);

  Simulation sim(scene);
  const double t_end = scene.run.duration_s, dt = sim.dt_s();
  RunRecorder rec(sim.scene());
  Json meta = {{"dt_s", dt}, {"threads", omp_get_max_threads()}};
  std::unique_ptr<SnapshotWriter> h5;
  if (scene.output.hdf5) h5 = std::make_unique<SnapshotWriter>((out / "snapshots.h5").string(), scene.source, meta);
  std::unique_ptr<PngOutput> pngs;
  if (png_every > 0) pngs = std::make_unique<PngOutput>(out / "png", png);

  Progress progress(t_end, scene.output.progress_every_s, a.has("--quiet"));
  const double t_sample = sample_interval(scene, dt);
  const double t_snap = scene.output.snapshot_every_s > 0 ? scene.output.snapshot_every_s : t_end;
  double next_sample = 0, next_snap = 0, next_png = 0;
  std::string failure;
  auto emit = [&](bool last) {
    double t = sim.time_s(), eps = 0.5 * dt;
    bool sample = t >= next_sample - eps || last, snap = t >= next_snap - eps || last,
         shot = pngs && (t >= next_png - eps || last);
    if (!(sample || snap || shot)) return;
    Frame f = sim.make_frame();
    if (sample) {
      rec.add({t, f.inlet_velocity_m_per_s, f.diagnostics});
      next_sample += t_sample;
    }
    if (snap) {
      if (h5) h5->write(sim.particles(), f.time_s, f.step, f);  // double-precision state: restartable
      while (next_snap <= t + eps) next_snap += t_snap;
    }
    if (shot) {
      pngs->write(f);
      while (next_png <= t + eps) next_png += png_every;
    }
  };
  try {
    emit(false);
    while (sim.time_s() < t_end - 0.5 * dt) {
      sim.step();
      emit(sim.time_s() >= t_end - 0.5 * dt);
      progress.update(sim.time_s());
    }
  } catch (const NumericalError& e) {
    failure = e.what();
  }
  progress.update(sim.time_s(), true);

  // Everything below is written even after a numerical failure: nothing already computed is lost.
  if (!rec.samples().empty()) {
    CsvWriter csv((out / "timeseries.csv").string(), rec.columns());
    for (const auto& s : rec.samples()) {
      std::vector<double> row;
      for (const auto& c : csv.columns()) {
        if (c == "time_s") row.push_back(s.time_s);
        else if (c == "inlet_velocity_m_per_s") row.push_back(s.inlet_velocity_m_per_s);
        else row.push_back(s.values.count(c) ? s.values.at(c) : NAN);
      }
      csv.row(row);
    }
  }
  if (pngs) pngs->write_charts(rec);
  Json summary = run_summary(sim, rec, progress.wall_s(), failure);
  write_json_atomic((out / "summary.json").string(), summary);
  if (!failure.empty()) {
    std::fprintf(stderr, "bedlab-cli run: numerical failure: %s\n(outputs up to the last good step kept in %s)\n",
                 failure.c_str(), out.c_str());
    return kExitNumerical;
  }
  std::printf("wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace bedlab::cli
