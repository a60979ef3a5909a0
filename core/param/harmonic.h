#pragma once
// Harmonic functions on the point cloud (paper §3.2 step 4, eq. 1): L f = 0 at the free points with
// Dirichlet values on a fixed set (boundary loops τ⁺ = 1, other boundaries 0), and/or a prescribed jump
// across a Cut (the surface cut open along a homology loop τ: f = 1 on τ⁺, 0 on τ⁻, i.e. f is multivalued
// with period 1 around loops crossing τ).
//
// The paper used Bi-CGSTAB on the umbrella operator. Here the free block L_FF (SPD once every connected
// component has a fixed or pinned point) is factored once with CHOLMOD and the factorization is reused
// for every right-hand side: all b - 1 boundary problems share one fixed set, both periodic problems of a
// torus share one pin. Bi-CGSTAB (Eigen, diagonal preconditioner) stays available to measure against.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/param/cut.h"
#include "core/param/laplacian.h"

namespace ps::param {

struct HarmonicOptions {
  std::string solver = "cholmod";  // "cholmod" (factor once) | "bicgstab" (the paper's, iterative)
  double tolerance = 1e-10;        // bicgstab: relative residual
  int max_iterations = 20000;      // bicgstab
};

class HarmonicSolver {
 public:
  // fixed: point indices whose values are prescribed (Dirichlet). Every connected component of L without a
  // fixed point gets one pinned point (value 0) so the system is nonsingular; pinned() lists them.
  // Throws ps::Error if the factorization fails (L not PSD on the free block: a non-manifold sampling).
  HarmonicSolver(const Laplacian& laplacian, std::vector<int> fixed, HarmonicOptions options = {});
  ~HarmonicSolver();
  HarmonicSolver(HarmonicSolver&&) noexcept;
  HarmonicSolver& operator=(HarmonicSolver&&) noexcept;

  // Solves L f = rhs on the free points, f = fixed_values on fixed() (same order), f = 0 on pinned().
  // rhs may be empty (zero). Returns f at every point.
  Eigen::VectorXd solve(const Eigen::VectorXd& fixed_values, const Eigen::VectorXd& rhs = {}) const;
  // Same, for several right-hand sides at once (columns); one factorization.
  Eigen::MatrixXd solve_many(const Eigen::MatrixXd& fixed_values, const Eigen::MatrixXd& rhs) const;

  // The right-hand side that makes f jump by `period` across the cut (see operators.h for the sign
  // convention): the minimizer of Σ_ij w_ij (f_j - f_i - jump(i,j)·period)² solves L f = jump_rhs.
  Eigen::VectorXd jump_rhs(const Cut& cut, double period = 1) const;
  // Periodic harmonic function: jump `period` across the cut, fixed values on fixed() (may be empty).
  Eigen::VectorXd solve_periodic(const Cut& cut, double period = 1, const Eigen::VectorXd& fixed_values = {}) const;

  const std::vector<int>& fixed() const { return fixed_; }
  const std::vector<int>& pinned() const { return pinned_; }
  const Laplacian& laplacian() const { return *lap_; }
  double factor_seconds() const { return factor_seconds_; }
  // True when the factorization came from the Laplacian's cache (same L, same fixed set; laplacian.h).
  bool reused_factor() const { return reused_; }
  // Bi-CGSTAB: iterations and relative residual of the last solve (0 for cholmod).
  int last_iterations() const { return last_iterations_; }
  double last_residual() const { return last_residual_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const Laplacian* lap_ = nullptr;
  std::vector<int> fixed_, pinned_;
  double factor_seconds_ = 0;
  bool reused_ = false;
  mutable int last_iterations_ = 0;
  mutable double last_residual_ = 0;
};

}  // namespace ps::param
