// Bad and damaged snapshot files: each gives an InputError naming the file and the problem,
// never a crash; damage confined to the tail (a run killed or a copy cut short) keeps the
// earlier snapshots intact, bit for bit.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <random>
#include <thread>

#include "io/checkpoint.h"
#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"
#include "io_test_util.h"

namespace bedlab {
namespace {

namespace fs = std::filesystem;

// Runs `f`, expects an InputError whose message names `path` and contains `fragment`.
template <class F>
void expect_input_error(F&& f, const std::string& path, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << path << " (expected '" << fragment << "')";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

// Writes n_snap snapshots of n particles; returns the file size after each write.
std::vector<std::uintmax_t> write_run(const std::string& path, int n_snap, std::size_t n) {
  std::vector<std::uintmax_t> sizes;
  SnapshotWriter w(path, Json{{"name", "damaged"}}, Json::object());
  for (int s = 0; s < n_snap; ++s) {
    w.write(test::sample_frame(n, 0.01 * s, s));
    sizes.push_back(fs::file_size(path));
  }
  return sizes;
}

void expect_intact(const SnapshotReader& r, std::size_t i, std::size_t n) {
  const Frame want = test::sample_frame(n, 0.01 * static_cast<double>(i), static_cast<std::int64_t>(i));
  const Frame got = r.frame(i);
  EXPECT_EQ(got.step, want.step);
  EXPECT_EQ(got.pos, want.pos);
  EXPECT_EQ(got.vel, want.vel);
  EXPECT_EQ(got.omega, want.omega);
  EXPECT_EQ(got.diameter, want.diameter);
  EXPECT_EQ(got.id, want.id);
}

TEST(SnapshotErrors, MissingFile) {
  test::TempDir dir;
  const std::string path = dir.file("nope.h5");
  expect_input_error([&] { SnapshotReader r(path); }, path, "does not exist");
}

TEST(SnapshotErrors, TextFileNamedH5) {
  test::TempDir dir;
  const std::string path = dir.file("notes.h5");
  std::ofstream(path) << "time_s,bed_height_m\n0,0.026\n";
  expect_input_error([&] { SnapshotReader r(path); }, path, "not an HDF5 file");
  const std::string empty = dir.file("empty.h5");
  std::ofstream{empty};
  expect_input_error([&] { SnapshotReader r(empty); }, empty, "empty");
}

TEST(SnapshotErrors, Hdf5WithoutFormatAttribute) {
  test::TempDir dir;
  const std::string path = dir.file("foreign.h5");
  {
    h5::H5Session s;
    h5::Handle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    double v[3] = {1, 2, 3};
    h5::write_dataset(f, "data", {3}, v);
  }
  expect_input_error([&] { SnapshotReader r(path); }, path, "no root attribute 'format'");
}

TEST(SnapshotErrors, OtherBedlabFormat) {
  test::TempDir dir;
  const std::string path = dir.file("checkpoint.h5");
  write_checkpoint(path, test::sample_particles(3), 0.0, 0, Json::object());
  expect_input_error([&] { SnapshotReader r(path); }, path, "format is 'bedlab-checkpoint'");
}

TEST(SnapshotErrors, WrongFormatVersion) {
  test::TempDir dir;
  const std::string path = dir.file("future.h5");
  write_run(path, 1, 4);
  {
    h5::H5Session s;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    h5::write_attr(f, "format_version", std::int64_t{2});
  }
  expect_input_error([&] { SnapshotReader r(path); }, path, "version 2 is not supported");
}

TEST(SnapshotErrors, TruncatedInTheLastSnapshotKeepsTheEarlierOnes) {
  test::TempDir dir;
  const std::string path = dir.file("cut.h5");
  const std::size_t n = 2000;
  const auto sizes = write_run(path, 3, n);
  fs::resize_file(path, (sizes[1] + sizes[2]) / 2);  // mid-way through the third snapshot
  SnapshotReader r(path);
  EXPECT_TRUE(r.salvaged());
  EXPECT_NE(r.salvage_note().find("truncated"), std::string::npos) << r.salvage_note();
  ASSERT_EQ(r.count(), 2u) << r.salvage_note();
  expect_intact(r, 0, n);
  expect_intact(r, 1, n);
  // A damaged file is never appended to in place (the run would build on a hole): resuming
  // rebuilds it from the two snapshots that checksum, bit for bit, and appends to the rebuilt file.
  SnapshotWriter::Options opt;
  opt.append = true;
  {
    SnapshotWriter w(path, Json::object(), Json::object(), opt);
    EXPECT_NE(w.note().find("damaged"), std::string::npos) << w.note();
    EXPECT_EQ(w.count(), 2u);
    w.write(test::sample_frame(n, 0.03, 3));
  }
  SnapshotReader again(path);
  EXPECT_FALSE(again.salvaged()) << again.salvage_note();
  ASSERT_EQ(again.count(), 3u);
  expect_intact(again, 0, n);
  expect_intact(again, 1, n);
}

TEST(SnapshotErrors, TruncatedBeforeAnySnapshotIsAClearError) {
  test::TempDir dir;
  const std::string path = dir.file("cut0.h5");
  const auto sizes = write_run(path, 3, 2000);
  fs::resize_file(path, sizes[0] / 2);
  expect_input_error([&] { SnapshotReader r(path); }, path, "truncated");
}

TEST(SnapshotErrors, CorruptTailDamagesOnlyTheLastSnapshot) {
  test::TempDir dir;
  const std::string path = dir.file("garbled.h5");
  const std::size_t n = 2000;
  const auto sizes = write_run(path, 3, n);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const std::uintmax_t from = (sizes[1] + sizes[2]) / 2;
    f.seekp(static_cast<std::streamoff>(from));
    std::mt19937 rng(7);
    for (std::uintmax_t b = from; b < sizes[2]; ++b) f.put(static_cast<char>(rng() & 0xff));
  }
  SnapshotReader r(path);
  ASSERT_GE(r.count(), 2u);
  expect_intact(r, 0, n);
  expect_intact(r, 1, n);
  if (r.count() == 3) {  // the garbage hit raw data: the checksum catches it on read
    expect_input_error([&] { r.frame(2); }, path, "snapshot /snapshots/000002 is corrupt");
  } else {
    EXPECT_TRUE(r.salvaged());
  }
}

// What a kill while HDF5 rewrites the /snapshots header in place can leave: a header with a
// bad checksum. The snapshot groups themselves are intact and are found by scanning.
TEST(SnapshotErrors, TornSnapshotListIsRecoveredByScanning) {
  test::TempDir dir;
  const std::string path = dir.file("torn.h5");
  const std::size_t n = 100;
  write_run(path, 4, n);
  haddr_t header = 0;
  {
    h5::H5Session s;
    h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    h5::Handle g(H5Gopen2(f, "snapshots", H5P_DEFAULT));
    H5O_info_t info;
    ASSERT_GE(H5Oget_info2(g, &info, H5O_INFO_BASIC), 0);
    header = info.addr;
  }
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(header + 40));
    for (int b = 0; b < 16; ++b) f.put('\x5a');
  }
  SnapshotReader r(path);
  EXPECT_TRUE(r.salvaged());
  EXPECT_NE(r.salvage_note().find("recovered by scanning"), std::string::npos) << r.salvage_note();
  ASSERT_EQ(r.count(), 4u) << r.salvage_note();
  EXPECT_EQ(r.scene_json(), (Json{{"name", "damaged"}}));
  for (std::size_t i = 0; i < 4; ++i) expect_intact(r, i, n);
}

TEST(SnapshotErrors, RunKilledAtARandomMomentLeavesAReadableFile) {
  test::TempDir dir;
  const std::size_t n = 300;
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 6; ++trial) {
    const std::string path = dir.file("killed" + std::to_string(trial) + ".h5");
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      try {
        SnapshotWriter w(path, Json{{"name", "killed"}}, Json::object());
        for (int s = 0;; ++s) {
          w.write(test::sample_frame(n, 0.01 * s, s));
          if (s == 0 && ::write(fds[1], "1", 1) != 1) ::_exit(3);
        }
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(fds[1]);
    char c = 0;
    ASSERT_EQ(::read(fds[0], &c, 1), 1);  // the first snapshot is on disk
    ::close(fds[0]);
    std::this_thread::sleep_for(std::chrono::microseconds(rng() % 30000));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "writer child failed on its own, status " << status;
    SnapshotReader r(path);
    ASSERT_GE(r.count(), 1u);
    for (std::size_t i = 0; i < r.count(); ++i) expect_intact(r, i, n);
  }
}

// A reader holding the file's shared lock (what h5dump / h5py / ParaView take while they read; here a
// child process with flock(LOCK_SH), as HDF5's own read-only open does) must not stop the run: the
// next snapshot waits for the lock and is written once the reader lets go (it used to fail with
// "unable to lock file, errno = 11" and end the run). The child holds the lock for 0.5 s.
TEST(SnapshotErrors, AReaderHoldingTheFileLockDelaysButDoesNotFailTheNextSnapshot) {
  test::TempDir dir;
  const std::string path = dir.file("locked.h5");
  const std::size_t n = 50;
  SnapshotWriter w(path, Json{{"name", "locked"}}, Json::object());
  w.write(test::sample_frame(n, 0.0, 0));
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(fds[0]);
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0 || ::flock(fd, LOCK_SH) != 0) ::_exit(2);
    if (::write(fds[1], "1", 1) != 1) ::_exit(3);
    ::usleep(500000);
    ::_exit(0);  // releases the lock
  }
  ::close(fds[1]);
  char c = 0;
  ASSERT_EQ(::read(fds[0], &c, 1), 1);  // the reader holds the lock now
  ::close(fds[0]);
  EXPECT_NO_THROW(w.write(test::sample_frame(n, 0.01, 1)));
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "reader child status " << status;
  SnapshotReader r(path);
  ASSERT_EQ(r.count(), 2u);
  for (std::size_t i = 0; i < r.count(); ++i) expect_intact(r, i, n);
}

}  // namespace
}  // namespace bedlab
