#pragma once
// Fields: how a scene's points are coloured. Resolving a name against the scene's arrays, the colour
// maps, and per-point RGB. No VTK here (the scalar bar's lookup table is built from the same maps).
#include <array>
#include <string>
#include <vector>

#include "core/render/scene.h"

namespace ps::render {

using Rgb = std::array<double, 3>;  // components in [0, 1]

enum class FieldKind {
  scalar,        // values through the sequential colour map, with a scalar bar
  categorical,   // integer labels (patch) through a qualitative palette
  checkerboard,  // parity of (⌊θ1/s⌋ + ⌊θ2/s⌋): squares in θ, so squares on the surface iff conformal
  isolines,      // a scalar (θ1 or θ2) with dark lines at `isolines` equally spaced values
  solid,         // one colour
};

struct ColorField {
  std::string name;             // as resolved ("z", "displacement", ...)
  std::string label;            // for the scalar bar: "displacement magnitude [m]"
  FieldKind kind = FieldKind::scalar;
  std::vector<double> values;   // per point (scalar, categorical, isolines)
  double min = 0, max = 1;      // colour range (categorical: 0 .. count - 1)
  int categories = 0;           // categorical: number of labels
  double checker_size = 0;      // checkerboard: square side in θ units
  std::vector<Rgb> colors;      // per point, final colours
};

// The names every scene understands besides its own arrays.
std::vector<std::string> builtin_fields();

// Resolves `name` ("" → the scene's / view's default) and computes per-point colours. Throws ps::Error
// naming the field and listing the available ones when the scene cannot provide it.
ColorField resolve_field(const Scene& scene, const std::string& name, const ImageOptions& options);

// Sequential colour map for scalars (blue → light grey → red, perceptually ordered), t in [0, 1].
Rgb scalar_color(double t);
// The two checkerboard colours: parity 0 (⌊θ1/s⌋ + ⌊θ2/s⌋ even) and 1.
Rgb checker_color(int parity);
// Qualitative palette for labels (cycled).
Rgb category_color(int label);

}  // namespace ps::render
