#include "views/style.h"

#include <vtkLookupTable.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

namespace bedlab::views {
namespace {
using Rgb = std::array<double, 3>;
// Control points: Moreland's cool-warm and matplotlib's viridis, evenly spaced in [0, 1].
const std::vector<Rgb> kCoolWarm = {{0.230, 0.299, 0.754}, {0.552, 0.690, 0.996}, {0.866, 0.866, 0.866},
                                    {0.958, 0.604, 0.482}, {0.706, 0.016, 0.150}};
const std::vector<Rgb> kViridis = {{0.267, 0.005, 0.329}, {0.229, 0.322, 0.546}, {0.128, 0.567, 0.551},
                                   {0.369, 0.789, 0.383}, {0.993, 0.906, 0.144}};
const std::vector<Rgb> kStripes = {{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}};

Rgb sample(const std::vector<Rgb>& pts, double t) {
  t = std::clamp(t, 0.0, 1.0) * double(pts.size() - 1);
  const std::size_t i = std::min<std::size_t>(std::size_t(t), pts.size() - 2);
  const double a = t - double(i);
  return {pts[i][0] + a * (pts[i + 1][0] - pts[i][0]), pts[i][1] + a * (pts[i + 1][1] - pts[i][1]),
          pts[i][2] + a * (pts[i + 1][2] - pts[i][2])};
}
}  // namespace

void fill_lut(vtkLookupTable* lut, ColourMap map, double lo, double hi, int bands) {
  if (map == ColourMap::Stripes) {
    const int n = std::max(1, bands);
    lut->SetNumberOfTableValues(n);
    for (int i = 0; i < n; ++i) {
      const Rgb& c = kStripes[std::size_t(i) % kStripes.size()];
      lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
    lut->SetTableRange(-0.5, n - 0.5);
    return;
  }
  const auto& pts = map == ColourMap::CoolWarm ? kCoolWarm : kViridis;
  constexpr int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const Rgb c = sample(pts, i / double(n - 1));
    lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
  }
  lut->SetTableRange(lo, hi);
}

const std::string& project_font_file() {
  static const std::string path = BEDLAB_FONT_FILE;
  return path;
}

void use_project_font(vtkTextProperty* p, int size, bool bold) {
  static const bool have = std::filesystem::exists(project_font_file());
  if (have) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(project_font_file().c_str());
  }
  p->SetFontSize(size);
  p->SetBold(bold);
  p->SetItalic(false);
  p->SetShadow(false);
  p->SetColor(0.1, 0.1, 0.1);
}

double text_scale_for(int viewport_px) { return std::clamp(viewport_px / 500.0, 0.6, 1.5); }

void style_scalar_bar(vtkScalarBarActor* bar, const std::string& title, double x, double y, double scale) {
  std::string t = title;
  if (auto k = t.find(" ("); k != std::string::npos) t[k] = '\n';
  bar->SetTitle(t.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetOrientationToVertical();
  bar->SetPosition(x, y);
  bar->SetWidth(0.10);
  bar->SetHeight(0.55);
  bar->SetBarRatio(0.3);
  bar->SetLabelFormat("%-#6.3g");
  bar->UnconstrainedFontSizeOn();
  use_project_font(bar->GetTitleTextProperty(), int(std::lround(14 * scale)), true);
  use_project_font(bar->GetLabelTextProperty(), int(std::lround(13 * scale)));
  bar->GetTitleTextProperty()->SetJustificationToCentered();
}

}  // namespace bedlab::views
