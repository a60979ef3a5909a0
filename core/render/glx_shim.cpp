// GLX entry points for an OSMesa context: why this file exists.
//
// Debian's VTK 9.1 is built for X only (no VTK_OPENGL_HAS_OSMESA, no EGL) and initializes GL through the
// system GLEW 2.2, whose glewInit() resolves every entry point with glXGetProcAddressARB and checks the
// GLX version with glXGetCurrentDisplay / glXQueryVersion / glXGetClientString. With no X server those
// calls fail (or return null) and VTK gives up ("GLEW could not be initialized"), even though the render
// window is a vtkGenericOpenGLRenderWindow over a perfectly good OSMesa context (see gl_context.cpp).
//
// So the executable defines those GLX symbols itself. Every binary that renders is linked with
// --export-dynamic (ps_render's INTERFACE link option, i.e. CMake ENABLE_EXPORTS), so the dynamic linker
// binds GLEW's (and VTK's) references to these definitions instead of libGLX's: gl* names are forwarded to
// OSMesaGetProcAddress, the GLX queries report a GLX 1.4 client with no extensions, and glX* names asked
// through GetProcAddress resolve to these same functions (GLEW loads glXGetCurrentDisplay that way).
// Measured with Mesa 22.3 (llvmpipe) and no DISPLAY: GLEW initializes and VTK renders; without the shim
// the window fails in glewInit. libOSMesa also precedes libOpenGL in the link line (ps_render links it
// first), so VTK's direct GL 1.1 calls (glClear, glViewport, ...) reach OSMesa rather than glvnd.
#include <GL/osmesa.h>

#include <cstring>

#include "core/render/gl_context.h"

#define PS_GLX_EXPORT extern "C" __attribute__((visibility("default")))

namespace {
int dummy_display;  // any non-null pointer: GLEW only checks that a "display" exists
using Proc = void (*)();
}  // namespace

PS_GLX_EXPORT void* glXGetCurrentDisplay() { return &dummy_display; }

PS_GLX_EXPORT int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

PS_GLX_EXPORT const char* glXGetClientString(void*, int) { return ""; }
PS_GLX_EXPORT const char* glXQueryExtensionsString(void*, int) { return ""; }

PS_GLX_EXPORT Proc glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (!n) return nullptr;
  if (!std::strcmp(n, "glXGetCurrentDisplay")) return reinterpret_cast<Proc>(&glXGetCurrentDisplay);
  if (!std::strcmp(n, "glXQueryVersion")) return reinterpret_cast<Proc>(&glXQueryVersion);
  if (!std::strcmp(n, "glXGetClientString")) return reinterpret_cast<Proc>(&glXGetClientString);
  if (!std::strcmp(n, "glXQueryExtensionsString")) return reinterpret_cast<Proc>(&glXQueryExtensionsString);
  if (!std::strncmp(n, "glX", 3)) return nullptr;  // no other GLX: GLEW marks those extensions missing
  return reinterpret_cast<Proc>(OSMesaGetProcAddress(n));
}

PS_GLX_EXPORT Proc glXGetProcAddress(const unsigned char* name) { return glXGetProcAddressARB(name); }

namespace ps::render::detail {
// Referenced by gl_context.cpp so that a static link always pulls this object file in.
bool glx_shim_linked() { return true; }
}  // namespace ps::render::detail
