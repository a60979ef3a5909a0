#pragma once
// Genus g >= 2 (closed): the paper's patch decomposition (§3.2 "From 1-form to parameters", steps 1-4).
//
//  1. Choose a holomorphic 1-form ω = (ω1, ω2 = *ω1) and locate its zeros (2g − 2, core/param/zeros.h).
//  2. Integral curves of ω1 through the zeros slice the surface into cylinders.
//  3. An integral curve of ω2 slices each cylinder into a disk.
//  4. Integrate (ω1, ω2) on each piece: a rectangle.
//
// The paper does not say which form makes step 2 produce cylinders. For a generic holomorphic form the
// integral curves of ω1 do not close (they wind densely over parts of the surface), and nothing is
// sliced. They all close when ω2 has commensurable periods: ω2 = Σ c_j ω_j with integer c_j, ω_j the
// basis forms of the homology loops (each the gradient of a periodic harmonic function f_j with jump 1
// across cut j, core/param/homology.h). Then θ2 = Σ c_j f_j is a harmonic map to the circle R/Z, the
// integral curves of ω1 = −*ω2 are its level curves (θ2 is constant along ω1 since ω1 ⊥ ω2), and:
//  - the zeros of ω are the 2g − 2 saddles of θ2 (a circle-valued harmonic function has no extrema);
//  - the critical levels (θ2 at the zeros) cut the circle into intervals; each connected component of
//    {θ2 in one open interval} contains no zero, so it is a cylinder S¹ × interval whose circles are
//    level curves of θ2 (step 2);
//  - on a cylinder θ1 = ∫ω1 is multivalued with one period P (the ω1-period of its level circles); it is
//    wrapped at one value θ1 = s, i.e. sliced along the integral curve of ω2 {θ1 = s} (step 3), and the
//    cylinder maps onto the rectangle [s, s + P] × [level below, level above] (step 4).
// Seams: each rectangle's θ1 sides are glued to each other by (P, 0); its top side (θ2 max) meets the
// bottom sides of the rectangles above along intervals separated by the zeros' images and by the
// neighbours' slices, each interval with its own translation (one holomorphic form: transition maps are
// translations). The intervals and translations are measured from the cloud: for every neighbour pair that
// crosses a critical level, translation = θ_B(q) − θ_A(p) − ∫_p^q ω (midpoint rule), clustered along the
// side.
//
// θ1 itself is the least-squares integral of ω1 on the surface cut along all 2g homology loops, with the
// 2g periods as unknowns (param-core's integrate_least_squares); on each cylinder it is unwrapped along
// a spanning tree of the cylinder's neighbour graph (the cut crossings are counted, so the class of every
// closing edge is known exactly: all of them must be ± the level circle's class, with zero θ2 period — the
// check that the piece really is a cylinder of level curves).
#include <vector>

#include "core/param/harmonic.h"
#include "core/param/homology.h"
#include "core/param/laplacian.h"
#include "core/param/operators.h"
#include "core/param/parameterization.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

struct PatchOptions {
  // Integer coefficients of ω2 in the basis forms (2g entries); empty: the combinations with coefficients
  // in {-1, 0, 1} are tried, most uniform |ω| first (variance of log |ω|), and the first with 2g − 2 zeros
  // whose critical levels are at least min_gap apart is kept.
  std::vector<int> form;
  // Critical levels closer than this (fraction of the unit period of θ2) count as one level (zeros at
  // the same height, e.g. by symmetry).
  double same_level = 0.01;
  // Thinnest admissible cylinder, as a fraction of θ2's period.
  double min_gap = 0.05;
  // A candidate whose ω1 = −*ω2 integrates with an rms residual below this (in units of spacing × median
  // |ω1|) is accepted at once; otherwise the candidate with the smallest residual is kept.
  double max_residual = 0.05;
  // Above this for every candidate: an error (the map would be visibly wrong: measured mean σ1/σ2 3.07 at
  // a residual of 0.29).
  double fail_residual = 0.15;
  // Neighbours of the graph that defines the cylinders' connectivity and measures the seams (the
  // nearest ones of the gradient stencil).
  int graph_k = 10;
};

// Fills theta, patch, lambda, patches, seams, zeros, omega1/2, periods, basis, combination and the
// distortion figures of `out` (genus and boundaries already set). θ scaled so the mean λ is 1.
// Throws ps::Error (naming what was found) when no basis form has 2g − 2 simple zeros, when a piece
// between critical levels is not a cylinder of level curves, or when a seam cannot be measured.
void decompose_into_patches(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                            const HomologyBasis& hb, const PatchOptions& options, const HarmonicOptions& solver,
                            Parameterization& out);

}  // namespace ps::param
