#include "png_output.h"

#include <cstdio>

#include "common/ergun.h"
#include "common/errors.h"
#ifdef BEDLAB_HAVE_HEADLESS
#include "headless/headless_renderer.h"
#endif

namespace bedlab::cli {

PngOptions parse_png_size(const std::optional<std::string>& s) {
  PngOptions o;
  if (!s) return o;
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(s->c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
    throw InputError("--png-size", "\"" + *s + "\" must be WIDTHxHEIGHT with each in [64, 8192], e.g. 1280x720");
  o.width = w;
  o.height = h;
  return o;
}

#ifdef BEDLAB_HAVE_HEADLESS
struct PngOutput::Impl {
  headless::HeadlessRenderer renderer;
  views::ViewOptions view;
  Impl(int w, int h) : renderer(w, h) { view.camera = views::CameraPreset::Front; }
};

PngOutput::PngOutput(std::filesystem::path dir, PngOptions o) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
  impl_ = std::make_unique<Impl>(o.width, o.height);
}
PngOutput::~PngOutput() = default;

void PngOutput::write(const Frame& f, long index) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06ld.png", index);
  ++count_;
  impl_->view.layout = f.slice ? views::Layout::SideBySide : views::Layout::Particles;
  impl_->renderer.render_png(f, impl_->view, (dir_ / name).string());
}

void PngOutput::write_charts(const RunRecorder& rec) {
  const auto& s = rec.samples();
  if (s.empty()) return;
  auto series_of = [&](const std::string& key, const std::string& label, int colour) {
    views::Series out;
    out.name = label;
    out.rgb = views::series_colour(colour);
    for (const auto& x : s)
      if (x.values.count(key)) {
        out.x.push_back(x.time_s);
        out.y.push_back(x.values.at(key));
      }
    return out;
  };
  auto parent = dir_.parent_path();
  auto bed = series_of("bed_height_m", "bed height", 0);
  for (auto& y : bed.y) y *= 1e3;
  headless::write_chart_png({bed}, {"Bed height", "t (s)", "bed height (mm)"}, (parent / "bed_height_vs_time.png").string());
  auto dp = series_of("pressure_drop_Pa", "pressure drop", 1);
  if (dp.x.empty()) return;
  headless::write_chart_png({dp}, {"Pressure drop across the bed", "t (s)", "dP (Pa)"},
                            (parent / "pressure_drop_vs_time.png").string());
  Json fig = rec.summary();
  if (!fig.contains("pressure_drop_table")) return;
  // Figure 1 of the seed: dP vs U, rising and falling, with Ergun at the initial and final void fraction.
  views::Series up{"rising", {}, {}, views::series_colour(0), true}, down{"falling", {}, {}, views::series_colour(3), true};
  double u_max = 0;
  for (const auto& row : fig["pressure_drop_table"]) {
    auto& dst = row["branch"] == "rising" ? up : down;
    dst.x.push_back(row["inlet_velocity_m_per_s"]);
    dst.y.push_back(row["pressure_drop_Pa"]);
    u_max = std::max(u_max, row["inlet_velocity_m_per_s"].get<double>());
  }
  const Scene& sc = rec.scene();
  std::vector<views::Series> all{up, down};
  int colour = 4;
  for (const Sample* x : {&s.front(), &s.back()}) {
    if (!x->values.count("bed_void_fraction")) continue;
    double eps = x->values.at("bed_void_fraction"), height = x->values.at("bed_height_m");
    char name[96];  // first sample: the initial bed; last: the re-packed bed after the sweep
    std::snprintf(name, sizeof name, "Ergun, %s eps = %.3f, H = %.1f mm", x == &s.front() ? "initial" : "re-packed", eps,
                  height * 1e3);
    views::Series e{name, {}, {}, views::series_colour(colour++), false};
    for (int k = 0; k <= 50; ++k) {
      double u = u_max * k / 50.0;
      double p = height * ergun_pressure_gradient_Pa_per_m(u, eps, sc.particles.diameter_m, sc.gas.viscosity_Pa_s,
                                                           sc.gas.density_kg_per_m3);
      if (p > 2.5 * rec.weight_per_area_Pa()) break;
      e.x.push_back(u);
      e.y.push_back(p);
    }
    all.push_back(e);
  }
  headless::write_chart_png(all, {"Pressure drop vs superficial velocity", "U (m/s)", "dP (Pa)"},
                            (parent / "pressure_drop_vs_velocity.png").string());
}
#else
struct PngOutput::Impl {};
PngOutput::PngOutput(std::filesystem::path dir, PngOptions) : dir_(std::move(dir)) {
  throw InputError("--png-every", "this build has no headless renderer (configure with -DBEDLAB_WITH_VIEWS=ON)");
}
PngOutput::~PngOutput() = default;
void PngOutput::write(const Frame&, long) {}
void PngOutput::write_charts(const RunRecorder&) {}
#endif

}  // namespace bedlab::cli
