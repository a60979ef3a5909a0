#pragma once
// Normal estimation with a consistent orientation (docs/pointcloud.md): PCA (plane) or jet (quadric) fitting
// over the k nearest neighbours, then orientation by minimum-spanning-tree propagation, which points the
// normal of each component's highest point towards +z: outward on closed surfaces.
#include <string>

#include "core/common/types.h"
#include "core/pointcloud/knn.h"

namespace ps::pointcloud {

struct NormalOptions {
  int k = 16;                  // neighbours used for fitting and for the orientation graph
  std::string method = "jet";  // "jet" (quadric fit: exact to second order) | "pca" (plane fit, faster)
};

// Unit normals, consistently oriented, from the k-nearest-neighbour table (nb.k == options.k).
// Throws ps::Error naming the point where a neighbourhood is degenerate.
Points estimate_normals(const Points& points, const Neighbours& nb, const NormalOptions& options);

}  // namespace ps::pointcloud
