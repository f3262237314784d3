// Headless OSMesa rendering with DISPLAY unset: pictures are not blank, clipping and splat
// size follow the frame, and a fixed synthetic frame matches the committed reference image
// within an RMS tolerance (set BEDLAB_UPDATE_REFERENCE=1 to rewrite the reference).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "headless/headless_renderer.h"
#include "synthetic_frame.h"
#include "views/image_stats.h"

using namespace bedlab;
namespace fs = std::filesystem;

namespace {
views::ImageStats stats(const std::vector<unsigned char>& rgb, int w, int h) {
  return views::image_stats(rgb.data(), w, h, 3, std::size_t(w) * 3);
}
// RGB, top row first, as render_rgb returns.
std::vector<unsigned char> read_png(const std::string& path, int* w, int* h) {
  vtkNew<vtkPNGReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int d[3];
  img->GetDimensions(d);
  *w = d[0];
  *h = d[1];
  const int nc = img->GetNumberOfScalarComponents();
  std::vector<unsigned char> out(std::size_t(d[0]) * d[1] * 3);
  auto* px = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < d[1]; ++y)
    for (int x = 0; x < d[0]; ++x)
      for (int c = 0; c < 3; ++c)
        out[(std::size_t(y) * d[0] + x) * 3 + c] = px[(std::size_t(d[1] - 1 - y) * d[0] + x) * nc + c];
  return out;
}
// Pixels far from the background (which is light grey-blue): a particle's footprint.
std::size_t dark_pixels(const std::vector<unsigned char>& rgb) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    if (rgb[i] + rgb[i + 1] + rgb[i + 2] < 3 * 150) ++n;
  return n;
}
Frame one_particle(float d) {
  Frame f;
  f.box = {0.02, 0.02, 0.02};
  f.pos = {0.01f, 0.01f, 0.01f};
  f.vel = {0, 0, 0};
  f.omega = {0, 0, 0};
  f.diameter = {d};
  f.id = {0};
  return f;
}
}  // namespace

TEST(Headless, RendersWithoutAnyDisplay) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  const Frame f = synth::synthetic_frame();
  headless::HeadlessRenderer r(640, 360);
  auto rgb = r.render_rgb(f, {});
  ASSERT_EQ(rgb.size(), 640u * 360u * 3u);
  EXPECT_TRUE(views::looks_rendered(stats(rgb, 640, 360)));
  EXPECT_EQ(r.particles_drawn(), f.count());
  EXPECT_TRUE(r.slice_drawn());
  EXPECT_NE(r.overlay_text().find("U = 1.200 m/s"), std::string::npos);
}

TEST(Headless, ClipToSlabDrawsOnlyTheMidThirdOfZ) {
  const Frame f = synth::synthetic_frame();
  std::size_t expected = 0;
  for (std::size_t i = 0; i < f.count(); ++i) {
    const double z = f.pos[3 * i + 2];
    expected += (z >= f.box.z / 3 && z <= 2 * f.box.z / 3);
  }
  headless::HeadlessRenderer r(320, 240);
  views::ViewOptions o;
  o.clip_to_slab = true;
  o.layout = views::Layout::Particles;
  r.render_rgb(f, o);
  EXPECT_EQ(r.particles_drawn(), expected);
  EXPECT_GT(expected, 0u);
  EXPECT_LT(expected, f.count());
}

TEST(Headless, SplatAreaScalesWithTheDiameterSquared) {
  // Same camera (the box fixes it), diameters d and 2d: footprint area ratio 4 (within 10 %).
  headless::HeadlessRenderer r(400, 400);
  views::ViewOptions o;
  o.layout = views::Layout::Particles;
  o.camera = views::CameraPreset::Front;
  o.overlays = false;
  o.colour_by = views::ColourBy::Size;            // below the range: viridis' dark low end
  o.particle_range = views::ColourRange{100, 200};
  Frame empty = one_particle(0.002f);
  empty.pos.clear(); empty.vel.clear(); empty.omega.clear(); empty.diameter.clear(); empty.id.clear();
  const double a0 = double(dark_pixels(r.render_rgb(empty, o)));  // the box outline alone
  const double a1 = double(dark_pixels(r.render_rgb(one_particle(0.002f), o))) - a0;
  const double a2 = double(dark_pixels(r.render_rgb(one_particle(0.004f), o))) - a0;
  ASSERT_GT(a1, 50.0);
  EXPECT_NEAR(a2 / a1, 4.0, 0.4);
}

TEST(Headless, CameraPresetsGiveDifferentPictures) {
  const Frame f = synth::synthetic_frame();
  headless::HeadlessRenderer r(320, 240);
  views::ViewOptions o;
  o.layout = views::Layout::Particles;
  o.camera = views::CameraPreset::Front;
  const auto front = r.render_rgb(f, o);
  o.camera = views::CameraPreset::Side;
  const auto side = r.render_rgb(f, o);
  const auto d = views::rms_difference(front.data(), side.data(), 320, 240, 3, 960, 960);
  EXPECT_GT(std::max({d[0], d[1], d[2]}), 10.0);
}

TEST(Headless, MatchesTheReferenceImage) {
  const fs::path ref = fs::path(BEDLAB_UI_REFERENCE_DIR) / "synthetic_both_iso_640x360.png";
  const Frame f = synth::synthetic_frame();
  headless::HeadlessRenderer r(640, 360);
  views::ViewOptions o;  // side by side, iso camera, colour by v_y
  if (std::getenv("BEDLAB_UPDATE_REFERENCE")) {
    r.render_png(f, o, ref.string());
    GTEST_SKIP() << "reference rewritten: " << ref;
  }
  ASSERT_TRUE(fs::exists(ref)) << ref;
  const auto now = r.render_rgb(f, o);
  int w = 0, h = 0;
  const auto want = read_png(ref.string(), &w, &h);
  ASSERT_EQ(w, 640);
  ASSERT_EQ(h, 360);
  const auto d = views::rms_difference(now.data(), want.data(), w, h, 3, std::size_t(w) * 3, std::size_t(w) * 3);
  // Tolerance: llvmpipe versions differ in rasterisation details by a few levels; a wrong
  // camera, colour map or missing layer moves the RMS by tens.
  for (int c = 0; c < 3; ++c) EXPECT_LT(d[c], 6.0) << "channel " << c;
}

TEST(Headless, ChartPngHasTheSeriesColour) {
  views::Series s{"dp", {}, {}};
  for (int i = 0; i <= 50; ++i) {
    s.x.push_back(0.01 * i);
    s.y.push_back(500 + 100 * std::sin(0.2 * i));
  }
  const fs::path out = fs::temp_directory_path() / "bedlab_test_chart.png";
  headless::write_chart_png({s}, {"Pressure drop", "t (s)", "dP (Pa)"}, out.string(), 600, 400);
  ASSERT_TRUE(fs::exists(out));
  int w = 0, h = 0;
  const auto rgb = read_png(out.string(), &w, &h);
  EXPECT_EQ(w, 600);
  std::size_t line = 0;  // pixels of the series colour (31, 119, 180)
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    line += std::abs(rgb[i] - 31) < 40 && std::abs(rgb[i + 1] - 119) < 40 && std::abs(rgb[i + 2] - 180) < 40;
  EXPECT_GT(line, 300u);
  fs::remove(out);
}

TEST(Headless, WritingIntoAMissingDirectoryThrows) {
  headless::HeadlessRenderer r(64, 64);
  EXPECT_THROW(r.render_png(synth::synthetic_frame(256), {}, "/nonexistent-dir/x.png"), std::runtime_error);
}

int main(int argc, char** argv) {
  unsetenv("DISPLAY");  // and no X is needed at all: OSMesa
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

namespace {
struct PixelBox { int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1; };
template <class Pred>
PixelBox bounding_box(const std::vector<unsigned char>& rgb, int w, int h, int x_end, Pred pred) {
  PixelBox b;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < x_end; ++x) {
      const unsigned char* p = &rgb[(std::size_t(y) * w + x) * 3];
      if (!pred(p[0], p[1], p[2])) continue;
      b.x0 = std::min(b.x0, x); b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y); b.y1 = std::max(b.y1, y);
    }
  return b;
}
}  // namespace

TEST(Headless, GasSliceCoversTheWholeBoxCrossSection) {
  // The slice's cells tile the box face exactly (cell faces at 0 and box size), so the coloured
  // region must reach the box outline on all four sides. Drawing the image with its points at
  // cell centres but no border would leave half a cell (here 121 px / 24 cells / 2 ~ 2.5 px) of
  // background on each side (measured 4 px per side before the fix); tolerance 2.5 px, since the
  // outline (1.5 px wide, dark) is drawn over the slice's outermost pixels.
  Frame f = synth::synthetic_frame();
  f.pos.clear(); f.vel.clear(); f.omega.clear(); f.diameter.clear(); f.id.clear();
  headless::HeadlessRenderer r(400, 400);
  views::ViewOptions o;
  o.layout = views::Layout::Slice;
  o.overlays = false;
  const auto rgb = r.render_rgb(f, o);
  ASSERT_TRUE(r.slice_drawn());
  // Only left of the scalar bar (drawn from 0.82 of the width).
  const int x_end = 320;
  const auto outline = bounding_box(rgb, 400, 400, x_end, [](int R, int G, int B) { return R + G + B < 3 * 110 && std::abs(R - B) < 30; });
  const auto colour = bounding_box(rgb, 400, 400, x_end, [](int R, int G, int B) {
    return std::max({R, G, B}) - std::min({R, G, B}) > 60; });
  ASSERT_GT(outline.x1 - outline.x0, 50);
  ASSERT_GT(colour.x1 - colour.x0, 50);
  std::printf("outline x %d..%d y %d..%d, slice x %d..%d y %d..%d\n", outline.x0, outline.x1, outline.y0, outline.y1,
              colour.x0, colour.x1, colour.y0, colour.y1);
  EXPECT_NEAR(colour.x0, outline.x0, 2.5);
  EXPECT_NEAR(colour.x1, outline.x1, 2.5);
  EXPECT_NEAR(colour.y0, outline.y0, 2.5);
  EXPECT_NEAR(colour.y1, outline.y1, 2.5);
}

namespace {
// A frame with one particle of radius r at distance h from the slice plane (z = box/2) and a
// uniform gas field (one colour under the particle), for the cut-circle checks.
Frame cut_frame(double r, double h) {
  Frame f = one_particle(float(2 * r));
  f.method = "cfd-dem";
  f.pos[2] = float(0.01 + h);
  auto s = std::make_shared<GasSlice>();
  s->normal_axis = 2; s->position_m = 0.01; s->u_axis = 0; s->v_axis = 1;
  s->nu = 10; s->nv = 10; s->du = 0.002; s->dv = 0.002;
  s->values["void_fraction"].assign(100, 0.5f);
  f.slice = s;
  return f;
}
// Inside the gas plane (the bounding box of its yellow pixels, less 3 px for the box outline
// drawn on its edge): pixels that are light (the disc) or dark (the outline).
struct CutPixels { std::size_t light = 0, dark = 0; };
CutPixels cut_pixels(const std::vector<unsigned char>& rgb, int w, int h) {
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = &rgb[(std::size_t(y) * w + x) * 3];
      if (p[0] > 200 && p[2] < 100) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  CutPixels c;
  for (int y = y0 + 3; y <= y1 - 3; ++y)
    for (int x = x0 + 3; x <= x1 - 3; ++x) {
      const unsigned char* p = &rgb[(std::size_t(y) * w + x) * 3];
      if (p[2] > 150) ++c.light;
      if (p[0] + p[1] + p[2] < 3 * 110) ++c.dark;
    }
  return c;
}
bool inside(const std::array<int, 4>& r, int x, int y_from_bottom) {
  return x >= r[0] && x < r[2] && y_from_bottom >= r[1] && y_from_bottom < r[3];
}
}  // namespace

TEST(Headless, SliceDrawsTheCutCircleOfEachParticle) {
  // Figure 2 of the seed: a sphere of radius r cut by the plane at distance h shows a disc of
  // radius sqrt(r^2 - h^2). Disc area at h = 0.8 r over the area at h = 0: 1 - 0.64 = 0.36.
  headless::HeadlessRenderer r(500, 500);
  views::ViewOptions o;
  o.layout = views::Layout::Slice;
  o.overlays = false;
  o.slice_field = views::SliceField::VoidFraction;
  o.slice_range = views::ColourRange{0, 0.1};  // the uniform field at the top of viridis (yellow)
  o.cut_style = views::CutStyle::Disc;
  const double rad = 0.002;
  const auto c0 = cut_pixels(r.render_rgb(cut_frame(rad, 0), o), 500, 500);
  EXPECT_EQ(r.cut_particles_drawn(), 1u);
  const auto c8 = cut_pixels(r.render_rgb(cut_frame(rad, 0.8 * rad), o), 500, 500);
  const double a0 = double(c0.light + c0.dark), a8 = double(c8.light + c8.dark);  // disc + its rim
  std::printf("disc px: h = 0: %.0f, h = 0.8 r: %.0f (ratio %.3f)\n", a0, a8, a8 / a0);
  ASSERT_GT(a0, 500.0);
  EXPECT_NEAR(a8 / a0, 0.36, 0.05);
  // Beyond the radius the plane misses the particle: nothing is drawn.
  const auto miss = cut_pixels(r.render_rgb(cut_frame(rad, 1.05 * rad), o), 500, 500);
  EXPECT_EQ(r.cut_particles_drawn(), 0u);
  EXPECT_EQ(miss.light + miss.dark, 0u);
  // Outline style: only the rim (~1.5 px wide) of the same circle, no filled disc.
  o.cut_style = views::CutStyle::Outline;
  const auto ring = cut_pixels(r.render_rgb(cut_frame(rad, 0), o), 500, 500);
  const double circumference = 2 * std::numbers::pi * std::sqrt(a0 / std::numbers::pi);
  std::printf("ring px %zu, circumference %.0f px\n", ring.dark, circumference);
  EXPECT_GT(double(ring.dark), 0.7 * circumference);
  EXPECT_LT(double(ring.dark), 3.0 * circumference);
  EXPECT_EQ(ring.light, 0u);
}

TEST(Headless, ColourBarsAndTextStayOutsideThePictureAtTwoSizes) {
  // The overlays are the pixels that change when they are switched off (the picture stays in
  // place, see BedScene): none of them may fall inside a picture rectangle, and the box outline
  // (the picture) must lie inside it.
  Frame f = synth::synthetic_frame();
  f.box = {0.036, 0.043, 0.006};  // a wide bed (the LBM Table 1 box): the old layout put the bar on it
  for (auto [w, h] : {std::pair{640, 360}, std::pair{1600, 900}}) {
    headless::HeadlessRenderer r(w, h);
    views::ViewOptions o;
    o.layout = views::Layout::SideBySide;
    o.camera = views::CameraPreset::Front;
    const auto with = r.render_rgb(f, o);
    o.overlays = false;
    const auto without = r.render_rgb(f, o);
    const auto pics = {r.particle_picture_px(), r.slice_picture_px()};
    std::size_t overlay = 0, overlay_inside = 0, outline = 0, outline_outside = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = (std::size_t(y) * w + x) * 3;
        const int yb = h - 1 - y;  // rows come top first; the rectangles count from the bottom
        bool in = false;
        for (const auto& p : pics) in = in || inside(p, x, yb);
        if (std::abs(int(with[i]) - int(without[i])) + std::abs(int(with[i + 1]) - int(without[i + 1])) > 30) {
          ++overlay;
          overlay_inside += in;
        }
        const unsigned char* p = &without[i];
        if (p[0] < 70 && p[1] < 70 && p[2] < 70) {  // the dark box outline (particles are coloured)
          ++outline;
          outline_outside += !in;
        }
      }
    std::printf("%dx%d: overlay px %zu (inside the pictures %zu), outline px %zu (outside %zu)\n", w, h, overlay,
                overlay_inside, outline, outline_outside);
    EXPECT_GT(overlay, std::size_t(w * h / 200));
    EXPECT_EQ(overlay_inside, 0u);
    EXPECT_GT(outline, 100u);
    EXPECT_EQ(outline_outside, 0u);
  }
}

TEST(Headless, CompareDrawsTwoBedsUnderOneClock) {
  Frame a = synth::synthetic_frame(2000, 0.5, 0.3), b = synth::synthetic_frame(1500, 0.5, 0.3);
  b.method = "lbm-dem";
  for (std::size_t i = 0; i < b.count(); ++i) b.vel[3 * i + 1] *= -1;  // a different picture
  views::CompareSide sa, sb;
  sa.title = views::compare_title(a, "run A");
  sb.title = views::compare_title(b, "");
  for (double t : {0.0, 0.25, 0.5}) {
    sa.convection.x.push_back(t); sa.convection.y.push_back(1 + t);
    sa.bubbles.x.push_back(t); sa.bubbles.y.push_back(10 * t);
    sb.convection.x.push_back(t); sb.convection.y.push_back(5 * t);
    sb.bubbles.x.push_back(t); sb.bubbles.y.push_back(0);
  }
  const int w = 1200, h = 800;
  headless::CompareRenderer r(w, h);
  views::ViewOptions o;
  o.camera = views::CameraPreset::Front;
  const auto rgb = r.render_rgb(0.5, a, b, {sa, sb}, o);
  EXPECT_EQ(r.scene().clock_text(), "t = 0.500 s");
  EXPECT_EQ(r.scene().title(0), "CFD-DEM   U = 0.300 m/s   (run A)");
  EXPECT_EQ(r.scene().title(1), "LBM-DEM   U = 0.300 m/s");
  EXPECT_EQ(r.scene().bed(0).particles_drawn(), 2000u);
  EXPECT_EQ(r.scene().bed(1).particles_drawn(), 1500u);
  // Each half is a rendered picture, and the halves differ (two beds, not one drawn twice).
  std::vector<unsigned char> left, right;
  for (int y = 0; y < h; ++y) {
    const auto* row = &rgb[std::size_t(y) * w * 3];
    left.insert(left.end(), row, row + w / 2 * 3);
    right.insert(right.end(), row + w / 2 * 3, row + w * 3);
  }
  EXPECT_TRUE(views::looks_rendered(stats(left, w / 2, h)));
  EXPECT_TRUE(views::looks_rendered(stats(right, w / 2, h)));
  const auto d = views::rms_difference(left.data(), right.data(), w / 2, h, 3, std::size_t(w / 2) * 3, std::size_t(w / 2) * 3);
  EXPECT_GT(std::max({d[0], d[1], d[2]}), 5.0);
  // The beds' own time lines are off: the header's clock is the only one.
  EXPECT_FALSE(r.scene().bed(0).time_text_shown());
  EXPECT_FALSE(r.scene().bed(1).time_text_shown());
}
