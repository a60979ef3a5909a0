#pragma once
// The paper's Fig. 4 model for the tests: libcgal-demo's bunny00.off opened at the two ear tips and at the
// bottom (the same opening as scripts/lib/fig4.lua does for the scenarios).
#include "core/pointcloud/cloud.h"

namespace ps::test {

// Holes of radius 0.04 of the bounding-box diagonal at the ear tips (the highest point, y is up, and the
// highest point at least a fifth of the diagonal away from it) and one of twice that radius at the bottom.
// Reads POINTSHELL_TEST_DATA/data/meshes/bunny00.off; `diagonal` (optional) receives the model's size.
pointcloud::Cloud opened_bunny(double* diagonal = nullptr);

}  // namespace ps::test
