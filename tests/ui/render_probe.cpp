// Dev tool: renders the synthetic frame headless to PNGs (all layouts and cameras) and a chart.
#include <cstdio>
#include <string>

#include "headless/headless_renderer.h"
#include "synthetic_frame.h"

using namespace bedlab;
int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const Frame f = synth::synthetic_frame();
  headless::HeadlessRenderer r(1280, 720);
  views::ViewOptions o;
  r.render_png(f, o, dir + "/probe_both_iso.png");
  o.camera = views::CameraPreset::Front;
  o.layout = views::Layout::Particles;
  r.render_png(f, o, dir + "/probe_front.png");
  o.clip_to_slab = true;
  o.colour_by = views::ColourBy::IdStripes;
  o.camera = views::CameraPreset::Side;
  r.render_png(f, o, dir + "/probe_side_stripes.png");
  views::Series s{"dp", {}, {}};
  for (int i = 0; i < 100; ++i) { s.x.push_back(i * 0.01); s.y.push_back(580 + 20 * std::sin(i * 0.3)); }
  headless::write_chart_png({s}, {"Pressure drop", "t (s)", "dp (Pa)"}, dir + "/probe_chart.png");
  std::printf("drawn %zu particles, slice %d\n%s\n", r.particles_drawn(), int(r.slice_drawn()), r.overlay_text().c_str());
}
