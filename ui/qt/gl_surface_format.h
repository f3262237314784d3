// The default OpenGL surface format VTK needs in a Qt 6 window: a 3.2 core context with depth and
// stencil, no multisampling (docs/rendering-on-debian.md). Call before constructing QApplication;
// the GUI and its Xvfb tests share it.
#pragma once
#include <QSurfaceFormat>

namespace bedlab::gui {

inline void set_vtk_default_surface_format() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(8);
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

}  // namespace bedlab::gui
