#include "views/image_stats.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bedlab::views {

double ImageStats::max_stddev() const { return std::max({stddev[0], stddev[1], stddev[2]}); }

ImageStats image_stats(const unsigned char* px, int width, int height, int channels, std::size_t stride) {
  ImageStats s;
  std::array<double, 3> sum{}, sum2{};
  std::vector<bool> seen(1u << 15, false);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = px + std::size_t(y) * stride;
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = row + std::size_t(x) * channels;
      for (int c = 0; c < 3; ++c) {
        sum[c] += p[c];
        sum2[c] += double(p[c]) * p[c];
      }
      const unsigned key = (unsigned(p[0] >> 3) << 10) | (unsigned(p[1] >> 3) << 5) | unsigned(p[2] >> 3);
      if (!seen[key]) {
        seen[key] = true;
        ++s.distinct_colours;
      }
    }
  }
  const double n = std::max(1.0, double(width) * height);
  for (int c = 0; c < 3; ++c) {
    s.mean[c] = sum[c] / n;
    s.stddev[c] = std::sqrt(std::max(0.0, sum2[c] / n - s.mean[c] * s.mean[c]));
  }
  return s;
}

std::array<double, 3> rms_difference(const unsigned char* a, const unsigned char* b, int width, int height,
                                     int channels, std::size_t stride_a, std::size_t stride_b) {
  std::array<double, 3> sum{};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(a[y * stride_a + std::size_t(x) * channels + c]) -
                         double(b[y * stride_b + std::size_t(x) * channels + c]);
        sum[c] += d * d;
      }
  const double n = std::max(1.0, double(width) * height);
  return {std::sqrt(sum[0] / n), std::sqrt(sum[1] / n), std::sqrt(sum[2] / n)};
}

bool looks_rendered(const ImageStats& s) { return s.max_stddev() > 8.0 && s.distinct_colours >= 64; }

}  // namespace bedlab::views
