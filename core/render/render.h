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

// The up axis of an automatic surface view: the coordinate axis nearest the principal axis whose variance
// stands out most from the other two (the smallest for a plate or a torus, the largest for the y-up bunny or a
// tube), z when none does (ratio below 1.25, a sphere). Scans are usually aligned with their axes.
Vec3 camera_up(const Points& points);

// Checks options (size, file name, camera) and the scene (sizes of normals and arrays) before any GL work.
void validate(const Scene& scene, const ImageOptions& options, bool need_file);

}  // namespace ps::render
