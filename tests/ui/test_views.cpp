// The views' plain helpers (no GL): option names, colour quantities, slab clipping, slice
// resampling from a 3-D field, pixel statistics. Expected values are computed by hand here.
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.h"
#include "synthetic_frame.h"
#include "views/frame_quantities.h"
#include "views/image_stats.h"
#include "views/view_options.h"

using namespace bedlab;
using namespace bedlab::views;

TEST(ViewOptions, NamesRoundTripAndBadNamesListTheAllowedOnes) {
  for (auto c : all_colour_by()) EXPECT_EQ(parse_colour_by(to_string(c)), c);
  for (auto f : all_slice_fields()) EXPECT_EQ(parse_slice_field(to_string(f)), f);
  for (auto c : all_cameras()) EXPECT_EQ(parse_camera(to_string(c)), c);
  EXPECT_EQ(parse_layout("both"), Layout::SideBySide);
  try {
    parse_camera("top", "--camera");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--camera");
    EXPECT_NE(std::string(e.what()).find("front, side, iso"), std::string::npos);
  }
}

TEST(FrameQuantities, VelocitySpeedSizeAndIdBands) {
  Frame f;
  f.box = {1, 1, 3};
  f.pos = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 1.5f, 0.5f, 0.5f, 2.5f, 0.5f, 0.5f, 1.0f};
  f.vel = {3, 4, 0, 0, -2, 0, 1, 2, 2, 0, 0, 0};
  f.diameter = {1e-3f, 2e-3f, 1.5e-3f, 1e-3f};
  f.id = {0, 1, 2, 3};
  auto vy = particle_values(f, ColourBy::VerticalVelocity, 8);
  EXPECT_FLOAT_EQ(vy[0], 4.f);
  EXPECT_FLOAT_EQ(vy[1], -2.f);
  auto sp = particle_values(f, ColourBy::Speed, 8);
  EXPECT_FLOAT_EQ(sp[0], 5.f);  // 3-4-5
  EXPECT_FLOAT_EQ(sp[2], 3.f);  // 1-2-2
  auto d = particle_values(f, ColourBy::Size, 8);
  EXPECT_FLOAT_EQ(d[1], 2.f);   // mm
  auto bands = particle_values(f, ColourBy::IdStripes, 2);  // ids 0..3 in 2 bands: 0 0 1 1
  EXPECT_EQ(bands, (std::vector<float>{0, 0, 1, 1}));
  // mid third of z in a box of depth 3: only z in [1, 2]
  auto idx = visible_particles(f, true);
  EXPECT_EQ(idx, (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(visible_particles(f, false).size(), 4u);
}

TEST(FrameQuantities, RangesAreSymmetricForSignedQuantities) {
  auto r = data_range({-1.f, 3.f, 0.5f}, true);
  EXPECT_DOUBLE_EQ(r.lo, -3.0);
  EXPECT_DOUBLE_EQ(r.hi, 3.0);
  r = data_range({2.f, 5.f}, false);
  EXPECT_DOUBLE_EQ(r.lo, 2.0);
  EXPECT_DOUBLE_EQ(r.hi, 5.0);
  r = data_range({7.f, 7.f}, false);  // degenerate: widened, still contains the value
  EXPECT_LT(r.lo, 7.0);
  EXPECT_GT(r.hi, 7.0);
}

TEST(FrameQuantities, SliceExtractedFromAFieldMatchesTheCellFormula) {
  GasField3D g;
  g.nx = 4; g.ny = 5; g.nz = 6;
  g.origin = {0, 0, 0};
  g.spacing = {0.1, 0.2, 0.5};
  auto& v = g.values["gas_velocity_y_m_per_s"];
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) v.push_back(float(i + 10 * j + 100 * k));
  // z = 1.3 m lies in layer k = floor(1.3 / 0.5) = 2, whose centre is 1.25
  GasSlice s = extract_slice(g, 2, 1.3);
  EXPECT_EQ(s.nu, 4);
  EXPECT_EQ(s.nv, 5);
  EXPECT_DOUBLE_EQ(s.position_m, 1.25);
  EXPECT_FLOAT_EQ(s.values.at("gas_velocity_y_m_per_s")[3 * 4 + 1], float(1 + 30 + 200));
  // normal x: in-plane (y, z); x = 0.25 -> layer 2
  s = extract_slice(g, 0, 0.25);
  EXPECT_EQ(s.u_axis, 1);
  EXPECT_EQ(s.v_axis, 2);
  EXPECT_FLOAT_EQ(s.values.at("gas_velocity_y_m_per_s")[4 * 5 + 3], float(2 + 30 + 400));
  // outside the field clamps to the last layer
  EXPECT_DOUBLE_EQ(extract_slice(g, 2, 99).position_m, 2.75);
}

TEST(FrameQuantities, GasSpeedFromComponentsWhenNotStored) {
  GasSlice s;
  s.nu = 2; s.nv = 1;
  s.values["gas_velocity_x_m_per_s"] = {3, 0};
  s.values["gas_velocity_y_m_per_s"] = {4, 1};
  auto sp = slice_values(s, SliceField::GasSpeed);
  ASSERT_EQ(sp.size(), 2u);
  EXPECT_FLOAT_EQ(sp[0], 5.f);
  EXPECT_FLOAT_EQ(sp[1], 1.f);
  EXPECT_TRUE(slice_values(s, SliceField::Pressure).empty());
}

TEST(ImageStats, UniformImageIsBlankAndAGradientIsNot) {
  std::vector<unsigned char> flat(64 * 32 * 3, 200), grad(64 * 32 * 3);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) grad[(y * 64 + x) * 3 + c] = static_cast<unsigned char>(4 * x + c * y);
  auto a = image_stats(flat.data(), 64, 32, 3, 64 * 3);
  EXPECT_DOUBLE_EQ(a.mean[0], 200.0);
  EXPECT_DOUBLE_EQ(a.max_stddev(), 0.0);
  EXPECT_EQ(a.distinct_colours, 1u);
  EXPECT_FALSE(looks_rendered(a));
  EXPECT_TRUE(looks_rendered(image_stats(grad.data(), 64, 32, 3, 64 * 3)));
  auto rms = rms_difference(flat.data(), flat.data(), 64, 32, 3, 64 * 3, 64 * 3);
  EXPECT_DOUBLE_EQ(rms[1], 0.0);
  std::vector<unsigned char> off = flat;
  for (auto& p : off) p = 210;
  EXPECT_DOUBLE_EQ(rms_difference(flat.data(), off.data(), 64, 32, 3, 192, 192)[2], 10.0);
}
