#include "core/fracture/segment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ps::fracture {

SegmentHit intersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  SegmentHit h;
  const Vec2 r = a1 - a0, q = b1 - b0;
  const double den = cross(r, q);
  const double scale = r.norm() * q.norm();
  if (!(std::abs(den) > 1e-14 * scale)) return h;
  const Vec2 w = b0 - a0;
  const double s = cross(w, q) / den, t = cross(w, r) / den;
  const double eps = 1e-12;
  if (s < -eps || s > 1 + eps || t < -eps || t > 1 + eps) return h;
  h.hit = true;
  h.s = std::clamp(s, 0.0, 1.0);
  h.t = std::clamp(t, 0.0, 1.0);
  h.point = a0 + h.s * r;
  return h;
}

BoxExit exit_box(const Eigen::AlignedBox2d& box, const Vec2& p, const Vec2& q) {
  BoxExit e;
  const Vec2 d = q - p;
  double best = std::numeric_limits<double>::infinity();
  for (int side = 0; side < 4; ++side) {
    const int axis = side < 2 ? 0 : 1;
    const double line = (side % 2 == 0) ? box.min()[axis] : box.max()[axis];
    const bool outward = (side % 2 == 0) ? d[axis] < 0 : d[axis] > 0;
    if (!outward) continue;
    const double beyond = (side % 2 == 0) ? line - q[axis] : q[axis] - line;
    if (beyond <= 0) continue;  // q is not past this side
    const double s = (line - p[axis]) / d[axis];
    if (s < best) {
      best = s;
      e.side = side;
    }
  }
  if (e.side < 0) return e;
  e.exits = true;
  e.s = std::clamp(best, 0.0, 1.0);
  e.point = p + e.s * d;
  // Land exactly on the side's line (the seam maps expect it).
  const int axis = e.side < 2 ? 0 : 1;
  e.point[axis] = (e.side % 2 == 0) ? box.min()[axis] : box.max()[axis];
  return e;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

}  // namespace ps::fracture
