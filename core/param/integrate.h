#pragma once
// Integration of a closed 1-form ω to a function θ with ∇θ = ω (paper §3.2 "map the surface to the plane
// by integration", §3.3 "Approximating integration").
//
// Two methods, measured against each other in docs/param.md:
// - integrate_tree: the paper's path sum θ(p_i) = θ(p_{i-1}) + ω(p_{i-1}) · (p_i - p_{i-1}) along a
//   spanning tree (shortest paths from a base point). Path dependent: errors accumulate along the paths
//   and neighbouring points on different branches disagree.
// - integrate_least_squares: min Σ_ij w_ij (θ_j - θ_i - η_ij - Σ_c J^c_ij p_c)² over the Laplacian's edges,
//   η_ij = ½(ω_i + ω_j) · (x_j - x_i) (midpoint rule), i.e. the Poisson problem L θ = div ω. Path
//   independent; one factorization (the pinned solver) for all components; the periods p_c of θ across
//   each cut are unknowns of the same least-squares problem (or prescribed).
//
// Jumps are edge matrices with L's pattern: J(i, j) = -J(j, i) ∈ {-1, 0, 1}; the smooth difference is
// θ_j - θ_i - J(i, j) · p (the convention of operators.h).
#include <optional>
#include <vector>

#include <Eigen/Sparse>

#include "core/common/types.h"
#include "core/param/cut.h"
#include "core/param/harmonic.h"
#include "core/param/operators.h"

namespace ps::param {

using EdgeJumps = Eigen::SparseMatrix<double>;

// J(i, j) = cut.jump(i, j) on L's off-diagonal pattern.
EdgeJumps jumps_from_cut(const Laplacian& lap, const Cut& cut);

// Path sum along the shortest-path tree from `root` over L's edges. parent (optional out): tree parent of
// each point (-1 for the root).
Eigen::VectorXd integrate_tree(const Laplacian& lap, const Points& x, const Points& omega, int root,
                               std::vector<int>* parent = nullptr);

// The edges where a tree integral disagrees with the local increment by about a period: the tree's cut
// locus. `periods` are candidate periods (e.g. ∮ ω along boundary loops); each non-tree edge gets the
// integer combination (entries -1, 0, 1, at most one per edge... or the sum of all) nearest to its
// disagreement. Returns one jump matrix per candidate period.
std::vector<EdgeJumps> jumps_from_tree(const Laplacian& lap, const Points& x, const Points& omega,
                                       const Eigen::VectorXd& theta_tree, const std::vector<double>& periods);

struct Integral {
  Eigen::VectorXd theta;
  std::vector<double> periods;   // p_c: the prescribed ones, or the least-squares estimates
  double rms_residual = 0;       // rms over edges of θ_j - θ_i - η_ij - Σ J p (model units of θ)
};

// solver: a HarmonicSolver on the same Laplacian with no fixed points (one pin per component).
// known[c]: the period across jumps[c] if prescribed, nullopt to estimate it.
Integral integrate_least_squares(const HarmonicSolver& solver, const Points& x, const Points& omega,
                                 const std::vector<EdgeJumps>& jumps = {},
                                 const std::vector<std::optional<double>>& known = {});

// Dirichlet energy Σ_edges w_ij (f_j - f_i - J_ij·period)² of a (multivalued) function on L's edges; for the
// robust Laplacian this is ∫|∇f|² dA. On the torus, the energy of the unit-period function is τ (docs/param.md).
double dirichlet_energy(const Laplacian& lap, const Eigen::VectorXd& f, const EdgeJumps* jumps = nullptr,
                        double period = 1);

// The harmonic conjugate on a surface whose boundaries carry Neumann conditions (genus 0 with b ≥ 2): θ is
// the combination Σ p_c g_c of the periodic harmonic functions g_c (jump 1 across cut c, eq. 1, one
// factorization for all) whose gradient best fits ω in the least-squares sense over the points (weights,
// e.g. the mass). The shape of θ then comes from the Laplacian alone; only the b - 1 periods are fitted.
// Far more accurate than integrating a noisy ω near small boundary loops (docs/param.md).
// magnitudes (optional): |p_c| known by other means (the discrete flux Σ_{i∈loop} (L θ1)_i of the conjugate
// function through the loop the cut starts from, exact for the cotan operator); the signs are the fit's or the
// given values' own, whichever leaves the smaller residual.
// Measured on a plate with two holes: the fitted periods come out 3 % low (ω is least accurate next to the
// boundary loops, where it is largest), the fluxes are right (distortion p95 1.10 → see docs/param.md).
Integral integrate_harmonic(const HarmonicSolver& solver, const GradientOperator& grad, const Points& omega,
                            const std::vector<Cut>& cuts, const Eigen::VectorXd& weights,
                            const std::vector<double>& magnitudes = {});

// Flux Σ_{i ∈ loop} (L f)_i of a function with Dirichlet values on the loop: ∮ ∂f/∂n ds for the cotan
// operator, i.e. the period of the conjugate function around the loop.
double discrete_flux(const Laplacian& lap, const Eigen::VectorXd& f, const std::vector<int>& loop);

// ∮ ω · dx along a closed ordered loop of points (midpoint rule).
double loop_integral(const std::vector<int>& loop, const Points& x, const Points& omega);

}  // namespace ps::param
