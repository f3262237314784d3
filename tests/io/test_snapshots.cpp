// Snapshot round trips: what is written is what is read back, bit for bit (the independent
// number is the input itself); masses restored from the density match rho pi d^3 / 6.
#include <gtest/gtest.h>
#include <numbers>

#include "io/hdf5_snapshots.h"
#include "io_test_util.h"

namespace bedlab {
namespace {

using test::same_bits;

void expect_frames_equal(const Frame& a, const Frame& b) {
  EXPECT_TRUE(same_bits(a.time_s, b.time_s));
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.inlet_velocity_m_per_s, b.inlet_velocity_m_per_s));
  EXPECT_EQ(a.method, b.method);
  EXPECT_TRUE(same_bits(a.box.x, b.box.x) && same_bits(a.box.y, b.box.y) && same_bits(a.box.z, b.box.z));
  EXPECT_EQ(a.pos, b.pos);  // float vectors: operator== is exact
  EXPECT_EQ(a.vel, b.vel);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.diameter, b.diameter);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.diagnostics, b.diagnostics);
}

TEST(Snapshots, FrameRoundTripIsExact) {
  test::TempDir dir;
  const std::string path = dir.file("run.h5");
  Json scene = {{"name", "round-trip"}, {"box_m", {0.02, 0.08, 0.002}}, {"version", 1}};
  Json meta = {{"threads", 2}, {"host", "test"}};
  std::vector<Frame> written;
  {
    SnapshotWriter w(path, scene, meta);
    for (int s = 0; s < 3; ++s) {
      written.push_back(test::sample_frame(50 + s, 0.01 * s, 1000 * s));
      w.write(written.back());
    }
    EXPECT_EQ(w.count(), 3u);
  }
  SnapshotReader r(path);
  ASSERT_EQ(r.count(), 3u);
  EXPECT_FALSE(r.salvaged());
  EXPECT_EQ(r.scene_json(), scene);
  EXPECT_EQ(r.run_metadata(), meta);
  EXPECT_EQ(r.bedlab_version(), kBedlabVersion);
  const std::vector<double> t = r.times();
  ASSERT_EQ(t.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_TRUE(same_bits(t[s], 0.01 * s));
    expect_frames_equal(r.frame(s), written[s]);
  }
  EXPECT_EQ(r.frame(0).field, nullptr);
  EXPECT_EQ(r.frame(0).slice, nullptr);
}

TEST(Snapshots, DoubleParticlesRoundTripIsBitwise) {
  test::TempDir dir;
  const std::string path = dir.file("run.h5");
  const Particles p = test::sample_particles(257, 0.125);
  Frame context;
  context.method = "dem";
  context.box = {0.02, 0.1, 0.02};
  context.diagnostics["bed_void_fraction"] = 0.42;
  {
    SnapshotWriter w(path, Json::object(), Json::object());
    w.write(p, 0.2, 40000, context);
  }
  SnapshotReader r(path);
  ASSERT_EQ(r.count(), 1u);
  const double rho = 2500.0;
  const Particles q = r.particles(0, rho);
  ASSERT_EQ(q.size(), p.size());
  EXPECT_EQ(q.n_local, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(same_bits(q.pos[i][c], p.pos[i][c])) << i;
      ASSERT_TRUE(same_bits(q.vel[i][c], p.vel[i][c])) << i;
      ASSERT_TRUE(same_bits(q.omega[i][c], p.omega[i][c])) << i;
    }
    ASSERT_TRUE(same_bits(q.radius[i], p.radius[i])) << i;
    ASSERT_EQ(q.id[i], p.id[i]);
    const double d = 2 * p.radius[i];
    EXPECT_NEAR(q.mass[i], rho * std::numbers::pi * d * d * d / 6.0, 1e-15 * q.mass[i]);
    EXPECT_NEAR(1.0 / q.inv_inertia[i], 0.1 * q.mass[i] * d * d, 1e-12 * q.mass[i] * d * d);
  }
  const Frame f = r.frame(0);
  EXPECT_EQ(f.step, 40000);
  EXPECT_EQ(f.method, "dem");
  EXPECT_EQ(f.diagnostics.at("bed_void_fraction"), 0.42);
  EXPECT_THROW(r.particles(0, -1.0), InputError);
}

TEST(Snapshots, GasFieldAndSliceRoundTrip) {
  test::TempDir dir;
  const std::string path = dir.file("gas.h5");
  Frame f = test::sample_frame(10, 0.5, 7);
  auto field = test::sample_field(4, 5, 3);
  auto slice = std::make_shared<GasSlice>();
  slice->normal_axis = 2;
  slice->position_m = 1e-3;
  slice->u_axis = 0;
  slice->v_axis = 1;
  slice->nu = 4;
  slice->nv = 5;
  slice->origin_u = 0.1;
  slice->origin_v = 0.2;
  slice->du = 1e-3;
  slice->dv = 2e-3;
  for (int k = 0; k < 20; ++k) slice->values["gas_speed_m_per_s"].push_back(0.01f * static_cast<float>(k));
  f.field = field;
  f.slice = slice;
  { SnapshotWriter(path, Json::object(), Json::object()).write(f); }
  SnapshotReader r(path);
  ASSERT_EQ(r.count(), 1u);
  const Frame g = r.frame(0);
  ASSERT_NE(g.field, nullptr);
  EXPECT_EQ(g.field->nx, 4);
  EXPECT_EQ(g.field->ny, 5);
  EXPECT_EQ(g.field->nz, 3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(same_bits(g.field->origin[c], field->origin[c]));
    EXPECT_TRUE(same_bits(g.field->spacing[c], field->spacing[c]));
  }
  EXPECT_EQ(g.field->values, field->values);
  // Cell (i,j,k) = (3,1,2) sits at (k*ny + j)*nx + i and encodes 1000k + 100j + i.
  EXPECT_EQ(g.field->values.at("pressure_Pa")[(2 * 5 + 1) * 4 + 3], 2103.25f);
  ASSERT_NE(g.slice, nullptr);
  EXPECT_EQ(g.slice->nu, 4);
  EXPECT_EQ(g.slice->nv, 5);
  EXPECT_EQ(g.slice->du, 1e-3);
  EXPECT_EQ(g.slice->origin_v, 0.2);
  EXPECT_EQ(g.slice->values, slice->values);
  ASSERT_EQ(r.index().size(), 1u);
  EXPECT_TRUE(r.index()[0].has_field);
  EXPECT_EQ(r.index()[0].field.names, (std::vector<std::string>{"pressure_Pa", "void_fraction"}));
}

TEST(Snapshots, IndexAtTimePicksTheNearest) {
  test::TempDir dir;
  const std::string path = dir.file("t.h5");
  {
    SnapshotWriter w(path, Json::object(), Json::object());
    for (double t : {0.0, 0.1, 0.2, 0.4}) w.write(test::sample_frame(3, t, static_cast<std::int64_t>(t * 1e4)));
  }
  SnapshotReader r(path);
  EXPECT_EQ(r.index_at_time(-1.0), 0u);
  EXPECT_EQ(r.index_at_time(0.14), 1u);
  EXPECT_EQ(r.index_at_time(0.16), 2u);
  EXPECT_EQ(r.index_at_time(0.31), 3u);
  EXPECT_EQ(r.index_at_time(9.0), 3u);
}

TEST(Snapshots, AppendContinuesAndDropsLaterSnapshots) {
  test::TempDir dir;
  const std::string path = dir.file("resume.h5");
  Json scene = {{"name", "resume"}};
  {
    SnapshotWriter w(path, scene, Json::object());
    for (int s = 0; s < 4; ++s) w.write(test::sample_frame(5, 0.1 * s, s));
  }
  // A resume from t = 0.1 s: snapshots after it are rewritten by the resumed run.
  SnapshotWriter::Options opt;
  opt.append = true;
  opt.drop_after_time_s = 0.15;
  {
    SnapshotWriter w(path, Json::object(), Json::object(), opt);
    EXPECT_EQ(w.count(), 2u);
    w.write(test::sample_frame(5, 0.25, 25));
  }
  SnapshotReader r(path);
  EXPECT_EQ(r.scene_json(), scene);  // kept from the original run
  ASSERT_EQ(r.count(), 3u);
  EXPECT_EQ(r.times(), (std::vector<double>{0.0, 0.1, 0.25}));
  EXPECT_EQ(r.frame(2).step, 25);
}

TEST(Snapshots, EmptyRunIsReadable) {
  test::TempDir dir;
  const std::string path = dir.file("empty.h5");
  {
    SnapshotWriter w(path, Json::object(), Json::object());
    w.write(test::sample_frame(0, 0.0, 0));  // zero particles is legal (e.g. all left the box)
  }
  SnapshotReader r(path);
  ASSERT_EQ(r.count(), 1u);
  EXPECT_EQ(r.frame(0).count(), 0u);
  EXPECT_EQ(r.particles(0, 1000).size(), 0u);
}

}  // namespace
}  // namespace bedlab

namespace bedlab {
namespace {

// Scene JSON beyond HDF5's 64 KiB compact-attribute limit (a scene with a long inlet table).
TEST(Snapshots, LargeSceneJsonSurvives) {
  test::TempDir dir;
  const std::string path = dir.file("big.h5");
  Json scene = {{"name", "big"}, {"table", Json::array()}};
  for (int i = 0; i < 20000; ++i) scene["table"].push_back({0.001 * i, 0.3 + 1e-6 * i});
  ASSERT_GT(scene.dump().size(), 200000u);
  { SnapshotWriter(path, scene, Json::object()).write(test::sample_frame(2, 0, 0)); }
  EXPECT_EQ(SnapshotReader(path).scene_json(), scene);
}

}  // namespace
}  // namespace bedlab
