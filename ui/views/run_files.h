// One colour range over all of a saved run's snapshots, so a movie or a comparison keeps one
// colour bar instead of rescaling every frame (the run's paths: io/run_paths.h). No VTK.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "io/run_paths.h"  // run_snapshots_file, run_directory
#include "model/frame.h"
#include "views/view_options.h"

namespace bedlab::views {

// Collects the colour ranges of several frames: each frame's range is its 1st..99th percentile
// (|value| up to the 99th for signed quantities, symmetric about 0), and the run's range is the
// 80th percentile of those over the frames. A lone fast particle or a few violent frames (a
// pour) then do not wash out the colours of the rest; values beyond it take the end colours.
class RangeAccumulator {
 public:
  void add(const Frame& f, const ViewOptions& o);
  // Sets o.particle_range / o.slice_range when they are unset and a range was seen.
  void apply_to(ViewOptions& o) const;

 private:
  std::vector<double> p_lo_, p_hi_, s_lo_, s_hi_;
};

}  // namespace bedlab::views
