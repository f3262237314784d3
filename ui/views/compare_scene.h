// Two saved runs side by side (the seed's Figure 3 contrast: bubbles against convection):
// one clock over both, each bed drawn by its own BedScene with the same camera, colour ranges
// and gas-slice plane, the model and U written above each, and under each bed its convection
// index and bubble metric over time with a cursor at the clock's time. The host owns the
// render window (headless: bedlab-cli render --compare; GUI: bedlab --compare for saved runs,
// bedlab --compare-live for two scenes running live).
#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>

#include <vtkNew.h>

#include "model/frame.h"
#include "views/bed_scene.h"
#include "views/chart_scene.h"
#include "views/view_options.h"

class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;

namespace bedlab::views {

struct CompareSide {
  std::string title;  // e.g. "CFD-DEM   U = 0.300 m/s" (see compare_title)
  Series convection;  // convection index (mm/s) vs t (s)
  Series bubbles;     // bubble area fraction (% of the bed) vs t (s)
};

class CompareScene {
 public:
  CompareScene();
  ~CompareScene();
  void attach(vtkRenderWindow* win, Layout layout);
  void detach();
  // Draws frames a and b at clock time t_s (each the run's snapshot nearest t_s). `clock`, when
  // not empty, replaces the header's "t = ... s" (a live comparison writes both beds' times).
  void update(double t_s, const Frame& a, const Frame& b, const std::array<CompareSide, 2>& sides, const ViewOptions& o,
              const std::string& clock = {});
  BedScene& bed(int i) { return beds_[std::size_t(i)]; }
  const std::string& clock_text() const { return clock_; }
  const std::string& title(int i) const { return titles_[std::size_t(i)]; }

 private:
  std::array<BedScene, 2> beds_;
  std::array<ChartScene, 4> charts_;  // side 0: convection, bubbles; side 1: the same
  vtkNew<vtkRenderer> header_;
  vtkNew<vtkTextActor> clock_actor_, title_actor_[2];
  vtkRenderWindow* win_ = nullptr;
  std::string clock_;
  std::array<std::string, 2> titles_;
};

// Appends the convection index (mm/s) and the bubble area (% of the bed) of `diagnostics` (a
// frame's, or a live runner's history sample) at t_s to the side's series; absent or
// non-finite values are skipped.
void add_metrics(CompareSide& side, double t_s, const std::map<std::string, double>& diagnostics);

// "CFD-DEM   U = 0.300 m/s" from a frame's method and inlet velocity, plus `name` if not empty.
std::string compare_title(const Frame& f, const std::string& name);

}  // namespace bedlab::views
