// What the views show: one options struct shared by the headless renderer and the GUI.
// Plain data, no VTK. Vertical is the y axis (the scenes' gravity is (0, -g, 0)).
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace bedlab::views {

enum class ColourBy { VerticalVelocity, Speed, Size, IdStripes };
enum class SliceField { VerticalGasVelocity, GasSpeed, Pressure, VoidFraction };
enum class CameraPreset { Front, Side, Iso };
enum class Layout { Particles, Slice, SideBySide };
// How the gas-slice view draws the particles the plane cuts (as the seed's Figure 2): each
// as the circle where the plane meets its sphere, of radius sqrt(r^2 - h^2) at distance h.
enum class CutStyle { Outline, Disc };

struct ColourRange {
  double lo = 0, hi = 1;
};

struct ViewOptions {
  Layout layout = Layout::SideBySide;
  ColourBy colour_by = ColourBy::VerticalVelocity;
  std::optional<ColourRange> particle_range;  // nullopt: from the data (symmetric for velocities)
  bool clip_to_slab = false;                   // 3-D view: only particles in the mid third of z
  SliceField slice_field = SliceField::VerticalGasVelocity;
  std::optional<ColourRange> slice_range;
  CutStyle cut_style = CutStyle::Outline;
  // Plane position along the slice normal (m). nullopt: where the solver cut Frame::slice.
  // A different position is resampled from Frame::field when the frame carries it.
  std::optional<double> slice_position_m;
  bool slice_in_3d = false;     // also draw the gas plane inside the 3-D view
  CameraPreset camera = CameraPreset::Iso;
  bool overlays = true;         // time, U, method text and the colour bars
  int id_stripes = 8;           // number of id bands for ColourBy::IdStripes
};

// Names used on command lines and in the GUI pickers ("vy", "speed", "size", "id").
std::string to_string(ColourBy c);
std::string to_string(SliceField f);
std::string to_string(CameraPreset c);
std::string to_string(Layout l);
std::string to_string(CutStyle c);
// Parse a name as written by to_string; throws bedlab::InputError(field, allowed values).
ColourBy parse_colour_by(const std::string& s, const std::string& field = "colour_by");
SliceField parse_slice_field(const std::string& s, const std::string& field = "slice_field");
CameraPreset parse_camera(const std::string& s, const std::string& field = "camera");
Layout parse_layout(const std::string& s, const std::string& field = "layout");
CutStyle parse_cut_style(const std::string& s, const std::string& field = "cut");

std::vector<ColourBy> all_colour_by();
std::vector<SliceField> all_slice_fields();
std::vector<CameraPreset> all_cameras();

// Axis label with unit, e.g. "vertical velocity (m/s)".
std::string label(ColourBy c);
std::string label(SliceField f);

}  // namespace bedlab::views
