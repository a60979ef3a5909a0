#pragma once
// Normal estimation with a consistent orientation (math-notes §1): PCA or jet fitting over the k nearest
// neighbours (CGAL), then orientation by minimum-spanning-tree propagation (CGAL's mst_orient_normals),
// which points the normal of the highest point towards +z: outward on closed surfaces.
#include <string>

#include "core/common/types.h"

namespace ps::pointcloud {

struct NormalOptions {
  int k = 16;                  // neighbours used for fitting and for the orientation graph
  std::string method = "jet";  // "jet" (quadric fit: exact to second order) | "pca" (plane fit, faster)
};

// Unit normals, consistently oriented. Throws ps::Error if the cloud is too small for k or the
// orientation graph does not reach every point (the cloud has separate pieces: use a larger k).
Points estimate_normals(const Points& points, const NormalOptions& options);

}  // namespace ps::pointcloud
