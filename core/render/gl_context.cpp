#include "core/render/gl_context.h"

#include <GL/osmesa.h>
#include <vtkAutoInit.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/stage.h"

// The OpenGL2 rendering classes (and FreeType text, and 2-D charts) are registered with VTK's object
// factories by these module initializers; without them vtkRenderer::New() yields an abstract renderer.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);

namespace ps::render {

namespace {
std::unique_ptr<GlContext>& instance() {
  static std::unique_ptr<GlContext> ctx;
  return ctx;
}
}  // namespace

struct GlContext::Impl {
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's default framebuffer (VTK blits its own FBO into it)
  int width = 0, height = 0;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
};

GlContext& GlContext::get() {
  auto& ctx = instance();
  if (!ctx) {
    log::ScopedTimer timer("gl_context", log::Level::verbose);
    ctx.reset(new GlContext());
    count_stage("gl_context");
  }
  return *ctx;
}

bool GlContext::exists() { return instance() != nullptr; }

GlContext::GlContext() : impl_(new Impl) {
  require(detail::glx_shim_linked(), "render: GLX shim missing");
  // Core profile 3.2: what VTK 9's OpenGL2 backend needs; OSMesa (llvmpipe) gives 4.5.
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
  impl_->osmesa = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->osmesa) {
    delete impl_;
    throw Error("render: could not create an OSMesa OpenGL 3.2 core context (is libOSMesa from Mesa >= 12 installed?)");
  }
  resize(64, 64);
  // VTK calls the GL 1.1 functions directly: they must resolve to libOSMesa, not to glvnd's libOpenGL
  // (which has no current context and returns null).
  if (!glGetString(GL_VERSION)) {
    OSMesaDestroyContext(impl_->osmesa);
    delete impl_;
    throw Error("render: GL calls do not reach OSMesa (link libOSMesa before libOpenGL/libGL)");
  }
  auto& w = impl_->window;
  w = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // The context is ours (OSMesa), already current: VTK must neither create nor swap nor destroy one.
  w->SetOwnContext(false);
  w->SetIsCurrent(true);
  w->SetReadyForRendering(true);
  w->SetMultiSamples(0);  // anti-aliasing is FXAA (render.cpp): multisampling is 3× slower on llvmpipe
  w->SetSize(64, 64);
}

GlContext::~GlContext() {
  if (impl_->window) {
    impl_->window->GetRenderers()->RemoveAllItems();
    impl_->window->Finalize();
    impl_->window = nullptr;
  }
  if (impl_->osmesa) OSMesaDestroyContext(impl_->osmesa);
  delete impl_;
}

void GlContext::resize(int width, int height) {
  require(width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide,
          "render: image size " + std::to_string(width) + "x" + std::to_string(height) + " out of range [1, " +
              std::to_string(kMaxImageSide) + "]");
  if (width == impl_->width && height == impl_->height) return;
  impl_->buffer.assign(std::size_t(width) * std::size_t(height) * 4, 0);
  if (!OSMesaMakeCurrent(impl_->osmesa, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw Error("render: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" + std::to_string(height) +
                " image");
  impl_->width = width;
  impl_->height = height;
}

vtkSmartPointer<vtkImageData> GlContext::render(int width, int height,
                                                std::initializer_list<vtkRenderer*> renderers) {
  resize(width, height);
  auto* w = impl_->window.Get();
  w->SetSize(width, height);
  // Detach the renderers however this ends, so that a failure never leaves them in the shared window.
  struct Detach {
    vtkGenericOpenGLRenderWindow* w;
    std::initializer_list<vtkRenderer*> rs;
    ~Detach() {
      for (auto* r : rs) w->RemoveRenderer(r);
    }
  } detach{w, renderers};
  for (auto* r : renderers) w->AddRenderer(r);
  w->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(w);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

}  // namespace ps::render
