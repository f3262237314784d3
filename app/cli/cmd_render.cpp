// bedlab-cli render FILE.h5 [--time T]: render a saved snapshot to PNG, headless;
// render --compare RUN_A RUN_B: two runs side by side (ui/views/compare_scene.h).
#include <cstdio>
#include <filesystem>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "io/hdf5_snapshots.h"
#include "png_output.h"
#ifdef BEDLAB_HAVE_HEADLESS
#include "headless/headless_renderer.h"
#include "views/run_files.h"
#include "views/run_track.h"
#endif

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli render FILE.h5|RUN_DIR [--time T] [--out PNG] [--png-size WxH]\n"
    "          [--camera front|side|iso] [--colour-by vy|speed|size|id] [--layout particles|slice|both]\n"
    "          [--cut outline|disc]\n"
    "       bedlab-cli render --compare RUN_A RUN_B [--time T] [--out PNG] [--png-size WxH] [same view flags]\n"
    "Renders the snapshot closest to time T (default: the last) without any X server.\n"
    "--compare: two runs (run directories or their snapshots.h5) side by side at one clock time,\n"
    "same camera, colour ranges and slice plane, with the model and U above each and the convection\n"
    "index and bubble metric over time under each (default size 1600x1000).\n";

#ifdef BEDLAB_HAVE_HEADLESS
views::ViewOptions view_options(const Args& a, bool has_slice) {
  views::ViewOptions o;
  o.camera = views::parse_camera(a.value("--camera").value_or("front"), "--camera");
  o.colour_by = views::parse_colour_by(a.value("--colour-by").value_or("vy"), "--colour-by");
  o.cut_style = views::parse_cut_style(a.value("--cut").value_or("outline"), "--cut");
  o.layout = views::parse_layout(a.value("--layout").value_or(has_slice ? "both" : "particles"), "--layout");
  return o;
}

int render_compare(const Args& a) {
  if (a.positional().size() != 2) throw InputError("--compare", std::string("expects two runs RUN_A RUN_B\n") + kHelp);
  const views::RunTrack ra(a.positional()[0], "RUN_A"), rb(a.positional()[1], "RUN_B");
  const double t = a.number("--time", std::min(ra.end_time_s(), rb.end_time_s()), 0, 1e9);
  const Frame fa = ra.frame_at(t), fb = rb.frame_at(t);
  views::ViewOptions o = view_options(a, fa.slice && fb.slice);
  views::RangeAccumulator ranges;  // one colour range over both runs
  for (const auto* r : {&ra, &rb})
    for (std::size_t i = 0; i < r->count(); ++i) ranges.add(r->frame(i), o);
  ranges.apply_to(o);
  PngOptions size = a.value("--png-size") ? parse_png_size(a.value("--png-size")) : PngOptions{1600, 1000};
  const std::string out = a.value("--out").value_or(run_directory(ra.file()) + "/compare_t" + std::to_string(t) + ".png");
  headless::CompareRenderer r(size.width, size.height);
  r.render_png(t, fa, fb, {ra.side_at(t), rb.side_at(t)}, o, out);
  std::printf("rendered %s | %s at t = %.6g s to %s\n", r.scene().title(0).c_str(), r.scene().title(1).c_str(), t,
              out.c_str());
  return kExitOk;
}
#endif
}

int cmd_render(const ArgList& argv) {
  Args a(argv, {"--time", "--out", "--png-size", "--camera", "--colour-by", "--layout", "--cut"}, {"--help", "--compare"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
#ifdef BEDLAB_HAVE_HEADLESS
  if (a.has("--compare")) return render_compare(a);
#else
  if (a.has("--compare")) throw InputError("render", "this build has no headless renderer (configure with -DBEDLAB_WITH_VIEWS=ON)");
#endif
  if (a.positional().size() != 1) throw InputError("render", std::string("expects one FILE.h5 or run directory\n") + kHelp);
#ifdef BEDLAB_HAVE_HEADLESS
  SnapshotReader reader(run_snapshots_file(a.positional()[0], "render"));
#else
  SnapshotReader reader(a.positional()[0]);
#endif
  if (reader.count() == 0) throw InputError("render", "\"" + a.positional()[0] + "\" holds no snapshot");
  if (reader.salvaged()) std::fprintf(stderr, "render: warning: %s\n", reader.salvage_note().c_str());
  auto times = reader.times();
  double t = a.number("--time", times.back(), 0, 1e9);
  std::size_t i = reader.index_at_time(t);
  Frame f = reader.frame(i);
  std::string out = a.value("--out").value_or(std::filesystem::path(a.positional()[0]).replace_extension("").string() +
                                               "_t" + std::to_string(f.time_s) + ".png");
#ifdef BEDLAB_HAVE_HEADLESS
  PngOptions size = parse_png_size(a.value("--png-size"));
  views::ViewOptions o = view_options(a, bool(f.slice));
  headless::HeadlessRenderer r(size.width, size.height);
  r.render_png(f, o, out);
  std::printf("rendered snapshot %zu (t = %.6g s, %zu particles) to %s\n", i, f.time_s, f.count(), out.c_str());
  return kExitOk;
#else
  throw InputError("render", "this build has no headless renderer (configure with -DBEDLAB_WITH_VIEWS=ON)");
#endif
}

}  // namespace bedlab::cli
