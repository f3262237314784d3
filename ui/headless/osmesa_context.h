// An off-screen OpenGL 3.2 core context from OSMesa drawing into a host buffer.
// No GL headers here: <GL/osmesa.h> stays inside osmesa_context.cpp (it cannot share a
// translation unit with VTK's vtk_glew.h).
#pragma once
#include <vector>

namespace bedlab::headless {

class OsMesaContext {
 public:
  OsMesaContext(int width, int height);  // throws std::runtime_error if OSMesa refuses
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;
  void make_current();
  bool is_current() const;
  void resize(int width, int height);
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  void* ctx_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
  int w_ = 0, h_ = 0;
};

}  // namespace bedlab::headless
