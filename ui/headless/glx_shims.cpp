// The few GLX entry points Debian's GLX-only GLEW calls inside VTK's glewInit(), answered
// for an OSMesa context (docs/rendering-on-debian.md, "GLEW without X"). Defined in the
// executable (and exported) they take precedence over libGLX's. Linked ONLY into headless
// binaries: in the Qt GUI they would hijack the real GLX. No GL/GLX/VTK headers here.
#include <GL/osmesa.h>

#include <cstring>

extern "C" {
using GlxProc = void (*)();

namespace {
char placeholder_display = 0;  // any non-null Display*: GLEW only checks for null
}

__attribute__((visibility("default"))) void* glXGetCurrentDisplay() { return &placeholder_display; }
__attribute__((visibility("default"))) int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}
__attribute__((visibility("default"))) const char* glXGetClientString(void*, int) { return ""; }
__attribute__((visibility("default"))) const char* glXQueryExtensionsString(void*, int) { return ""; }

// GLEW also looks the GLX 1.2+ functions up through this (glXGetCurrentDisplay among them):
// answer those with the shims above, everything else (gl*) from OSMesa.
__attribute__((visibility("default"))) GlxProc glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0) return reinterpret_cast<GlxProc>(&glXGetCurrentDisplay);
  if (std::strcmp(n, "glXQueryVersion") == 0) return reinterpret_cast<GlxProc>(&glXQueryVersion);
  if (std::strcmp(n, "glXGetClientString") == 0) return reinterpret_cast<GlxProc>(&glXGetClientString);
  if (std::strcmp(n, "glXQueryExtensionsString") == 0) return reinterpret_cast<GlxProc>(&glXQueryExtensionsString);
  if (std::strncmp(n, "glX", 3) == 0) return nullptr;  // no other GLX under OSMesa
  return reinterpret_cast<GlxProc>(OSMesaGetProcAddress(n));
}
__attribute__((visibility("default"))) GlxProc glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}
}

namespace bedlab::headless {
// Referenced by the renderer so the linker always pulls this object out of the archive.
int glx_shims_anchor() { return placeholder_display; }
}  // namespace bedlab::headless
