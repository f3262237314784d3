// An x-y line/point chart (vtkChartXY in a vtkContextActor) for pressure drop vs time or vs U,
// and Ergun-curve comparisons. Lives in a vtkRenderer the host provides.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <vtkNew.h>

class vtkChartXY;
class vtkContextActor;
class vtkRenderer;

namespace bedlab::views {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::array<unsigned char, 3> rgb{31, 119, 180};
  bool points = false;  // markers instead of a line (measurements against a curve)
};

struct ChartLabels {
  std::string title, x, y;
  bool legend_top_left = false;  // e.g. dP(U) rising from the origin: the top-right corner holds data
  bool legend = true;            // false: no legend (the title names the series)
};

class ChartScene {
 public:
  ChartScene();
  ~ChartScene();
  vtkRenderer* renderer() { return renderer_; }
  // Replace all plots. Series with no point (a line: fewer than 2) are skipped; axes rescale to
  // the data.
  void set(const std::vector<Series>& series, const ChartLabels& labels);
  int plot_count() const;

 private:
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkContextActor> actor_;
  vtkNew<vtkChartXY> chart_;
};

// Keeps a growing live series cheap to draw: past `max_points`, every other point of its older
// half is dropped (the recent half keeps its resolution).
void thin_series(Series& s, std::size_t max_points = 4000);

// A palette of distinct series colours (matplotlib tab10).
std::array<unsigned char, 3> series_colour(int i);

}  // namespace bedlab::views
