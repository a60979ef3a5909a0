#pragma once
// The seam table (param::Seam) seen from one patch: for each side of each patch, the transition maps
// that carry a point just beyond that side into the neighbouring patch (paper §4.2: "the support can be
// extended to another parametric patch if the node is close to the boundary of its patch"). A seam
// θ_b = R θ_a + t is listed twice, forward from patch_a and inverted (Rᵀ, −Rᵀt) from patch_b.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/types.h"
#include "core/param/parameterization.h"

namespace ps::shell {

struct SeamMap {
  int from_patch = 0, side = 0;    // side of from_patch: 0 θ1 min, 1 θ1 max, 2 θ2 min, 3 θ2 max
  int to_patch = 0;
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();   // θ_to = rotation θ_from + translation
  Vec2 translation = Vec2::Zero();
  double lo = 0, hi = 0;           // glued interval along the side, in from_patch's coordinate

  Vec2 apply(const Vec2& theta) const { return rotation * theta + translation; }
  Vec2 inverse(const Vec2& theta) const { return rotation.transpose() * (theta - translation); }
};

// Index of the coordinate along a side (θ2 for sides 0/1, θ1 for sides 2/3) and across it.
inline int along_axis(int side) { return side < 2 ? 1 : 0; }
inline int across_axis(int side) { return side < 2 ? 0 : 1; }
// The coordinate value of the side's line in the patch rectangle.
double side_line(const Eigen::AlignedBox2d& domain, int side);
// Signed distance of θ beyond the side (> 0 outside the rectangle on that side).
double beyond_side(const Eigen::AlignedBox2d& domain, int side, const Vec2& theta);

// All seam maps, both directions; ps::Error when a seam names a patch or side that does not exist or its
// rotation is not orthogonal. An empty interval (from ≥ to) means the whole side.
std::vector<SeamMap> seam_maps(const param::Parameterization& param);

// Whether the straight segment from θ (inside from_patch) to a point beyond the side crosses the side's
// line inside the glued interval (with a relative tolerance): the path through the seam is real.
bool crosses_glued_part(const SeamMap& map, const Eigen::AlignedBox2d& domain, const Vec2& inside,
                        const Vec2& outside);

}  // namespace ps::shell
