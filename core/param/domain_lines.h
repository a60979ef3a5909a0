#pragma once
// The parameter domain as lines, for exports and images: each patch's rectangle and each seam's glued
// interval, drawn in the (θ1, θ2, 0) plane of patch coordinates.
#include <vector>

#include "core/io/point_data.h"
#include "core/param/parameterization.h"

namespace ps::param {

// One closed outline per patch (kind patch, tag = patch index).
std::vector<io::Polyline> patch_outlines(const Parameterization& p);

// One segment per seam on patch_a's side (kind seam, tag = seam index).
std::vector<io::Polyline> seam_lines(const Parameterization& p);

}  // namespace ps::param
