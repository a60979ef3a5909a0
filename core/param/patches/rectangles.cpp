// Paper §3.2 steps 3-4: each cylinder sliced along an integral curve of ω2 {θ1 = s} and mapped onto the
// rectangle [s, s + P] × [level below, level above] (or the rim's value where the piece ends at a rim).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

Rectangles slice_rectangles(const CutInput& in, const Levels& lv, const Pieces& pc, const Unwrapped& uw,
                            const std::vector<double>& period) {
  const std::size_t n = in.cloud.size(), np_ = std::size_t(pc.count);
  const Points& x = in.cloud.positions();
  const std::vector<int>& label = pc.label;
  const std::vector<double>& u = lv.u;
  const double inf = std::numeric_limits<double>::infinity();
  Rectangles r;
  r.start.resize(np_);
  for (int k = 0; k < pc.count; ++k) r.start[std::size_t(k)] = uw.T[std::size_t(uw.root[std::size_t(k)])];
  r.theta.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = label[i];
    const double P = period[std::size_t(k)], s = r.start[std::size_t(k)];
    r.theta[i] = Vec2(s + P * frac((uw.T[i] - s) / P), u[i]);
  }

  // The θ2 sides of each piece: the critical levels that bound its interval, except where the piece ends
  // at a rim (a boundary loop, a level curve of θ2 in the genus-0 case): a free side at the rim's value.
  r.bottom.resize(np_);
  r.top.resize(np_);
  r.rim_bottom.assign(np_, 0);
  r.rim_top.assign(np_, 0);
  std::vector<double> umin(np_, inf), umax(np_, -inf), rmin(np_, inf), rmax(np_, -inf);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = std::size_t(label[i]);
    umin[k] = std::min(umin[k], u[i]);
    umax[k] = std::max(umax[k], u[i]);
    if (in.on_rim(i)) rmin[k] = std::min(rmin[k], u[i]), rmax[k] = std::max(rmax[k], u[i]);
  }
  for (std::size_t k = 0; k < np_; ++k) {
    const int I = pc.interval[k];
    // A rim is a level curve of θ2 (Dirichlet values): it bounds the piece on the side its value is
    // nearer to (interior values may overshoot it slightly: the cotan operator has no maximum principle).
    if (rmin[k] <= rmax[k]) {
      r.rim_bottom[k] = rmin[k] - umin[k] < umax[k] - rmax[k];
      r.rim_top[k] = !r.rim_bottom[k];
    }
    r.bottom[k] = r.rim_bottom[k] ? umin[k] : lv.lo(I);
    r.top[k] = r.rim_top[k] ? umax[k] : lv.hi(I);
    if (!std::isfinite(r.bottom[k]) || !std::isfinite(r.top[k]))
      throw Error("patches: the piece of " + std::to_string(pc.points[k]) + " points at " +
                  where(x[std::size_t(uw.root[k])]) + " beyond the outermost critical level of θ2 does not end at a "
                  "boundary loop; the zeros are inaccurate: resample more densely or use more neighbours");
  }
  return r;
}

}  // namespace ps::param::patches
