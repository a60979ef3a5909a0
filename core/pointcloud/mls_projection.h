#pragma once
// The MLS projection operator (Levin 2003; Alexa et al. 2003, "Computing and rendering point set
// surfaces"): moves a point in space onto the smooth surface the samples define. Used when tracing
// integral curves (paper §3.3: a traced point leaves the surface along the tangent step and is projected
// back "by the MLS projection operator [1]").
//
// Two steps, iterated to a fixed point:
//   1. a local reference plane H = (c, n) near the current foot point: Gaussian-weighted centroid and the
//      weighted-PCA normal (oriented like the cloud's normals);
//   2. a weighted least-squares polynomial g(u, v) of the sample heights over H; the projection is the point
//      of that polynomial above the foot of x on H, the normal is the polynomial's normal there.
// The weights are centred at the current surface estimate (not at x), so a point far off the surface still
// lands on the nearest sheet; iterating moves the centre onto the surface.
#include "core/common/types.h"

namespace ps::pointcloud {

class Cloud;

struct MlsOptions {
  int k = 24;                   // samples in each local fit (the nearest to the current estimate)
  double width = 2.0;           // Gaussian width h = width · cloud spacing
  int degree = 2;               // polynomial of the heights over the reference plane: 1 or 2
  int max_iterations = 8;
  double tolerance = 1e-6;      // stop when the projection moves less than tolerance · spacing
};

struct MlsPoint {
  Vec3 position;                // on the MLS surface
  Vec3 normal;                  // unit, oriented like the cloud normals
  int nearest = -1;             // the cloud point nearest to `position`
  int iterations = 0;
};

class MlsProjector {
 public:
  // Keeps a reference to the cloud (its kd-tree and normals are computed here if not yet).
  explicit MlsProjector(const Cloud& cloud, MlsOptions options = {});
  // Throws ps::Error for a non-finite point or a degenerate local fit (too few or collinear samples).
  MlsPoint project(const Vec3& x) const;
  const MlsOptions& options() const { return options_; }
  double width() const { return h_; }

 private:
  const Cloud& cloud_;
  MlsOptions options_;
  double h_ = 0, spacing_ = 0;
};

}  // namespace ps::pointcloud
