// bedlab-cli render FILE.h5 [--time T]: render a saved snapshot to PNG, headless.
#include <cstdio>
#include <filesystem>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "io/hdf5_snapshots.h"
#include "png_output.h"
#ifdef BEDLAB_HAVE_HEADLESS
#include "headless/headless_renderer.h"
#endif

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli render FILE.h5 [--time T] [--out PNG] [--png-size WxH]\n"
    "          [--camera front|side|iso] [--colour-by vy|speed|size|id] [--layout particles|slice|both]\n"
    "Renders the snapshot closest to time T (default: the last) without any X server.\n";
}

int cmd_render(const ArgList& argv) {
  Args a(argv, {"--time", "--out", "--png-size", "--camera", "--colour-by", "--layout"}, {"--help"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("render", std::string("expects one FILE.h5\n") + kHelp);
  SnapshotReader reader(a.positional()[0]);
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
  views::ViewOptions o;
  o.camera = views::parse_camera(a.value("--camera").value_or("front"), "--camera");
  o.colour_by = views::parse_colour_by(a.value("--colour-by").value_or("vy"), "--colour-by");
  std::string layout = a.value("--layout").value_or(f.slice ? "both" : "particles");
  o.layout = views::parse_layout(layout, "--layout");
  headless::HeadlessRenderer r(size.width, size.height);
  r.render_png(f, o, out);
  std::printf("rendered snapshot %zu (t = %.6g s, %zu particles) to %s\n", i, f.time_s, f.count(), out.c_str());
  return kExitOk;
#else
  throw InputError("render", "this build has no headless renderer (configure with -DBEDLAB_WITH_VIEWS=ON)");
#endif
}

}  // namespace bedlab::cli
