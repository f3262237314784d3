#include "headless/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace bedlab::headless {

OsMesaContext::OsMesaContext(int width, int height) {
  const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,            24,
                         OSMESA_STENCIL_BITS,          8,
                         OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 2,
                         0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesaCreateContextAttribs failed (core profile 3.2)");
  resize(width, height);
}

OsMesaContext::~OsMesaContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

void OsMesaContext::resize(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::runtime_error("headless image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " outside 1..16384");
  w_ = width;
  h_ = height;
  buffer_.assign(std::size_t(w_) * std::size_t(h_) * 4, 0);
  make_current();
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

bool OsMesaContext::is_current() const { return OSMesaGetCurrentContext() == ctx_; }

}  // namespace bedlab::headless
