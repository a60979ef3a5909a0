#pragma once
// One conformal chart (θ1, θ2) of the cloud before it is written into a Parameterization: the map, the
// chosen holomorphic 1-form, and the lattice of translations that identify its periodic sides (none for
// a disk, one for a sliced cylinder, two for a torus's fundamental domain). finish_chart() measures the
// map (conformal factor, distortion), normalizes its scale, wraps it into its fundamental domain and
// fills patches and seams.
#include <array>
#include <string>
#include <vector>

#include "core/common/types.h"
#include "core/param/cut.h"
#include "core/param/operators.h"
#include "core/param/parameterization.h"

namespace ps::param {

struct Chart {
  std::vector<Vec2> theta;
  Points omega1, omega2;
  std::vector<Vec2> lattice;                      // periodic translations of θ (0, 1 or 2): wrapped, seams
  std::vector<Cut> slit_cuts;                     // cuts θ jumps across (not wrapped: slits of the chart)
  std::vector<Vec2> slits;                        // the jump of θ across each slit cut
  std::string kind = "disk";                      // "disk" | "cylinder" | "torus"
  std::vector<int> zeros;
  std::vector<std::array<double, 2>> periods;     // of ω = ω1 + iω2 on the homology basis / boundary loops
};

// θ(j) - θ(i) unwrapped to the nearest lattice image (neighbours are much closer than a period): exhaustive
// over {-1, 0, 1} combinations for up to two vectors, greedy reduction beyond.
Vec2 lattice_difference(const Vec2& a, const Vec2& b, const std::vector<Vec2>& lattice);

struct MapQuality {
  std::vector<double> lambda;      // conformal factor per point: ds² = λ²|dθ|², λ = 1/√det J
  std::vector<double> distortion;  // σ1/σ2 of the least-squares Jacobian per point; 0 where excluded
  double mean = 0, p95 = 0, max = 0;
};

// Per-point least-squares Jacobian of θ over the gradient operator's neighbourhoods (docs/param.md
// "Measuring conformality on points"). Points within `exclusion` (model units) of a zero are excluded
// from the distortion figures (σ2 → 0 there by nature, not by error).
MapQuality map_quality(const pointcloud::Cloud& cloud, const GradientOperator& grad, const std::vector<Vec2>& theta,
                       const std::vector<Vec2>& lattice, const std::vector<int>& zeros, double exclusion,
                       const std::vector<Cut>& slit_cuts = {}, const std::vector<Vec2>& slits = {});

// Normalizes the scale (mean λ = 1: θ in model units on average), wraps θ into the fundamental domain of
// its lattice, and writes θ, λ, distortion, patch, seams and the form into `out`.
void finish_chart(const pointcloud::Cloud& cloud, const GradientOperator& grad, Chart chart, Parameterization& out);

}  // namespace ps::param
