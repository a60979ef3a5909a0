#pragma once
// Off-screen images of a Scene (scene.h): surface and domain views, coloured by a field (field.h), with a
// scalar bar, a title and markers. The GL context is created by the first image (gl_context.h).
#include "core/render/image.h"
#include "core/render/scene.h"

namespace ps::render {

// Renders the scene and returns the image (options.file is not used). `info`, if given, says what was drawn.
Image render_image(const Scene& scene, const ImageOptions& options, RenderInfo* info = nullptr);

// Renders the scene and writes options.file (.png) atomically.
RenderInfo render_png(const Scene& scene, const ImageOptions& options);

// Checks options (size, file name, camera) and the scene (sizes of normals and arrays) before any GL work.
void validate(const Scene& scene, const ImageOptions& options, bool need_file);

}  // namespace ps::render
