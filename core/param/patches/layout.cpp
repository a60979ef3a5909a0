// The rectangles apart in the plane: each patch's θ is only defined up to a translation (the seams carry
// the offsets).
#include <algorithm>
#include <limits>

#include "core/param/patches/internal.h"

namespace ps::param::patches {

// The intervals are stacked along θ2, the pieces of one interval side by side along θ1, a gap of 5 % of the
// longest period between any two.
std::vector<Vec2> lay_out(const Levels& lv, const Pieces& pc, const Rectangles& r, const std::vector<double>& period) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Vec2> offset(std::size_t(pc.count), Vec2::Zero());
  double longest = 0;
  for (double P : period) longest = std::max(longest, P);
  const double gap = 0.05 * longest;
  double cursor_y = 0;
  for (int I = 0; I < lv.intervals; ++I) {
    double lo_y = inf, hi_y = -inf, cursor_x = 0;
    for (int k = 0; k < pc.count; ++k)
      if (pc.interval[std::size_t(k)] == I) lo_y = std::min(lo_y, r.bottom[std::size_t(k)]), hi_y = std::max(hi_y, r.top[std::size_t(k)]);
    if (!(lo_y < hi_y)) continue;
    for (int k = 0; k < pc.count; ++k) {
      if (pc.interval[std::size_t(k)] != I) continue;
      offset[std::size_t(k)] = Vec2(cursor_x - r.start[std::size_t(k)], cursor_y - lo_y);
      cursor_x += period[std::size_t(k)] + gap;
    }
    cursor_y += hi_y - lo_y + gap;
  }
  return offset;
}

}  // namespace ps::param::patches
