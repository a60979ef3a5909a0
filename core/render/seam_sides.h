#pragma once
// Which neighbours of a point lie across a seam of its parameterization. At a seam θ jumps by the seam's
// transition (another patch, or a wrap of θ inside one patch such as a torus's fundamental domain), so the
// splats of the two sides, which overlap by about a splat radius, carry two textures that disagree there.
// The renderer uses these pairs twice: the θ gradient that extrapolates a splat's texture leaves them out,
// and each splat is clipped at the bisector plane of every such pair, so that where the sides meet each
// fragment shows the side of the sample nearest to it (a sharp line instead of a band of mixed phases).
#include <cstddef>
#include <vector>

#include "core/common/types.h"
#include "core/io/point_data.h"

namespace ps::render {

struct SeamSides {
  std::vector<std::size_t> begin;  // n + 1 offsets into `across` (empty: no point has a pair)
  std::vector<int> across;         // the neighbours across a seam of each point, ascending
  // Per pair (empty: none has one): how far toward its neighbour a point's splat reaches, NaN for the bisector.
  // A crack's faces each reach as far as the crack was from them on the undeformed surface, so where they part
  // the gap shows (cut_sides).
  std::vector<double> reach;

  bool empty() const { return across.empty(); }
  const int* first(std::size_t i) const { return across.data() + begin[i]; }
  const int* last(std::size_t i) const { return across.data() + begin[i + 1]; }
};

// nb: the n × k nearest-neighbour table of x (render/splats.h nearest_neighbours; -1 entries skipped).
// A neighbour j of i is across a seam when patch (1 component, optional) differs, or, when theta (2
// components, optional) is given, when |θ_j − θ_i| / |x_j − x_i| exceeds 2.5× the lower quartile of the
// ratios around i (the lower quartile: next to a seam up to half the neighbours lie across it). The pairs
// are made symmetric: j across i ⇔ i across j.
SeamSides seam_sides(const Points& x, const std::vector<int>& nb, int k, const io::Array* patch,
                     const io::Array* theta);

// The neighbour pairs (nb as above) of one patch whose θ segment crosses a cut polyline of that patch (a crack:
// polylines in (θ1, θ2), tag = patch; theta and patch one per point), symmetric like seam_sides, each with its
// reach: the distance from the point to the crossing on the undeformed surface (reference positions X, the
// crossing's fraction of the θ segment times |X_j − X_i|).
SeamSides cut_sides(const std::vector<int>& nb, int k, const std::vector<Vec2>& theta, const std::vector<int>& patch,
                    const std::vector<io::Polyline>& cuts, const Points& reference);

// Both sets of pairs (a or b may be empty; otherwise both are for the same points).
SeamSides merge(const SeamSides& a, const SeamSides& b);

}  // namespace ps::render
