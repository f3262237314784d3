// Compact recordings (io/recording.h, bedlab-cli export): what a replay needs, stored small and
// read back through the ordinary SnapshotReader.
//  - every real number within the stated bit-rounding bound, 2^-12 relative, of the source;
//    ids exact; no spins (zeros); the 3-D field dropped unless asked for; the time selection (--every, --from, --to);
//  - the coarsened slice is the block mean of the source slice (an exact sum of the cells);
//  - the XDMF sidecar declares 4-byte numbers for the float32 arrays;
//  - bad options name the option, and a failed export leaves an existing recording untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/errors.h"
#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"
#include "io/recording.h"
#include "io_test_util.h"

using namespace bedlab;
using test::TempDir;

namespace {

std::shared_ptr<GasSlice> sample_slice(int nu, int nv) {
  auto s = std::make_shared<GasSlice>();
  s->nu = nu;
  s->nv = nv;
  s->origin_u = 0.001;
  s->origin_v = 0.002;
  s->du = s->dv = 1e-4;
  s->position_m = 0.0027;
  auto& u = s->values["gas_velocity_y_m_per_s"];
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) u.push_back(static_cast<float>(0.3 + 0.01 * i - 0.002 * j + 1e-5 * i * j));
  return s;
}

// A run file of `count` snapshots every 0.05 s, each with a slice and a 3-D field.
std::string write_run(const TempDir& d, int count, std::size_t n = 50) {
  const std::string path = d.file("snapshots.h5");
  SnapshotWriter w(path, Json{{"name", "recording-test"}}, Json{{"dt_s", 1e-6}});
  for (int k = 0; k < count; ++k) {
    Frame f = test::sample_frame(n, 0.05 * k, 1000 * k);
    f.slice = sample_slice(24, 16);
    f.field = test::sample_field(4, 5, 3);
    w.write(f);
  }
  return path;
}

}  // namespace

TEST(Recording, RoundMantissaKeepsTwelveSignificantBits) {
  const double bound = std::ldexp(1.0, -h5::kCompactMantissaBits);  // half an ulp of 12 bits, relative
  for (float x : {1.0f / 3.0f, -2.718281828f, 0.0287f, 1e-9f, 6.02e23f, 0.9e-3f}) {
    const float r = h5::round_mantissa(x);
    EXPECT_LE(std::abs(double(r) - double(x)), bound * std::abs(double(x))) << x;
    std::uint32_t b;
    std::memcpy(&b, &r, sizeof b);
    EXPECT_EQ(b & ((1u << (24 - h5::kCompactMantissaBits)) - 1u), 0u) << "low bits not zeroed for " << x;
  }
  EXPECT_EQ(h5::round_mantissa(0.0f), 0.0f);
  EXPECT_EQ(h5::round_mantissa(1.5f), 1.5f);  // already representable
  EXPECT_TRUE(std::isnan(h5::round_mantissa(std::nanf(""))));
  EXPECT_TRUE(std::isinf(h5::round_mantissa(INFINITY)));
}

TEST(Recording, ValuesWithinTheRoundingBoundIdsExactFieldDropped) {
  TempDir d;
  const std::string src = write_run(d, 5);
  const std::string out = d.file("rec.h5");
  RecordingOptions o;
  const RecordingResult r = write_recording(src, out, o);
  EXPECT_EQ(r.snapshots, 5u);
  EXPECT_LT(r.bytes, r.source_bytes);
  SnapshotReader a(src), b(out);
  ASSERT_EQ(b.count(), 5u);
  EXPECT_EQ(b.scene_json()["name"], "recording-test");
  EXPECT_EQ(b.run_metadata()["recording"]["slice_stride"], 1);
  const double bound = std::ldexp(1.0, -h5::kCompactMantissaBits);
  for (std::size_t k = 0; k < 5; ++k) {
    const Frame fa = a.frame(k), fb = b.frame(k);
    EXPECT_EQ(fa.time_s, fb.time_s);
    EXPECT_EQ(fa.step, fb.step);
    EXPECT_EQ(fa.diagnostics.at("bed_height_m"), fb.diagnostics.at("bed_height_m"));
    ASSERT_EQ(fa.pos.size(), fb.pos.size());
    for (std::size_t i = 0; i < fa.pos.size(); ++i) {
      EXPECT_LE(std::abs(fb.pos[i] - fa.pos[i]), bound * std::abs(fa.pos[i])) << i;
      EXPECT_LE(std::abs(fb.vel[i] - fa.vel[i]), bound * std::abs(fa.vel[i])) << i;
      EXPECT_EQ(fb.omega[i], 0.0f) << "a recording stores no spins";
    }
    EXPECT_EQ(fa.id, fb.id);
    EXPECT_EQ(fb.field, nullptr);
    ASSERT_NE(fb.slice, nullptr);
    const auto& ua = fa.slice->values.at("gas_velocity_y_m_per_s");
    const auto& ub = fb.slice->values.at("gas_velocity_y_m_per_s");
    ASSERT_EQ(ua.size(), ub.size());
    for (std::size_t i = 0; i < ua.size(); ++i) EXPECT_LE(std::abs(ub[i] - ua[i]), bound * std::abs(ua[i]));
  }
  // The sidecar declares the 4-byte storage of the particle arrays.
  const std::string xmf = test::slurp(d.file("rec.xmf"));
  EXPECT_NE(xmf.find("Precision=\"4\" Format=\"HDF\">rec.h5:/snapshots/000000/position"), std::string::npos) << xmf;
  EXPECT_EQ(xmf.find("Precision=\"8\" Format=\"HDF\">rec.h5:/snapshots/000000/position"), std::string::npos);
  EXPECT_EQ(xmf.find("angular_velocity"), std::string::npos) << "the sidecar names a dataset the file does not hold";
  // --keep-field keeps the 3-D field.
  o.keep_field = true;
  write_recording(src, d.file("rec-field.h5"), o);
  EXPECT_NE(SnapshotReader(d.file("rec-field.h5")).frame(2).field, nullptr);
}

TEST(Recording, TimeSelection) {
  TempDir d;
  const std::string src = write_run(d, 9, 5);  // t = 0, 0.05, ..., 0.4
  RecordingOptions o;
  o.every_s = 0.1;
  o.from_s = 0.05;
  o.to_s = 0.3;
  write_recording(src, d.file("rec.h5"), o);
  const std::vector<double> t = SnapshotReader(d.file("rec.h5")).times();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t[0], 0.05, 1e-12);
  EXPECT_NEAR(t[1], 0.15, 1e-12);
  EXPECT_NEAR(t[2], 0.25, 1e-12);
}

TEST(Recording, CoarsenedSliceIsTheBlockMean) {
  const auto s = sample_slice(24, 16);
  const GasSlice c = coarsened_slice(*s, 4);
  EXPECT_EQ(c.nu, 6);
  EXPECT_EQ(c.nv, 4);
  EXPECT_DOUBLE_EQ(c.du, 4e-4);
  EXPECT_DOUBLE_EQ(c.origin_u, s->origin_u);
  EXPECT_DOUBLE_EQ(c.nu * c.du, s->nu * s->du);  // same extent (24 = 6 x 4)
  const auto& v = s->values.at("gas_velocity_y_m_per_s");
  const auto& cv = c.values.at("gas_velocity_y_m_per_s");
  // Block (i, j) = cells 4i..4i+3, 4j..4j+3: the mean of the bilinear-plus-product formula.
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 6; ++i) {
      double sum = 0;
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) sum += v[(4 * j + b) * 24 + 4 * i + a];
      const double mi = 4 * i + 1.5, mj = 4 * j + 1.5;  // mean index of the block
      EXPECT_NEAR(cv[j * 6 + i], sum / 16, 1e-6);
      EXPECT_NEAR(cv[j * 6 + i], 0.3 + 0.01 * mi - 0.002 * mj + 1e-5 * mi * mj, 1e-6);
    }
  // The slice's total (mean times area) is unchanged when the stride divides it.
  double total = 0, ctotal = 0;
  for (float x : v) total += x;
  for (float x : cv) ctotal += x * 16;
  EXPECT_NEAR(ctotal, total, 1e-4 * std::abs(total));
  EXPECT_THROW(coarsened_slice(*s, 0), std::invalid_argument);
  EXPECT_THROW(coarsened_slice(*s, 17), std::invalid_argument);
}

TEST(Recording, BadOptionsNameTheOptionAndKeepAnExistingRecording) {
  TempDir d;
  const std::string src = write_run(d, 3, 5);
  const std::string out = d.file("rec.h5");
  write_recording(src, out, RecordingOptions{});
  const std::string before = test::slurp(out);
  auto expect_field = [&](RecordingOptions o, const std::string& field) {
    try {
      write_recording(src, out, o);
      ADD_FAILURE() << "no error for " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
    EXPECT_EQ(test::slurp(out), before) << "a failed export changed the existing recording (" << field << ")";
  };
  RecordingOptions o;
  o.slice_stride = 32;  // larger than the 24 x 16 slice
  expect_field(o, "--slice-stride");
  o = {};
  o.from_s = 5;  // no snapshot after 0.1 s
  o.to_s = 6;
  expect_field(o, "--from");
  o = {};
  o.to_s = -1;
  expect_field(o, "--to");
  try {
    write_recording(src, src, RecordingOptions{});
    ADD_FAILURE() << "exported onto its own source";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--out");
  }
  EXPECT_THROW(write_recording(d.file("missing.h5"), d.file("x.h5"), RecordingOptions{}), InputError);
}
