#pragma once
// Linear solves A x = b subject to G x = 0 (the reduced constraint rows of constraints.h).
//
// - lagrange (default, the paper's): the KKT system [[A, s Gᵀ], [s G, 0]] [x; λ/s] = [b; 0], indefinite,
//   factored by UMFPACK (Eigen's UmfPackSupport). s = mean |diag A| balances the two blocks.
// - penalty: (A + α GᵀG) x = b with α = penalty · max|diag A|; SPD for a symmetric A (CHOLMOD), error
//   O(1/α) in the constraints (docs/shell.md measures it against the multipliers).
//
// The factorization is kept: a linear model with a fixed time step factors once and only
// back-substitutes per frame (math-notes §5).
#include <Eigen/Sparse>
#include <memory>
#include <string>

namespace ps::shell {

enum class ConstraintMethod { lagrange, penalty };
ConstraintMethod parse_constraint_method(const std::string& name);  // "lagrange" | "penalty"

class ConstrainedSolver {
 public:
  ConstrainedSolver();
  ~ConstrainedSolver();
  ConstrainedSolver(ConstrainedSolver&&) noexcept;
  ConstrainedSolver& operator=(ConstrainedSolver&&) noexcept;

  void set_method(ConstraintMethod m, double penalty = 1e8);
  void set_constraints(const Eigen::SparseMatrix<double>& G);
  // Factors A (dofs × dofs). `symmetric` allows CHOLMOD in penalty mode. Throws ps::Error `what: ...` if
  // the system is singular (an unconstrained rigid motion, a degenerate model).
  void factorize(const Eigen::SparseMatrix<double>& A, bool symmetric, const std::string& what);
  // x with G x = 0; the multipliers (constraint reactions, one per row of G) are kept in `multipliers()`.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  const Eigen::VectorXd& multipliers() const { return lambda_; }
  const Eigen::SparseMatrix<double>& G() const { return G_; }
  bool factored() const { return factored_; }
  double factor_seconds() const { return factor_seconds_; }
  mutable double solve_seconds = 0;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ConstraintMethod method_ = ConstraintMethod::lagrange;
  double penalty_ = 1e8, scale_ = 1, alpha_ = 0;
  Eigen::SparseMatrix<double> G_;
  mutable Eigen::VectorXd lambda_;
  bool factored_ = false;
  double factor_seconds_ = 0;
  std::string what_;
};

}  // namespace ps::shell
