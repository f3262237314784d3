// Shared look of the views: colour maps, fonts, scalar bars. VTK only.
#pragma once
#include <string>

class vtkLookupTable;
class vtkScalarBarActor;
class vtkTextProperty;

namespace bedlab::views {

enum class ColourMap { CoolWarm, Viridis, Stripes };

// Fill `lut` (256 entries, or `bands` for Stripes) with the map over [lo, hi].
void fill_lut(vtkLookupTable* lut, ColourMap map, double lo, double hi, int bands = 8);
// DejaVuSans through VTK_FONT_FILE (the default font draws "[ ]" as "( )").
void use_project_font(vtkTextProperty* p, int size, bool bold = false);
// A vertical scalar bar docked at the right edge of the viewport with a title.
// `scale` multiplies the font sizes (1 at a ~500 px viewport). "name (unit)" titles break
// before the unit so they fit above a narrow bar.
void style_scalar_bar(vtkScalarBarActor* bar, const std::string& title, double x, double y, double scale = 1);
// Font scale for a viewport of this many pixels (its smaller side).
double text_scale_for(int viewport_px);
const std::string& project_font_file();

}  // namespace bedlab::views
