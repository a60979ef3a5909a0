#pragma once
// Test helper of the patch tests (test_topology.cpp, test_patches.cpp): how well the seam table carries a
// point's θ across a patch side onto its neighbour's θ.
#include <algorithm>
#include <limits>

#include "core/param/parameterization.h"

namespace ps::test {

// For a neighbour pair (a, b) that lies in two patches (or across one patch's periodic sides) and the local
// increment inc = ∫ω from a to b (midpoint rule): the smallest distance between θ(a) + inc carried over a seam
// that joins a's patch to b's (forward, a in patch_a; or inverse, a in patch_b) and θ(b). Infinity when no seam
// joins the two patches.
inline double seam_residual(const param::Parameterization& p, int a, int b, const Vec2& inc) {
  double best = std::numeric_limits<double>::infinity();
  const int pa = p.patch[std::size_t(a)], pb = p.patch[std::size_t(b)];
  const Vec2 y = p.theta[std::size_t(a)] + inc;
  for (const auto& s : p.seams)
    for (int dir = 0; dir < 2; ++dir) {
      const int from = dir ? s.patch_b : s.patch_a, to = dir ? s.patch_a : s.patch_b;
      if (from != pa || to != pb) continue;
      const Vec2 mapped = dir ? Vec2(s.rotation.transpose() * (y - s.translation)) : Vec2(s.rotation * y + s.translation);
      best = std::min(best, (mapped - p.theta[std::size_t(b)]).norm());
    }
  return best;
}

}  // namespace ps::test
