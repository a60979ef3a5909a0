#pragma once
// A cut along a closed curve τ on the point cloud (paper §3.2 step 3), without building a mesh: the points
// in a band around τ are labelled by the side they lie on. A pair of points (i, j) with side[i] = -1 and
// side[j] = +1 crosses τ from its minus side τ⁻ to its plus side τ⁺; the harmonic function of eq. (1)
// (f = 1 on τ⁺, 0 on τ⁻) is the multivalued function that jumps by +1 on such a crossing, so
// f(j) - f(i) is measured as f_j + 1 - f_i across the cut. The band is at least as wide as every
// neighbourhood used by the operators, so every operator stencil that straddles τ sees both labels.
#include <vector>

namespace ps::param {

struct Cut {
  std::vector<signed char> side;  // per cloud point: -1, +1 inside the band, 0 outside
  double band = 0;                // half-width of the band (model units)

  // +1 if i → j crosses from τ⁻ to τ⁺, -1 for the reverse, 0 otherwise.
  int jump(int i, int j) const {
    signed char a = side[std::size_t(i)], b = side[std::size_t(j)];
    if (a == -1 && b == 1) return 1;
    if (a == 1 && b == -1) return -1;
    return 0;
  }
};

}  // namespace ps::param
