// A gas slice (Frame::slice or one resampled from Frame::field) drawn on its plane in world
// coordinates as one flat quad per gas cell (cell colours, so the picture covers the plane
// out to the cell faces), coloured by a gas quantity, with its own scalar bar.
#pragma once
#include <string>

#include <vtkNew.h>

#include "model/frame.h"
#include "views/view_options.h"

class vtkActor;
class vtkFloatArray;
class vtkLookupTable;
class vtkPlaneSource;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkScalarBarActor;

namespace bedlab::views {

class SliceLayer {
 public:
  SliceLayer();
  ~SliceLayer();
  void add_to(vtkRenderer* r, bool with_scalar_bar);
  // Shows `s` (hides the layer when null or when the field is missing). The plane is drawn
  // `depth_offset_m` behind its position along the normal (the 2-D view puts it behind the
  // particles that the plane cuts).
  void update(const GasSlice* s, const ViewOptions& o, double depth_offset_m = 0, double text_scale = 1);
  bool visible() const { return visible_; }
  vtkScalarBarActor* scalar_bar() { return bar_; }

 private:
  vtkNew<vtkPlaneSource> plane_;
  vtkNew<vtkPolyData> poly_;
  vtkNew<vtkFloatArray> values_;
  vtkNew<vtkPolyDataMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkLookupTable> lut_;
  vtkNew<vtkScalarBarActor> bar_;
  bool visible_ = false;
  std::string bar_title_;
  double bar_scale_ = 0;
};

}  // namespace bedlab::views
