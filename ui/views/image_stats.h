// Pixel statistics of an RGB(A) image, for "the picture is not blank" checks and the visual
// regression tolerance (tests, the GUI's --self-test). Plain C++.
#pragma once
#include <array>
#include <cstddef>

namespace bedlab::views {

struct ImageStats {
  std::array<double, 3> mean{}, stddev{};  // per channel, 0..255
  std::size_t distinct_colours = 0;        // distinct RGB triples quantised to 5 bits per channel
  double max_stddev() const;
};

// `channels` 3 or 4 (alpha ignored); rows `stride` bytes apart.
ImageStats image_stats(const unsigned char* px, int width, int height, int channels, std::size_t stride);

// Root-mean-square difference per channel between two images of equal size (0..255).
std::array<double, 3> rms_difference(const unsigned char* a, const unsigned char* b, int width, int height,
                                     int channels, std::size_t stride_a, std::size_t stride_b);

// "Not blank": some structure (stddev above 8 in a channel) and at least 64 distinct colours.
bool looks_rendered(const ImageStats& s);

}  // namespace bedlab::views
