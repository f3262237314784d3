// Particles as sphere splats (vtkPointGaussianMapper + a sphere splat shader, radius array =
// true radius), coloured by a chosen quantity, with a scalar bar.
#pragma once
#include <string>

#include <vtkNew.h>

#include "model/frame.h"
#include "views/view_options.h"

class vtkActor;
class vtkDoubleArray;
class vtkFloatArray;
class vtkLookupTable;
class vtkPointGaussianMapper;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;

namespace bedlab::views {

class ParticleLayer {
 public:
  // Sphere: a shaded sphere; Disc: a flat disc with a dark rim; Ring: a ~1.5 px outline only.
  enum class Splat { Sphere, Disc, Ring };
  ParticleLayer();
  ~ParticleLayer();
  void add_to(vtkRenderer* r, bool with_scalar_bar);
  // Draw the particles of `f` listed in `which` (see visible_particles).
  // `radii` (one per entry of `which`, m) replaces the particles' own radii when given.
  void update(const Frame& f, const std::vector<std::size_t>& which, const ViewOptions& o, double text_scale = 1,
              const std::vector<float>* radii = nullptr);
  void set_splat(Splat s);
  // Draw every splat in one colour (rgb in 0..1) instead of by value; negative r: by value.
  void set_solid_colour(double r, double g, double b);
  vtkScalarBarActor* scalar_bar() { return bar_; }
  vtkActor* actor() { return actor_; }
  std::size_t drawn() const { return drawn_; }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkFloatArray> radius_;
  vtkNew<vtkFloatArray> value_;
  vtkNew<vtkPolyData> poly_;
  vtkNew<vtkPointGaussianMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkNew<vtkLookupTable> lut_;
  vtkNew<vtkScalarBarActor> bar_;
  vtkNew<vtkDoubleArray> stripe_labels_;
  std::size_t drawn_ = 0;
  Splat splat_ = Splat::Sphere;
  std::string bar_title_;
  double bar_scale_ = 0;
};

// The fragment code for a shaded sphere inside each splat (discards outside radius 1).
const char* sphere_splat_shader();
const char* disc_splat_shader();
const char* ring_splat_shader();

}  // namespace bedlab::views
