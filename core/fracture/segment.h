#pragma once
// 2-D segment geometry on the parameter plane: what crack branching, arrest and visibility reduce to once
// the surface has a global parameterization (paper §4.3: "crack branching becomes simple 2D
// line-intersection operations").
#include <Eigen/Geometry>

#include "core/common/types.h"

namespace ps::fracture {

// z-component of the 2-D cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct SegmentHit {
  bool hit = false;
  double s = 0;             // position along the first segment [a0, a1], 0..1
  double t = 0;             // position along the second segment [b0, b1], 0..1
  Vec2 point = Vec2::Zero();
};

// Intersection of [a0, a1] with [b0, b1], end points included (relative tolerance 1e-12). Parallel or
// collinear segments report no hit: a crack never grows along another one.
SegmentHit intersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

struct BoxExit {
  bool exits = false;
  double s = 1;             // position along p → q where it leaves the box
  int side = -1;            // 0 θ1 min, 1 θ1 max, 2 θ2 min, 3 θ2 max (as shell::SeamMap)
  Vec2 point = Vec2::Zero();
};

// Where the segment p → q (p inside or on the box) first leaves the box; exits = false if q is inside.
BoxExit exit_box(const Eigen::AlignedBox2d& box, const Vec2& p, const Vec2& q);

// Distance from p to the segment [a, b].
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace ps::fracture
