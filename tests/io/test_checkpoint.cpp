// Checkpoints: bitwise round trip of the whole state, and atomicity: a failed write never
// replaces a good checkpoint, and a writer killed with SIGKILL at a random moment always
// leaves a complete, consistent checkpoint on disk.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <thread>

#include "io/atomic_file.h"
#include "io/checkpoint.h"
#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"
#include "io_test_util.h"

namespace bedlab {
namespace {

namespace fs = std::filesystem;
using test::same_bits;

void expect_particles_bitwise(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.n_local, b.n_local);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(same_bits(a.pos[i][c], b.pos[i][c]));
      ASSERT_TRUE(same_bits(a.vel[i][c], b.vel[i][c]));
      ASSERT_TRUE(same_bits(a.omega[i][c], b.omega[i][c]));
      ASSERT_TRUE(same_bits(a.force[i][c], b.force[i][c]));
      ASSERT_TRUE(same_bits(a.torque[i][c], b.torque[i][c]));
    }
    ASSERT_TRUE(same_bits(a.radius[i], b.radius[i]));
    ASSERT_TRUE(same_bits(a.mass[i], b.mass[i]));
    ASSERT_TRUE(same_bits(a.inv_mass[i], b.inv_mass[i]));
    ASSERT_TRUE(same_bits(a.inv_inertia[i], b.inv_inertia[i]));
    ASSERT_EQ(a.id[i], b.id[i]);
  }
}

ExtraState sample_extra(double tag) {
  return {{"contact_history", {tag, tag / 3.0, -tag, 1e-300}}, {"gas.pressure_Pa", {}}, {"empty_ok", {}}};
}

TEST(Checkpoint, RoundTripIsBitwise) {
  test::TempDir dir;
  const std::string path = dir.file("state.h5");
  Particles p = test::sample_particles(123, 0.5);
  p.inv_mass[5] = 0;  // a frozen particle
  p.inv_inertia[5] = 0;
  const Json scene = {{"name", "ckpt"}, {"run", {{"duration_s", 1.5}}}};
  write_checkpoint(path, p, 0.123456789, 98765, scene, sample_extra(0.7));
  const Checkpoint c = read_checkpoint(path);
  expect_particles_bitwise(c.particles, p);
  EXPECT_TRUE(same_bits(c.time_s, 0.123456789));
  EXPECT_EQ(c.step, 98765);
  EXPECT_EQ(c.scene, scene);
  EXPECT_EQ(c.extra_state, sample_extra(0.7));
  EXPECT_EQ(c.bedlab_version, kBedlabVersion);
  EXPECT_FALSE(fs::exists(io::temp_path_for(path)));
}

// Effect state keys are "<effect>/<array>"; '/' and '%' survive the round trip (escaped in the
// HDF5 dataset name), an empty key is refused.
TEST(Checkpoint, EffectStateKeysWithSlashesRoundTrip) {
  test::TempDir dir;
  const std::string path = dir.file("keys.h5");
  const ExtraState extra = {{"contacts/history", {1, 2, 0.25, -0.5, 1e-9}},
                            {"gas:cfd/p_Pa", {101325.0}},
                            {"odd%2Fname/x", {3}},
                            {".", {4}}};
  write_checkpoint(path, test::sample_particles(4, 0.1), 1.0, 10, Json::object(), extra);
  EXPECT_EQ(read_checkpoint(path).extra_state, extra);
  EXPECT_THROW(write_checkpoint(path, test::sample_particles(4, 0.1), 1.0, 10, Json::object(), {{"", {1}}}),
               std::invalid_argument);
}

TEST(Checkpoint, FailedWriteKeepsTheGoodCheckpoint) {
  test::TempDir dir;
  const std::string path = dir.file("state.h5");
  const Particles good = test::sample_particles(40, 1.0);
  write_checkpoint(path, good, 1.0, 100, Json::object(), sample_extra(1.0));
  const std::string before = test::slurp(path);

  // 1. Fails mid-write (positions already in the temp file, then a short force array).
  Particles broken = test::sample_particles(40, 2.0);
  broken.force.resize(10);
  EXPECT_THROW(write_checkpoint(path, broken, 2.0, 200, Json::object()), std::invalid_argument);
  // 2. A blown-up state is refused outright.
  Particles nan_state = test::sample_particles(40, 3.0);
  nan_state.vel[17].y = std::nan("");
  try {
    write_checkpoint(path, nan_state, 3.0, 300, Json::object());
    ADD_FAILURE() << "non-finite state written";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("particle 17"), std::string::npos) << e.what();
  }
  // 3. The content producer throws after writing part of the temp file.
  EXPECT_THROW(io::replace_atomically(path,
                                      [](const std::string& temp) {
                                        std::ofstream(temp) << "half a checkpoint";
                                        throw std::runtime_error("disk full (simulated)");
                                      }),
               std::runtime_error);
  // 4. The destination directory cannot be written.
  const std::string nowhere = dir.file("missing-dir/state.h5");
  try {
    write_checkpoint(nowhere, good, 1.0, 100, Json::object());
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
  }

  EXPECT_EQ(test::slurp(path), before);
  EXPECT_FALSE(fs::exists(io::temp_path_for(path)));
  const Checkpoint c = read_checkpoint(path);
  EXPECT_EQ(c.step, 100);
  expect_particles_bitwise(c.particles, good);
}

TEST(Checkpoint, ReadErrorsNameTheFileAndTheProblem) {
  test::TempDir dir;
  auto expect_msg = [](const std::string& path, const std::string& fragment) {
    try {
      read_checkpoint(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect_msg(dir.file("none.h5"), "does not exist");
  std::ofstream(dir.file("text.h5")) << "not a checkpoint";
  expect_msg(dir.file("text.h5"), "not an HDF5 file");
  { SnapshotWriter(dir.file("snap.h5"), Json::object(), Json::object()).write(test::sample_frame(2, 0, 0)); }
  expect_msg(dir.file("snap.h5"), "format is 'bedlab-snapshots'");
  write_checkpoint(dir.file("cut.h5"), test::sample_particles(500), 0, 0, Json::object());
  fs::resize_file(dir.file("cut.h5"), fs::file_size(dir.file("cut.h5")) / 2);
  expect_msg(dir.file("cut.h5"), "truncated");

  // Another checkpoint format version (a newer bedlab): refused with both versions named.
  write_checkpoint(dir.file("v2.h5"), test::sample_particles(5), 0, 0, Json::object());
  {
    h5::H5Session s;
    h5::Handle f(H5Fopen(dir.file("v2.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    h5::write_attr(f, "format_version", std::int64_t{2});
  }
  expect_msg(dir.file("v2.h5"), "checkpoint format version 2 is not supported (this build reads version 1)");

  // One flipped bit inside the particle data: the Fletcher-32 checksum catches it; the state is
  // never loaded with a wrong value.
  const Particles p = test::sample_particles(500);
  write_checkpoint(dir.file("flip.h5"), p, 0, 0, Json::object());
  std::string bytes = test::slurp(dir.file("flip.h5"));
  const double needle = p.vel[250].z;
  const std::size_t at = bytes.find(std::string(reinterpret_cast<const char*>(&needle), sizeof needle));
  ASSERT_NE(at, std::string::npos);
  bytes[at + 3] ^= 0x10;
  std::ofstream(dir.file("flip.h5"), std::ios::binary) << bytes;
  expect_msg(dir.file("flip.h5"), "corrupt checkpoint file");
}

// The child writes checkpoints in a loop; step k holds sample_particles(n, k) and an extra
// array of length k % 50 filled with k. Killed at a random moment, what is on disk must be
// exactly one of the states it wrote.
TEST(Checkpoint, SigkillMidWriteLeavesACompleteCheckpoint) {
  test::TempDir dir;
  const std::string path = dir.file("killed.h5");
  const std::size_t n = 2000;
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 8; ++trial) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      try {
        for (std::int64_t k = 1;; ++k) {
          const std::vector<double> extra(static_cast<std::size_t>(k % 50), static_cast<double>(k));
          write_checkpoint(path, test::sample_particles(n, static_cast<double>(k)), 0.001 * static_cast<double>(k), k,
                           Json{{"trial", trial}}, {{"history", extra}});
          if (k == 1 && ::write(fds[1], "1", 1) != 1) ::_exit(3);
        }
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(fds[1]);
    char c = 0;
    ASSERT_EQ(::read(fds[0], &c, 1), 1);
    ::close(fds[0]);
    std::this_thread::sleep_for(std::chrono::microseconds(rng() % 40000));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "checkpoint child failed on its own, status " << status;

    const Checkpoint got = read_checkpoint(path);
    const std::int64_t k = got.step;
    ASSERT_GE(k, 1);
    EXPECT_EQ(got.scene, (Json{{"trial", trial}}));
    EXPECT_TRUE(same_bits(got.time_s, 0.001 * static_cast<double>(k)));
    expect_particles_bitwise(got.particles, test::sample_particles(n, static_cast<double>(k)));
    EXPECT_EQ(got.extra_state.at("history"),
              std::vector<double>(static_cast<std::size_t>(k % 50), static_cast<double>(k)));
  }
  // A stale temp file from the killed writer does not disturb the next write.
  write_checkpoint(path, test::sample_particles(3), 9.0, 9, Json::object());
  EXPECT_EQ(read_checkpoint(path).step, 9);
}

}  // namespace
}  // namespace bedlab
