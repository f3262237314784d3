// bedlab-cli movie RUN_DIR: every snapshot of a saved run rendered headless (OSMesa) and
// encoded as an MP4 by ffmpeg (ui/views/movie_encoder.h).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "io/hdf5_snapshots.h"
#include "png_output.h"
#ifdef BEDLAB_HAVE_HEADLESS
#include "headless/headless_renderer.h"
#include "views/movie_encoder.h"
#include "views/run_files.h"
#endif

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli movie RUN_DIR|FILE.h5 [--fps F] [--out FILE.mp4] [--png-size WxH]\n"
    "          [--camera front|side|iso] [--colour-by vy|speed|size|id] [--layout particles|slice|both]\n"
    "          [--cut outline|disc] [--quiet]\n"
    "Renders every snapshot of the run without any X server and encodes them with ffmpeg\n"
    "(H.264 MP4, one snapshot per movie frame; default 20 frames/s, RUN_DIR/movie.mp4).\n"
    "The colour bars keep one range over the whole run.\n";
}

int cmd_movie(const ArgList& argv) {
  Args a(argv, {"--fps", "--out", "--png-size", "--camera", "--colour-by", "--layout", "--cut"}, {"--help", "--quiet"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("movie", std::string("expects one RUN_DIR or FILE.h5\n") + kHelp);
#ifdef BEDLAB_HAVE_HEADLESS
  const std::string file = run_snapshots_file(a.positional()[0]);
  const double fps = a.number("--fps", 20, 0.1, 240);
  const std::string out =
      a.value("--out").value_or((std::filesystem::path(run_directory(file)) / "movie.mp4").string());
  const PngOptions size = parse_png_size(a.value("--png-size"));
  const bool quiet = a.has("--quiet");
  SnapshotReader reader(file);
  if (reader.count() == 0) throw InputError("movie", "\"" + file + "\" holds no snapshot");
  if (reader.salvaged()) std::fprintf(stderr, "movie: warning: %s\n", reader.salvage_note().c_str());

  views::ViewOptions o;
  o.camera = views::parse_camera(a.value("--camera").value_or("front"), "--camera");
  o.colour_by = views::parse_colour_by(a.value("--colour-by").value_or("vy"), "--colour-by");
  o.cut_style = views::parse_cut_style(a.value("--cut").value_or("outline"), "--cut");
  const Frame first = reader.frame(0);
  o.layout = views::parse_layout(a.value("--layout").value_or(first.slice ? "both" : "particles"), "--layout");
  views::RangeAccumulator ranges;  // one colour bar for the whole movie
  for (std::size_t i = 0; i < reader.count(); ++i) ranges.add(i == 0 ? first : reader.frame(i), o);
  ranges.apply_to(o);

  headless::HeadlessRenderer r(size.width, size.height);
  views::MovieEncoder movie(out, size.width, size.height, fps);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  for (std::size_t i = 0; i < reader.count(); ++i) {
    movie.add_frame(r.render_rgb(i == 0 ? first : reader.frame(i), o));
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && (std::chrono::duration<double>(now - last).count() > 2 || i + 1 == reader.count())) {
      last = now;
      const double wall = std::chrono::duration<double>(now - start).count();
      const double eta = wall / double(i + 1) * double(reader.count() - i - 1);
      std::fprintf(stderr, "movie: frame %zu / %zu  wall %.1f s  ETA %.1f s\n", i + 1, reader.count(), wall, eta);
    }
  }
  movie.finish();
  // H.264 4:2:0 needs even sizes: an odd width or height is padded by one pixel.
  std::printf("movie: %zu frames (%dx%d, %.3g frames/s, %.2f s) -> %s\n", movie.frames(), size.width + size.width % 2,
              size.height + size.height % 2, fps, double(movie.frames()) / fps, out.c_str());
  return kExitOk;
#else
  throw InputError("movie", "this build has no headless renderer (configure with -DBEDLAB_WITH_VIEWS=ON)");
#endif
}

}  // namespace bedlab::cli
