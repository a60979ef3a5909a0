#pragma once
// Moving-least-squares shape functions on the parameter plane (paper §4.1, eq. 7–8; Belytschko, Lu,
// Gu 1994), with first and second θ-derivatives for the Kirchhoff–Love curvature (docs/shell.md).
//
//   φ_I(θ) = w_I(θ) pᵀ(θ) A⁻¹(θ) p(θ_I),   A(θ) = Σ_I w_I(θ) p(θ_I) p(θ_I)ᵀ
//
// evaluated with γ = A⁻¹p (one Cholesky factorization of A per point) and the derivative recursions
//   A γ,i = p,i − A,i γ ;  A γ,ij = p,ij − A,i γ,j − A,j γ,i − A,ij γ.
// The polynomial basis is shifted to the evaluation point and scaled by the support size, so A is
// well conditioned whatever the parameter units (exact: MLS with a complete basis does not depend on
// where the basis is centred). Weights are tensor products of a 1-D C² spline over square supports
// (paper §4.2: "square-shaped supporting region to ease numerical integration").
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"

namespace ps::shell {

// Complete polynomial basis of the given order: 3, 6 or 10 monomials in (θ1, θ2).
enum class Basis { linear = 1, quadratic = 2, cubic = 3 };
// 1-D weight profiles in r = |Δθ| / half-width (docs/shell.md); both are C² at r = 1.
enum class Weight { quartic_spline, cubic_spline };

int basis_size(Basis basis);               // m: 3, 6, 10
int basis_order(Basis basis);              // 1, 2, 3
// The support size η (in cells) measured to give every point enough well-spread nodes on a 2:1
// balanced quadtree (docs/shell.md, tests/shell/test_mls_basis.cpp: covering).
double default_eta(Basis basis);
// Gauss points per cell side that integrate the stiffness of that basis to within its discretization
// error (docs/shell.md "Defaults"): 3 (linear, quadratic), 4 (cubic).
int default_quadrature(Basis basis);
// "linear" | "quadratic" | "cubic"; ps::Error listing the choices otherwise.
Basis parse_basis(const std::string& name);
Weight parse_weight(const std::string& name);   // "quartic_spline" | "cubic_spline"
std::string to_string(Basis basis);
std::string to_string(Weight weight);

// The 1-D weight and its first two derivatives with respect to r (zero for r ≥ 1).
struct WeightValue {
  double w = 0, dw = 0, ddw = 0;
};
WeightValue spline_weight(Weight weight, double r);

// Shape function values at one parameter point: the nodes with φ_I ≠ 0 there, φ_I and its partial
// derivatives with respect to the parameters (θ1, θ2) of the evaluation point's patch. Entry k of every
// vector belongs to node nodes[k].
struct ShapeValues {
  std::vector<int> nodes;
  Eigen::VectorXd N, N1, N2, N11, N12, N22;

  int size() const { return int(nodes.size()); }
  // Σ_k N[k] values[nodes[k]] (and the same with a derivative vector): interpolation of nodal data.
  Vec3 interpolate(const std::vector<Vec3>& values) const { return combine(N, values); }
  Vec3 combine(const Eigen::VectorXd& coefficients, const std::vector<Vec3>& values) const {
    Vec3 s = Vec3::Zero();
    for (int k = 0; k < size(); ++k) s += coefficients[k] * values[std::size_t(nodes[k])];
    return s;
  }
};

// A node as seen from an evaluation point: its position and support expressed in the evaluation
// point's patch coordinates (a node reached through a seam has been mapped by the transition map).
// `to_node` is the orthogonal map from evaluation coordinates to the node's own patch coordinates,
// where its square support lives (identity, −identity or a quarter turn across seams).
struct SupportNode {
  int node = -1;
  Vec2 theta = Vec2::Zero();
  Vec2 half_width = Vec2::Ones();   // of the square support, in the node's own coordinates
  Eigen::Matrix2d to_node = Eigen::Matrix2d::Identity();
  bool mapped = false;               // false: to_node is the identity (the common case, faster)
  // Crack transparency (paper §4.3, Organ et al. 1996: d_I = s₀ + ρ_I (s_c/s̄_c)^γ): both normalized
  // distances r1, r2 of the tensor-product weight grow by `occlusion` (≥ 1: invisible), a function of the
  // evaluation point with θ-gradient and Hessian (evaluation coordinates). Set by a Visibility
  // (discretization.h); zero everywhere without cracks.
  bool occluded = false;
  double occlusion = 0;
  Vec2 occlusion_grad = Vec2::Zero();
  Eigen::Matrix2d occlusion_hess = Eigen::Matrix2d::Zero();
};

struct MlsOptions {
  Basis basis = Basis::quadratic;
  Weight weight = Weight::quartic_spline;
  // Reciprocal condition number (1-norm estimate, scaled basis) below which A counts as singular.
  double min_rcond = 1e-10;
};

struct MlsStatus {
  bool ok = true;
  double rcond = 1;
  int active = 0;            // nodes with nonzero weight
};

// φ and derivatives up to `derivatives` (0, 1 or 2) at θ from the candidate nodes (those with zero
// weight at θ are dropped from `out`). Returns ok = false (and leaves `out` unspecified) when fewer
// than m nodes are active or rcond(A) < min_rcond: the caller reports the point (ps::Error).
MlsStatus mls_shape(const MlsOptions& options, const Vec2& theta, const std::vector<SupportNode>& candidates,
                    ShapeValues& out, int derivatives = 2);

}  // namespace ps::shell
