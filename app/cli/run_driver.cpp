#include "run_driver.h"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "common/errors.h"
#include "io/checkpoint.h"
#include "io/csv_writer.h"
#include "io/hdf5_snapshots.h"
#include "io/summary_json.h"
#include "dem_mpi/decomposed_dem.h"
#include "parallel/comm.h"
#include "progress.h"
#include "run_summary.h"
#include "stop_signal.h"

namespace bedlab::cli {

namespace {
namespace fs = std::filesystem;

// What a resumed run keeps of an earlier timeseries.csv: its header, the rows up to the
// checkpoint time and the byte length of header + those rows (the file is cut there and
// appended to, so rows written after the checkpoint by the killed run are neither lost before
// it nor duplicated after it).
struct KeptRows {
  std::vector<std::string> columns;  // empty: no usable file
  std::vector<Sample> samples;
  std::uintmax_t bytes = 0;
};

KeptRows read_rows_until(const fs::path& csv, double t_max) {
  KeptRows out;
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || in.eof()) return out;  // no complete header line
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) out.columns.push_back(c);
  out.bytes = static_cast<std::uintmax_t>(in.tellg());
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no line break: a row torn by the kill
    std::stringstream rs(line);
    Sample s;
    std::size_t k = 0;
    for (std::string v; std::getline(rs, v, ',') && k < out.columns.size(); ++k) {
      double x = std::strtod(v.c_str(), nullptr);
      if (out.columns[k] == "time_s") s.time_s = x;
      else if (out.columns[k] == "inlet_velocity_m_per_s") s.inlet_velocity_m_per_s = x;
      else if (!std::isnan(x)) s.values[out.columns[k]] = x;
    }
    if (k != out.columns.size() || s.time_s > t_max) break;  // a torn row or past the checkpoint
    out.samples.push_back(std::move(s));
    out.bytes = static_cast<std::uintmax_t>(in.tellg());
  }
  return out;
}

double checkpoint_interval(const Scene& s) {
  if (s.output.checkpoint_every_s > 0) return s.output.checkpoint_every_s;
  if (s.output.snapshot_every_s > 0) return s.output.snapshot_every_s;
  return s.run.duration_s / 10;
}

// Next multiple of `every` strictly after t (schedules restart cleanly on resume).
double next_after(double t, double every, double eps) { return (std::floor((t + eps) / every) + 1) * every; }
}  // namespace

int drive(Simulation& sim, const DriveOptions& o) {
  const Scene& scene = sim.scene();
  const double t_end = scene.run.duration_s, dt = sim.dt_s(), eps = 0.5 * dt;
  // Under mpirun every rank steps the same run (the collective parts of a step and of a frame
  // need them all); rank 0 alone writes.
  const bool writer = parallel::is_root();
  if (writer)
    for (const std::string& w : sim.warnings()) std::fprintf(stderr, "bedlab-cli: warning: %s\n", w.c_str());
  if (writer) fs::create_directories(o.out);
  RunRecorder rec(scene);
  std::unique_ptr<CsvWriter> csv;
  auto write_row = [&](const Sample& s) {
    std::vector<double> row;
    for (const auto& c : csv->columns()) {
      if (c == "time_s") row.push_back(s.time_s);
      else if (c == "inlet_velocity_m_per_s") row.push_back(s.inlet_velocity_m_per_s);
      else row.push_back(s.values.count(c) ? s.values.at(c) : NAN);
    }
    csv->row(row);
  };
  // Appends the newest sample of `rec`. A diagnostic that first appears now (a gas model reports
  // its figures only from its first step on, after the t = 0 row) would have no column: then the
  // file is rewritten with the new header and every sample so far (earlier rows get "nan" there).
  auto csv_row = [&](const Sample& s) {
    if (!writer) return;
    const auto cols = rec.columns();
    if (csv && csv->columns() == cols) return write_row(s);
    csv.reset();
    csv = std::make_unique<CsvWriter>((o.out / "timeseries.csv").string(), cols);
    for (const auto& r : rec.samples()) write_row(r);
  };
  if (o.resumed && writer) {
    const fs::path path = o.out / "timeseries.csv";
    KeptRows kept = read_rows_until(path, sim.time_s() + eps);
    for (auto& s : kept.samples) rec.add(std::move(s));
    if (!kept.columns.empty()) {  // cut after the last kept row and stream on from there
      fs::resize_file(path, kept.bytes);
      csv = std::make_unique<CsvWriter>(path.string(), kept.columns, CsvWriter::Append{});
    }
  }
  if (!csv && !rec.samples().empty()) csv_row(rec.samples().back());  // writes them all

  Json meta = {{"dt_s", dt}, {"threads", omp_get_max_threads()}};
  if (parallel::size() > 1) meta["mpi_ranks"] = parallel::size();
  if (parallel::size() > 1) meta["dem_decomposition"] = sim.decomposed_dem() ? "slab" : "replicated";
  std::unique_ptr<SnapshotWriter> h5;
  if (scene.output.hdf5 && writer) {
    SnapshotWriter::Options opt;
    opt.append = o.resumed;
    opt.drop_after_time_s = sim.time_s() + eps;
    h5 = std::make_unique<SnapshotWriter>((o.out / "snapshots.h5").string(), scene.source, meta, opt);
    if (!h5->note().empty()) std::fprintf(stderr, "bedlab-cli: resume: %s\n", h5->note().c_str());
  }
  std::unique_ptr<PngOutput> pngs;
  if (o.png_every_s > 0 && writer) pngs = std::make_unique<PngOutput>(o.out / "png", o.png);

  const double t_sample = std::max(dt, t_end / 1000.0);
  const double t_snap = scene.output.snapshot_every_s > 0 ? scene.output.snapshot_every_s : t_end;
  const double t_ckpt = checkpoint_interval(scene);
  double t0 = sim.time_s();
  const long long step0 = sim.step_count();
  // A fresh run emits at t = 0; a resumed one continues after the checkpoint time.
  double next_sample = o.resumed ? next_after(t0, t_sample, eps) : 0;
  double next_snap = o.resumed ? next_after(t0, t_snap, eps) : 0;
  double next_png = o.resumed ? next_after(t0, o.png_every_s > 0 ? o.png_every_s : 1, eps) : 0;
  double next_ckpt = next_after(t0, t_ckpt, eps);

  Progress progress(t0, t_end, scene.output.progress_every_s, o.quiet || !writer);
  std::string failure;
  auto checkpoint = [&] {  // (collective: every rank saves, rank 0 writes)
    EffectState state = sim.save_state();
    state[kRunClockKey] = {o.earlier_wall_s + progress.wall_s(), double(o.earlier_segments + 1)};
    const Particles& all = sim.output_particles();
    if (writer) write_checkpoint(checkpoint_path(o.out).string(), all, sim.time_s(), sim.step_count(), scene.source, state);
  };
  auto emit = [&](bool last) {
    double t = sim.time_s();
    // (shot does not ask whether this rank writes PNGs: every rank must build the same frames)
    bool sample = t >= next_sample - eps || last, snap = t >= next_snap - eps || last,
         shot = o.png_every_s > 0 && (t >= next_png - eps || last), ckpt = t >= next_ckpt - eps && !last;
    if (sample || snap || shot) {
      Frame f = sim.make_frame(snap || shot);  // the gas fields only where they are written
      if (sample) {
        rec.add({t, f.inlet_velocity_m_per_s, f.diagnostics});
        csv_row(rec.samples().back());
        next_sample = next_after(t, t_sample, eps);
      }
      if (snap) {
        const Particles& all = sim.output_particles();  // (collective with a decomposed DEM)
        if (h5) h5->write(all, f.time_s, f.step, f);  // double-precision state
        next_snap = next_after(t, t_snap, eps);
      }
      if (shot) {
        if (pngs) pngs->write(f, static_cast<long>(std::llround(t / o.png_every_s)));
        next_png = next_after(t, o.png_every_s, eps);
      }
    }
    if (ckpt) {
      checkpoint();
      next_ckpt = next_after(t, t_ckpt, eps);
    }
  };
  const StopSignals signals;
  int stopped_by = 0;  // SIGINT / SIGTERM / SIGUSR1: stop after this step with a checkpoint
  try {
    if (!o.resumed) emit(false);
    // The steps up to the next one that emits something or checks for signals (every 64, as
    // stop_requested asks), made in one call: with no gas several share a parallel region.
    auto steps_to_next_event = [&] {
      double next = std::min({next_sample, next_snap, next_ckpt, t_end});
      if (o.png_every_s > 0) next = std::min(next, next_png);
      const long long s0 = sim.step_count();
      const long cap = 64 - static_cast<long>(s0 % 64);
      long k = 1;
      while (k < cap && static_cast<double>(s0 + k) * dt < next - eps) ++k;
      return k;
    };
    while (sim.time_s() < t_end - eps) {
      sim.steps(steps_to_next_event());
      const bool last = sim.time_s() >= t_end - eps;
      emit(last);
      progress.update(sim.time_s());
      if (!last && (stopped_by = signals.stop_requested(sim.step_count())) != 0) break;
    }
  } catch (const NumericalError& e) {
    failure = e.what();
  }
  progress.update(sim.time_s(), true);
  if (stopped_by != 0) {
    // The state at this step, so that `resume` goes on from here; no summary (the run is not
    // complete), the time series and snapshots so far are kept as written.
    checkpoint();
    if (!writer) return 128 + stopped_by;
    std::fprintf(stderr,
                 "bedlab-cli: stopped by signal %d at t = %.6g s (step %lld): checkpoint written; "
                 "`bedlab-cli resume %s` continues the run\n",
                 stopped_by, sim.time_s(), static_cast<long long>(sim.step_count()), o.out.c_str());
    return 128 + stopped_by;
  }

  // Written even after a numerical failure: nothing already computed is lost.
  if (pngs) pngs->write_charts(rec);
  if (writer) write_json_atomic((o.out / "summary.json").string(), run_summary(sim, rec, {progress.wall_s(), sim.step_count() - step0, o.earlier_wall_s, o.earlier_segments + 1}, failure));
  if (!failure.empty()) {
    if (!writer) return kExitNumerical;
    std::fprintf(stderr,
                 "bedlab-cli: numerical failure: %s\n(outputs up to the last good step and the last checkpoint are kept in "
                 "%s)\n",
                 failure.c_str(), o.out.c_str());
    return kExitNumerical;
  }
  if (writer) std::printf("wrote %s\n", o.out.c_str());
  return kExitOk;
}

}  // namespace bedlab::cli
