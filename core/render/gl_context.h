#pragma once
// The process's one off-screen GL context: an OSMesa core-profile context handed to a
// vtkGenericOpenGLRenderWindow. It is created on the
// first image a script asks for, counted as stage "gl_context" (so a test can assert that a scene that
// writes no image never created one), reused for every later image, and resized per call.
#include <initializer_list>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkRenderer;

namespace ps::render {

// Largest image side accepted (OSMesa's limit is larger; this bounds memory: 8192² RGBA = 256 MB).
constexpr int kMaxImageSide = 8192;

class GlContext {
 public:
  // The context, created (and counted) on the first call. Throws ps::Error if OSMesa cannot make one.
  static GlContext& get();
  // Whether the context has been created in this process (never creates it).
  static bool exists();

  // Renders the renderers into a width × height image and returns it as RGB. The renderers are attached for this call only.
  vtkSmartPointer<vtkImageData> render(int width, int height, std::initializer_list<vtkRenderer*> renderers);

  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  ~GlContext();

 private:
  GlContext();
  void resize(int width, int height);

  struct Impl;
  Impl* impl_;
};

namespace detail {
bool glx_shim_linked();
}

}  // namespace ps::render
