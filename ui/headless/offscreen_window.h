// A vtkGenericOpenGLRenderWindow bound to an OSMesa context, with the observers VTK needs to
// make the context current; reads pixels back as RGB or writes a PNG.
#pragma once
#include <string>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "headless/osmesa_context.h"

class vtkGenericOpenGLRenderWindow;
class vtkObject;

namespace bedlab::headless {

class OffscreenWindow {
 public:
  OffscreenWindow(int width, int height);
  ~OffscreenWindow();
  vtkGenericOpenGLRenderWindow* window() { return win_; }
  void resize(int width, int height);
  int width() const { return ctx_.width(); }
  int height() const { return ctx_.height(); }
  void render();
  std::vector<unsigned char> read_rgb();  // top row first; call after render()
  void write_png(const std::string& path);

 private:
  void on_make_current(vtkObject*, unsigned long, void*);
  void on_query(vtkObject*, unsigned long event, void* data);
  OsMesaContext ctx_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> win_;
};

}  // namespace bedlab::headless
