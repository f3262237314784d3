#include "views/view_options.h"

#include "common/errors.h"

namespace bedlab::views {
namespace {
template <class E>
E parse_enum(const std::string& s, const std::vector<E>& all, const std::string& field) {
  std::string allowed;
  for (E e : all) {
    if (to_string(e) == s) return e;
    allowed += (allowed.empty() ? "" : ", ") + to_string(e);
  }
  throw InputError(field, "unknown value '" + s + "'; allowed: " + allowed);
}
}  // namespace

std::string to_string(ColourBy c) {
  switch (c) {
    case ColourBy::VerticalVelocity: return "vy";
    case ColourBy::Speed: return "speed";
    case ColourBy::Size: return "size";
    case ColourBy::IdStripes: return "id";
  }
  return "?";
}
std::string to_string(SliceField f) {
  switch (f) {
    case SliceField::VerticalGasVelocity: return "gas-vy";
    case SliceField::GasSpeed: return "gas-speed";
    case SliceField::Pressure: return "pressure";
    case SliceField::VoidFraction: return "void-fraction";
  }
  return "?";
}
std::string to_string(CameraPreset c) {
  switch (c) {
    case CameraPreset::Front: return "front";
    case CameraPreset::Side: return "side";
    case CameraPreset::Iso: return "iso";
  }
  return "?";
}
std::string to_string(Layout l) {
  switch (l) {
    case Layout::Particles: return "particles";
    case Layout::Slice: return "slice";
    case Layout::SideBySide: return "both";
  }
  return "?";
}

std::string to_string(CutStyle c) { return c == CutStyle::Disc ? "disc" : "outline"; }

std::vector<ColourBy> all_colour_by() {
  return {ColourBy::VerticalVelocity, ColourBy::Speed, ColourBy::Size, ColourBy::IdStripes};
}
std::vector<SliceField> all_slice_fields() {
  return {SliceField::VerticalGasVelocity, SliceField::GasSpeed, SliceField::Pressure,
          SliceField::VoidFraction};
}
std::vector<CameraPreset> all_cameras() {
  return {CameraPreset::Front, CameraPreset::Side, CameraPreset::Iso};
}

ColourBy parse_colour_by(const std::string& s, const std::string& field) {
  return parse_enum(s, all_colour_by(), field);
}
SliceField parse_slice_field(const std::string& s, const std::string& field) {
  return parse_enum(s, all_slice_fields(), field);
}
CameraPreset parse_camera(const std::string& s, const std::string& field) {
  return parse_enum(s, all_cameras(), field);
}
Layout parse_layout(const std::string& s, const std::string& field) {
  return parse_enum(s, std::vector<Layout>{Layout::Particles, Layout::Slice, Layout::SideBySide}, field);
}

CutStyle parse_cut_style(const std::string& s, const std::string& field) {
  return parse_enum(s, std::vector<CutStyle>{CutStyle::Outline, CutStyle::Disc}, field);
}

std::string label(ColourBy c) {
  switch (c) {
    case ColourBy::VerticalVelocity: return "particle v_y (m/s)";
    case ColourBy::Speed: return "particle speed (m/s)";
    case ColourBy::Size: return "diameter (mm)";
    case ColourBy::IdStripes: return "id band";
  }
  return "?";
}
std::string label(SliceField f) {
  switch (f) {
    case SliceField::VerticalGasVelocity: return "gas u_y (m/s)";
    case SliceField::GasSpeed: return "gas speed (m/s)";
    case SliceField::Pressure: return "pressure (Pa)";
    case SliceField::VoidFraction: return "void fraction";
  }
  return "?";
}

}  // namespace bedlab::views
