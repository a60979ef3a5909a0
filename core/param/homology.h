#pragma once
// A homology basis of a closed genus-g point cloud from a fair Morse function (paper §3.3 "Computing
// homology basis using fair Morse function"; Ni, Garland, Hart 2004), and the cut along each loop
// (paper §3.2 step 3) that param-core's periodic harmonic solver needs for eq. (1).
//
// Each saddle s of the Morse function f (core/param/morse.h) has two descending separatrices: the integral
// curves of -∇f leaving s through the two sectors of its neighbourhood where f < f(s). Both end at the
// minimum; together they form a closed loop through s. Passing a saddle attaches a 1-handle to the sublevel
// set {f < c}; with a single minimum every one of the 2g saddles adds one independent class to H1 of the
// sublevel set, and H1 of {f < max} equals H1 of the surface. So the 2g descending loops form a basis of
// H1(S) (over Z), and each is non-separating. When the two separatrices of a saddle meet before the minimum
// (they flow into the same lower saddle's valley) the loop is closed there: the common tail would be
// traversed twice in opposite directions, which changes neither the class nor the cut.
//
// For each loop the periodic harmonic function of eq. (1) (jump 1 across its cut, param-core's solver) gives
// the harmonic 1-form ω_j dual to it. The basis is not canonical: the intersection matrix I_ij = γ_i · γ_j
// (the algebraic intersection number, positive when (t_i, t_j) is oriented like the outward normal) says
// how the loops pair. It is read from the forms: ∮_{γ_i} ω_j = γ_i · γ_j, an integer (f_j is 1 on τ⁺ and
// falls to 0 going around to τ⁻, so a loop crossing τ_j from τ⁻ to τ⁺ — from the right of γ_j to its left,
// i.e. γ_i · γ_j = -1 — sees ∮ ω_j = -1). (Counting label
// changes of cut j along loop i is not enough: descending loops often share tracks near the minimum, and a
// loop that never leaves another's band shows no crossing although it crosses once.) Checked: every cut
// leaves the surface connected (non-separating), the periods are integers, and I is unimodular (the
// loops, and so the forms, are independent). symplectic_basis() turns I into a canonical (a_k, b_k) basis.
#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"
#include "core/param/cut.h"
#include "core/param/laplacian.h"
#include "core/param/morse.h"
#include "core/param/operators.h"
#include "core/param/trace.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

struct HomologyOptions {
  MorseOptions morse;
  TraceOptions trace;
  double band = 0;       // half-width of each cut's band; 0: the largest distance to the operator_k-th neighbour
  int operator_k = 30;   // the widest neighbourhood of the operators that will read the cuts (robust Laplacian)
};

// A closed curve on the surface.
struct Loop {
  Points points;              // polyline on the MLS surface; the last point joins the first
  std::vector<int> nearest;   // the cloud points along it (consecutive duplicates removed; closed)
  int saddle = -1;            // cloud index of the saddle it was traced from (-1: not from a saddle)
  double length = 0;
};

struct HomologyBasis {
  int genus = 0;
  MorseFunction morse;
  std::vector<Loop> loops;          // 2g loops
  std::vector<Cut> cuts;            // one per loop, same order
  std::vector<Points> forms;        // ω_j = ∇f_j of the periodic harmonic function across cut j
  std::vector<Eigen::VectorXd> functions;  // f_j itself (jump 1 across cut j): circle-valued, f_j mod 1
  Eigen::MatrixXd loop_periods;     // ∮_{γ_i} ω_j (line integrals; ≈ I_ij)
  Eigen::MatrixXi intersection;     // γ_i · γ_j: 2g × 2g, antisymmetric, unimodular
  Eigen::MatrixXi symplectic;       // rows: integer combinations of the loops forming a1, b1, a2, b2, ...
};

// The whole chain: Morse function → saddles → descending loops → cuts → periodic harmonic forms (with the
// given Laplacian and gradient, whose widest stencil the cut band must cover) → checks. Genus 0 gives no
// loops. Throws ps::Error on an inconsistent saddle count (from the Morse function), on a separatrix that
// does not reach the minimum, on a separating loop, on non-integer periods or dependent loops, and for a
// surface with boundary and genus > 0 (not supported yet).
HomologyBasis homology_basis(const pointcloud::Cloud& cloud, const Laplacian& laplacian,
                             const GradientOperator& gradient, const HomologyOptions& options = {});

// The cut along a closed loop: points within `band` of the polyline get the side of the loop they lie on
// (+1 to the left of the direction of travel seen from the outward normal, -1 to the right).
Cut cut_along(const pointcloud::Cloud& cloud, const Loop& loop, double band);

// The band half-width that covers every stencil of an operator using k nearest neighbours.
double cut_band(const pointcloud::Cloud& cloud, int k);

// Whether removing the edges of the k-neighbour graph that cross the cut leaves its two sides connected.
bool is_non_separating(const pointcloud::Cloud& cloud, const Cut& cut, int k);

// Neighbour pairs (k nearest) labelled -1 → +1 whose midpoint is farther than two spacings from the loop:
// false crossings where two strands of the loop run side by side within two band widths. 0 for a good cut.
int label_conflicts(const pointcloud::Cloud& cloud, const Loop& loop, const Cut& cut, int k);

// Algebraic number of crossings of `loop` through `cut` (from the minus to the plus side counts +1). For the
// cut of loop γ this is -(loop · γ).
int intersection_number(const Loop& loop, const Cut& cut);

// An integer change of basis C (rows) with C I Cᵀ = diag(J, ..., J), J = [[0, 1], [-1, 0]]: rows 2k, 2k+1
// are a_k, b_k. Throws ps::Error when I is not antisymmetric and unimodular.
Eigen::MatrixXi symplectic_basis(const Eigen::MatrixXi& intersection);

}  // namespace ps::param
