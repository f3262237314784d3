// Movies for real: a run of synthetic snapshots written with the project's HDF5 writer,
// `bedlab-cli movie` on it (OSMesa + Debian's ffmpeg program), then the file decoded back by
// ffprobe/ffmpeg: frame count = snapshot count, size = the size asked for, frames not blank,
// and frames that differ as the snapshots do. With BEDLAB_CHECK_MOVIE=FILE:FRAMES set
// (CTest's gui.replay_movie_decodes) the same checks run on a movie the GUI exported.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <string>

#include "io/hdf5_snapshots.h"
#include "synthetic_frame.h"
#include "views/image_stats.h"

using namespace bedlab;
namespace fs = std::filesystem;

namespace {
std::string run(const std::string& cmd, int* rc = nullptr) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  if (rc) *rc = WEXITSTATUS(status);
  return out;
}
struct Probe { long frames = -1; int width = -1, height = -1; };
Probe probe(const std::string& file) {
  // Decodes every frame (-count_frames) rather than trusting the container's header.
  const std::string out = run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=nb_read_frames,width,height -of csv=p=0 '" + file + "'");
  Probe p;
  std::sscanf(out.c_str(), "%d,%d,%ld", &p.width, &p.height, &p.frames);
  return p;
}
// Frame k decoded to RGB.
std::vector<unsigned char> decoded_frame(const std::string& file, int k, int w, int h) {
  const std::string out = run("ffmpeg -v error -i '" + file + "' -vf 'select=eq(n\\," + std::to_string(k) +
                              ")' -frames:v 1 -f rawvideo -pix_fmt rgb24 -");
  std::vector<unsigned char> rgb(out.begin(), out.end());
  if (rgb.size() != std::size_t(w) * h * 3) rgb.clear();
  return rgb;
}
// w = h = 0: any even size.
void check_movie(const std::string& file, long frames, int w, int h) {
  ASSERT_TRUE(fs::exists(file)) << file;
  const Probe p = probe(file);
  EXPECT_EQ(p.frames, frames);
  if (w == 0) {
    w = p.width;
    h = p.height;
    EXPECT_GT(w, 64);
    EXPECT_EQ(w % 2, 0);
    EXPECT_EQ(h % 2, 0);
  }
  EXPECT_EQ(p.width, w);
  EXPECT_EQ(p.height, h);
  const auto first = decoded_frame(file, 0, w, h), last = decoded_frame(file, int(frames - 1), w, h);
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(last.empty());
  for (const auto* f : {&first, &last})
    EXPECT_TRUE(views::looks_rendered(views::image_stats(f->data(), w, h, 3, std::size_t(w) * 3)));
  const auto d = views::rms_difference(first.data(), last.data(), w, h, 3, std::size_t(w) * 3, std::size_t(w) * 3);
  EXPECT_GT(std::max({d[0], d[1], d[2]}), 1.0) << "first and last frames are the same picture";
}
}  // namespace

TEST(Movie, CliMovieDecodesBackWithEverySnapshot) {
  const fs::path dir = fs::temp_directory_path() / ("bedlab_movie_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    SnapshotWriter w((dir / "snapshots.h5").string(), Json{{"name", "synthetic"}}, Json::object());
    for (int k = 0; k < 7; ++k) {
      Frame f = synth::synthetic_frame(800, 0.05 * k, 0.3);
      for (std::size_t i = 0; i < f.count(); ++i) f.pos[3 * i + 1] += float(0.002 * k);  // the bed rises
      w.write(f);
    }
  }
  const std::string movie = (dir / "m.mp4").string();
  int rc = -1;
  const std::string log = run(std::string("DISPLAY= '") + BEDLAB_CLI + "' movie '" + dir.string() +
                              "' --fps 10 --png-size 320x240 --out '" + movie + "' 2>&1", &rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("movie: 7 frames"), std::string::npos) << log;
  check_movie(movie, 7, 320, 240);
  // An odd size is padded to even (H.264 4:2:0).
  ASSERT_EQ(system((std::string("DISPLAY= '") + BEDLAB_CLI + "' movie '" + dir.string() +
                    "' --png-size 321x241 --quiet --out '" + movie + "'").c_str()), 0);
  check_movie(movie, 7, 322, 242);
  // A folder that is no run: exit 2 naming it.
  rc = -1;
  const std::string bad = run(std::string("'") + BEDLAB_CLI + "' movie /nonexistent-run 2>&1", &rc);
  EXPECT_EQ(rc, 2);
  EXPECT_NE(bad.find("/nonexistent-run"), std::string::npos) << bad;
  fs::remove_all(dir);
}

TEST(Movie, MovieNamedInTheEnvironmentDecodes) {
  const char* spec = std::getenv("BEDLAB_CHECK_MOVIE");
  if (!spec) GTEST_SKIP() << "BEDLAB_CHECK_MOVIE=FILE:FRAMES not set (CTest sets it for the GUI's export)";
  const std::string s = spec;
  const auto a = s.rfind(':');
  check_movie(s.substr(0, a), std::stol(s.substr(a + 1)), 0, 0);
}
