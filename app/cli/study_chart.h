// PNG charts of the accuracy and convergence studies (headless VTK): log or linear axes with real
// values at the ticks, one series per knob or option set, a text label at every point, highlighted
// points (the quality presets), the legend outside the plot area so it hides no data.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace bedlab::cli::study {

struct ChartSeries {
  std::string name;
  std::array<unsigned char, 3> rgb{31, 119, 180};
  int marker = 0;     // 0 circle, 1 square, 2 diamond, 3 cross, 4 plus
  bool line = true;   // join the points in the given order
  bool dashed = false;
  std::vector<double> x, y;
  std::vector<std::string> labels;  // one per point (may be empty)
};

struct ChartMark {  // a ringed point with its own label, e.g. a quality preset
  double x = 0, y = 0;
  std::string label;
};

struct ChartSpec {
  std::string title, x_title, y_title;
  bool log_x = true, log_y = true;
  std::vector<ChartSeries> series;
  std::vector<ChartMark> marks;
  std::string marks_name;  // legend entry of the marks, e.g. "quality preset"
  int width = 1200, height = 720;
};

// Colour and marker of the k-th series (12 colours x 5 markers).
std::array<unsigned char, 3> chart_colour(int k);
int chart_marker(int k);

// Writes the PNG; false in a build without the headless renderer (nothing written).
bool write_chart(const ChartSpec& spec, const std::filesystem::path& file);

}  // namespace bedlab::cli::study
