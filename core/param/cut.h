#pragma once
// A cut along a curve τ on the point cloud (paper §3.2 step 3), without building a mesh. A pair of points
// (i, j) crosses τ from its minus side τ⁻ (right of the direction of travel seen from the normal) to its
// plus side τ⁺ (left); the harmonic function of eq. (1) (f = 1 on τ⁺, 0 on τ⁻) is the multivalued
// function that jumps by +1 on such a crossing, so f(j) - f(i) is measured as f_j + 1 - f_i across the cut.
//
// Two representations:
//  - point labels (the first one, kept for analytic cuts in tests and as the fallback): the points in a
//    band around τ get the side they lie on, and a pair labelled (-1, +1) crosses. One label per point
//    cannot tell two strands of τ closer than two band widths apart: the pairs between them get conflicting
//    labels (a jump where there is none; docs/topology.md item 8, the 8,000-point double torus seed 2).
//  - edge crossings (`by_edges`, built by mark_crossings): every neighbour pair near τ is tested for the
//    signed number of times its segment crosses the polyline (in the tangent plane of the pair). The
//    jump of a pair is that count, so strands of τ side by side, and strands on other sheets, are told apart.
//    `side` then only marks the points near τ (nonzero), the pairs whose jump can be nonzero.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <Eigen/Sparse>

#include "core/common/types.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

struct Cut {
  std::vector<signed char> side;  // per cloud point: -1, +1 inside the band, 0 outside
  double band = 0;                // half-width of the band (model units)
  bool by_edges = false;          // jumps from `crossings` (edge crossings) instead of the labels
  // Edge mode: the pairs with a nonzero crossing count, key (i << 32 | j) for both orders, sorted; jumps
  // in the same order (jump(i, j) = -jump(j, i)).
  std::vector<std::uint64_t> crossing_keys;
  std::vector<signed char> crossing_jumps;

  // +1 if i → j crosses from τ⁻ to τ⁺, -1 for the reverse, 0 otherwise.
  int jump(int i, int j) const {
    const signed char a = side[std::size_t(i)], b = side[std::size_t(j)];
    if (by_edges) {
      if (!a && !b) return 0;
      const std::uint64_t key = std::uint64_t(std::uint32_t(i)) << 32 | std::uint32_t(j);
      auto it = std::lower_bound(crossing_keys.begin(), crossing_keys.end(), key);
      return it != crossing_keys.end() && *it == key ? crossing_jumps[std::size_t(it - crossing_keys.begin())] : 0;
    }
    if (a == -1 && b == 1) return 1;
    if (a == 1 && b == -1) return -1;
    return 0;
  }
};

// Turns a labelled cut (side nonzero within the band of `curve`) into an edge-crossing cut: every pair among
// the k nearest neighbours of the band's points (symmetrized), and every off-diagonal entry of `pattern` (the
// Laplacian's, whose fan edges need not be mutual k-neighbours) at a band point, gets the signed number of crossings of its
// segment with the polyline `curve` (closed: the last point joins the first), counted in the plane normal
// to the pair's mean normal, where the curve passes within half the pair's length of the segment off that
// plane (a strand on another sheet projects across it but is not crossed). Pairs whose normals disagree
// by more than 90° are never crossings (they straddle two sheets). The band must be at least the length of
// the longest pair an operator reads (core/param/homology.h cut_band).
void mark_crossings(const pointcloud::Cloud& cloud, const Points& curve, bool closed, int k, Cut& cut,
                    const Eigen::SparseMatrix<double>* pattern = nullptr);

}  // namespace ps::param
