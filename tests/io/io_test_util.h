// Shared helpers for the io tests: a fresh temp directory per test and sample states whose
// values are not representable in float (so a float round trip anywhere would show).
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "model/particles.h"
#include "model/frame.h"

namespace bedlab::test {

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("bedlab-io-") + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                       "-" + (info ? info->name() : "x");
    dir_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  const std::filesystem::path& path() const { return dir_; }
 private:
  std::filesystem::path dir_;
};

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// n particles with irrational-looking double values; `tag` shifts every value (per step).
inline Particles sample_particles(std::size_t n, double tag = 0) {
  Particles p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) + tag;
    p.pos[i] = {0.1 * x + 1.0 / 3.0, std::sqrt(2.0) * 1e-3 * x, std::exp(-x) + tag};
    p.vel[i] = {-0.7 * x / 3.0, 1e-9 * x, tag - x};
    p.omega[i] = {std::sin(x), std::cos(x), std::tan(0.1 * x)};
    p.force[i] = {1e-5 * x, -2e-5 * x, 3e-5 * x / 7.0};
    p.torque[i] = {1e-9 / (x + 1), 0, -1e-9 * x};
    p.set_sphere(i, 0.9e-3 * (0.95 + 0.1 * (static_cast<double>(i % 7) / 7.0)), 2500.0);
    p.id[i] = static_cast<std::int64_t>(1000 + i);
  }
  return p;
}

inline Frame sample_frame(std::size_t n, double time_s, std::int64_t step) {
  Frame f;
  f.time_s = time_s;
  f.step = step;
  f.inlet_velocity_m_per_s = 0.35 + time_s;
  f.method = "cfd-dem";
  f.box = {0.02, 0.08, 0.002};
  for (std::size_t i = 0; i < n; ++i) {
    const float x = static_cast<float>(i) + static_cast<float>(time_s);
    for (float v : {0.001f * x, 0.002f * x + 0.1f, 0.3f / (x + 1)}) f.pos.push_back(v);
    for (float v : {-x, x / 3.0f, 1e-7f * x}) f.vel.push_back(v);
    for (float v : {x * 10.0f, -x, 0.5f}) f.omega.push_back(v);
    f.diameter.push_back(0.9e-3f * (1.0f + 0.01f * static_cast<float>(i % 5)));
    f.id.push_back(static_cast<std::int64_t>(i) * 3 + 7);
  }
  f.diagnostics["bed_height_m"] = 0.0261 + time_s;
  f.diagnostics["pressure_drop_Pa"] = 412.5;
  return f;
}

inline std::shared_ptr<GasField3D> sample_field(int nx, int ny, int nz) {
  auto g = std::make_shared<GasField3D>();
  g->nx = nx;
  g->ny = ny;
  g->nz = nz;
  g->origin = {0.0, -0.001, 0.5e-3};
  g->spacing = {1.0e-3, 2.0e-3, 1.0 / 3.0 * 1e-3};
  auto& p = g->values["pressure_Pa"];
  auto& e = g->values["void_fraction"];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        p.push_back(static_cast<float>(1000 * k + 100 * j + i) + 0.25f);  // encodes (i, j, k)
        e.push_back(0.4f + 0.001f * static_cast<float>(i + j + k));
      }
  return g;
}

}  // namespace bedlab::test
