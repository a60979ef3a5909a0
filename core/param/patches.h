#pragma once
// The paper's patch decomposition (§3.2 "From 1-form to parameters", steps 1-4), for closed genus g >= 2,
// for genus 0 with b >= 3 boundaries (the opened bunny) and for genus g >= 1 with boundaries (a torus with
// holes: rims that carry zeros of the form are free parts of the cylinders' level sides).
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
// 2g periods as unknowns (integrate_least_squares); on each cylinder it is unwrapped along
// a spanning tree of the cylinder's neighbour graph (the cut crossings are counted, so the class of every
// closing edge is known exactly: all of them must be ± the level circle's class, with zero θ2 period — the
// check that the piece really is a cylinder of level curves).
//
// Genus 0 with b >= 3 boundaries (decompose_boundary_forms): the chosen form is the combination of the
// b − 1 boundary forms, ω = ∇F + i *∇F with F = Σ c_k f_k (f_k = 1 on loop k, 0 on the others, eq. 1).
// F is single valued and constant on every boundary loop, so its level curves close: they are the integral
// curves of ω1 of the form iω = (−*∇F, ∇F), which is what steps 2-4 cut along (the paper's form up to
// the factor i: its ω1-curves, the gradient lines of F, do not close). θ2 = F (real, no period),
// θ1 = −(conjugate of F), multivalued around each loop (period = the loop's flux), integrated on the
// surface cut from each loop to the first (boundary_forms.h). The b − 2 zeros are the saddles of F; the
// critical level curves through them cut the surface into 2b − 3 cylinders (at distinct levels: the edges
// of the Reeb graph of F, a tree with b leaves and b − 2 trivalent vertices). For the pair
// of pants (b = 3, one zero): the figure-eight level curve through the saddle leaves three cylinders, one
// around each boundary loop, each bounded by its rim (a free side, F = the loop's value) and the figure
// eight (glued to the other two). Each maps onto a rectangle [s, s + P_k] × [F on the rim, F at the zero]
// with a slice seam (P_k, 0); the figure-eight sides are glued by translations measured as above.
#include <vector>

#include "core/param/boundary_forms.h"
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
  // Genus >= 1 with b >= 2 boundaries: real coefficients of the b − 1 boundary forms added to ω2 (empty: 0).
  std::vector<double> boundary;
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

// Genus 0 with b >= 3 boundary loops: the cylinders of the boundary-forms chart `fc` (boundary_forms_map on
// the same cloud and loops), cut along the critical level curves of its boundary function through its
// b − 2 zeros. Same outputs as above; periods are ∮ω around loops 1 .. b − 1, basis the boundary forms,
// combination their coefficients in ω2 = ∇θ2. Throws ps::Error when the form's zero count is not b − 2
// (a zero next to a rim escapes the index), when two critical levels nearly coincide (PatchOptions::
// min_gap, as a fraction of the boundary function's range), or when a piece is not a cylinder.
void decompose_boundary_forms(const pointcloud::Cloud& cloud, const GradientOperator& grad, const FormsChart& fc,
                              const std::vector<std::vector<int>>& loops, const PatchOptions& options,
                              Parameterization& out);

// Genus g >= 1 with b >= 1 boundaries (a torus with holes): the level form is θ2 = Σ c_k h_k + Σ d_l f_l,
// h_k the 2g handle functions of `hb` (canonical rows of its symplectic basis: jump c across the loops, 0 on
// every rim), integer c_k (PatchOptions::form, default: {-1, 0, 1} combinations, most uniform |ω| first),
// f_l the boundary functions with real d_l (PatchOptions::boundary, default 0). θ2 is circle valued and
// constant on each rim (0 on rim 0, d_l on rim l). Its zeros: 2g − 2 + b with rim zeros counting one half
// (zeros.h). With b = 1 the flux of every closed form through the rim is 0, so ∂θ2/∂ν changes sign along
// it: the rim carries zeros and is part of the critical level θ2 = 0, which also holds the level curves that
// leave the rim at its zeros. The pieces on both sides of that level meet the rim in free intervals and each
// other across those curves (seams covering the rest of the side). θ1 = ∫ω1 on the surface cut along the
// homology loops and, with b >= 2, along a path from each rim l >= 1 to rim 0 (ω1's period around rim l is
// the flux through it). Periods: on a_1, b_1, ..., then around rims 1 .. b − 1; basis holomorphic_basis(hb);
// combination c then d (coefficients of ω2). zeros: interior ones, then one point per rim zero.
void decompose_with_boundaries(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                               const HomologyBasis& hb, const PatchOptions& options, const HarmonicOptions& solver,
                               Parameterization& out);

}  // namespace ps::param
