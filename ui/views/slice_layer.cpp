#include "views/slice_layer.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include <algorithm>

#include "views/frame_quantities.h"
#include "views/style.h"

namespace bedlab::views {

SliceLayer::SliceLayer() {
  values_->SetName("gas");
  mapper_->SetInputData(poly_);
  mapper_->SetScalarModeToUseCellData();
  mapper_->SetLookupTable(lut_);
  mapper_->UseLookupTableScalarRangeOn();
  mapper_->ScalarVisibilityOn();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->LightingOff();  // the colour bar's colours, unshaded
  actor_->VisibilityOff();
  bar_->SetLookupTable(lut_);
  bar_->VisibilityOff();
}

SliceLayer::~SliceLayer() = default;

void SliceLayer::add_to(vtkRenderer* r, bool with_scalar_bar) {
  r->AddActor(actor_);
  if (with_scalar_bar) r->AddActor2D(bar_);
}

void SliceLayer::update(const GasSlice* s, const ViewOptions& o, double depth_offset_m, double text_scale) {
  std::vector<float> v;
  if (s) v = slice_values(*s, o.slice_field);
  visible_ = !v.empty();
  actor_->SetVisibility(visible_);
  bar_->SetVisibility(visible_);
  if (!visible_) return;

  // nu x nv quads from the first cell's lower faces to the last cell's upper faces; quad
  // (iu, iv) is cell iv * nu + iu (vtkPlaneSource numbers cells along Point1 first).
  double o0[3] = {0, 0, 0}, p1[3], p2[3];
  o0[s->u_axis] = s->origin_u;
  o0[s->v_axis] = s->origin_v;
  o0[s->normal_axis] = s->position_m - depth_offset_m;
  std::copy(o0, o0 + 3, p1);
  std::copy(o0, o0 + 3, p2);
  p1[s->u_axis] += s->nu * s->du;
  p2[s->v_axis] += s->nv * s->dv;
  plane_->SetOrigin(o0);
  plane_->SetPoint1(p1);
  plane_->SetPoint2(p2);
  plane_->SetResolution(s->nu, s->nv);
  plane_->Update();
  poly_->ShallowCopy(plane_->GetOutput());
  poly_->GetPointData()->Initialize();  // plane normals/texture coordinates are not needed
  values_->SetNumberOfTuples(vtkIdType(v.size()));
  std::copy(v.begin(), v.end(), values_->GetPointer(0));
  values_->Modified();
  poly_->GetCellData()->SetScalars(values_);
  poly_->Modified();

  const ColourRange cr = o.slice_range ? *o.slice_range : data_range(v, is_signed(o.slice_field));
  fill_lut(lut_, is_signed(o.slice_field) ? ColourMap::CoolWarm : ColourMap::Viridis, cr.lo, cr.hi);
  lut_->Modified();
  if (label(o.slice_field) != bar_title_ || text_scale != bar_scale_) {
    bar_title_ = label(o.slice_field);
    bar_scale_ = text_scale;
    style_scalar_bar(bar_, bar_title_, 0.82, 0.2, text_scale);
  }
}

}  // namespace bedlab::views
