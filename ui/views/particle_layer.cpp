#include "views/particle_layer.h"

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include "views/frame_quantities.h"
#include "views/style.h"

namespace bedlab::views {

const char* sphere_splat_shader() {
  // offsetVCVSOutput is the offset from the splat centre in units of the splat radius.
  // Lambert shading of the sphere normal n = (x, y, sqrt(1 - x^2 - y^2)), light from the viewer
  // slightly up-left, plus a small ambient term and a dark rim so touching spheres separate.
  return "//VTK::Color::Impl\n"
         "float r2 = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
         "if (r2 > 1.0) { discard; }\n"
         "vec3 n = vec3(offsetVCVSOutput.xy, sqrt(1.0 - r2));\n"
         "float lambert = max(dot(n, normalize(vec3(-0.35, 0.45, 0.82))), 0.0);\n"
         "float shade = 0.25 + 0.75 * lambert;\n"
         "ambientColor *= shade;\n"
         "diffuseColor *= shade;\n";
}

const char* disc_splat_shader() {
  // Flat disc; the outer ~1.5 px (fwidth: the radius change per pixel) darker, so touching
  // discs stay apart.
  return "//VTK::Color::Impl\n"
         "float r = length(offsetVCVSOutput.xy);\n"
         "if (r > 1.0) { discard; }\n"
         "if (r > 1.0 - 1.5 * fwidth(r)) { ambientColor *= 0.3; diffuseColor *= 0.3; }\n";
}

const char* ring_splat_shader() {
  // Only the circle itself, about 1.5 px wide whatever the disc's size on screen.
  return "//VTK::Color::Impl\n"
         "float r = length(offsetVCVSOutput.xy);\n"
         "if (r > 1.0 || r < 1.0 - 1.5 * fwidth(r)) { discard; }\n";
}

void ParticleLayer::set_splat(Splat s) {
  if (s == splat_) return;
  splat_ = s;
  mapper_->SetSplatShaderCode(s == Splat::Sphere ? sphere_splat_shader()
                              : s == Splat::Disc ? disc_splat_shader()
                                                 : ring_splat_shader());
  mapper_->Modified();
}

ParticleLayer::ParticleLayer() {
  points_->SetDataTypeToFloat();
  radius_->SetName("radius");
  value_->SetName("value");
  poly_->SetPoints(points_);
  poly_->GetPointData()->AddArray(radius_);
  poly_->GetPointData()->AddArray(value_);
  mapper_->SetInputData(poly_);
  mapper_->SetScaleArray("radius");
  mapper_->SetScaleFactor(1.0);
  mapper_->SetSplatShaderCode(sphere_splat_shader());
  mapper_->SetTriangleScale(1.0f);  // the shader draws a disc of radius 1 * scale
  mapper_->EmissiveOff();
  mapper_->SetScalarModeToUsePointFieldData();
  mapper_->SelectColorArray("value");
  mapper_->SetLookupTable(lut_);
  mapper_->UseLookupTableScalarRangeOn();
  mapper_->ScalarVisibilityOn();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->SetAmbient(0.25);
  actor_->GetProperty()->SetDiffuse(0.85);
  bar_->SetLookupTable(lut_);
}

ParticleLayer::~ParticleLayer() = default;

void ParticleLayer::add_to(vtkRenderer* r, bool with_scalar_bar) {
  r->AddActor(actor_);
  if (with_scalar_bar) r->AddActor2D(bar_);
}

void ParticleLayer::set_solid_colour(double r, double g, double b) {
  mapper_->SetScalarVisibility(r < 0);
  if (r >= 0) actor_->GetProperty()->SetColor(r, g, b);
}

void ParticleLayer::update(const Frame& f, const std::vector<std::size_t>& which, const ViewOptions& o,
                           double text_scale, const std::vector<float>* radii) {
  const auto values = particle_values(f, o.colour_by, o.id_stripes);
  const vtkIdType n = vtkIdType(which.size());
  points_->SetNumberOfPoints(n);
  radius_->SetNumberOfTuples(n);
  value_->SetNumberOfTuples(n);
  float* p = static_cast<float*>(points_->GetVoidPointer(0));
  float* r = radius_->GetPointer(0);
  float* v = value_->GetPointer(0);
  std::vector<float> drawn_values(which.size());
  for (std::size_t k = 0; k < which.size(); ++k) {
    const std::size_t i = which[k];
    p[3 * k] = f.pos[3 * i];
    p[3 * k + 1] = f.pos[3 * i + 1];
    p[3 * k + 2] = f.pos[3 * i + 2];
    r[k] = radii ? (*radii)[k] : 0.5f * f.diameter[i];
    v[k] = drawn_values[k] = values[i];
  }
  points_->Modified();
  radius_->Modified();
  value_->Modified();
  poly_->Modified();
  drawn_ = which.size();

  if (o.colour_by == ColourBy::IdStripes) {
    fill_lut(lut_, ColourMap::Stripes, 0, 0, o.id_stripes);
  } else {
    const ColourRange cr = o.particle_range ? *o.particle_range : data_range(drawn_values, is_signed(o.colour_by));
    fill_lut(lut_, is_signed(o.colour_by) ? ColourMap::CoolWarm : ColourMap::Viridis, cr.lo, cr.hi);
  }
  lut_->Modified();
  if (label(o.colour_by) != bar_title_ || text_scale != bar_scale_) {  // restyle on change only
    bar_title_ = label(o.colour_by);
    bar_scale_ = text_scale;
    style_scalar_bar(bar_, bar_title_, 0.82, 0.2, text_scale);
  }
  const bool stripes = o.colour_by == ColourBy::IdStripes;
  bar_->SetUseCustomLabels(stripes);
  if (stripes) {  // one label per band, at the band's centre
    stripe_labels_->SetNumberOfTuples(o.id_stripes);
    for (int k = 0; k < o.id_stripes; ++k) stripe_labels_->SetValue(k, k);
    bar_->SetCustomLabels(stripe_labels_);
    bar_->SetLabelFormat("%.0f");
  }
}

}  // namespace bedlab::views
