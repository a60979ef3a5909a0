#include "core/shell/constrained_solver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <cmath>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

ConstraintMethod parse_constraint_method(const std::string& name) {
  if (name == "lagrange") return ConstraintMethod::lagrange;
  if (name == "penalty") return ConstraintMethod::penalty;
  throw Error("invalid constraints '" + name + "', expected one of: lagrange, penalty");
}

struct ConstrainedSolver::Impl {
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> chol;
  bool use_chol = false;
  Eigen::SparseMatrix<double> matrix;  // what was factored (KKT or penalized), for residual checks
  int n = 0;
};

ConstrainedSolver::ConstrainedSolver() : impl_(std::make_unique<Impl>()) {}
ConstrainedSolver::~ConstrainedSolver() = default;
ConstrainedSolver::ConstrainedSolver(ConstrainedSolver&&) noexcept = default;
ConstrainedSolver& ConstrainedSolver::operator=(ConstrainedSolver&&) noexcept = default;

void ConstrainedSolver::set_method(ConstraintMethod m, double penalty) {
  require(penalty > 0, "penalty factor must be positive");
  method_ = m;
  penalty_ = penalty;
  factored_ = false;
}

void ConstrainedSolver::set_constraints(const Eigen::SparseMatrix<double>& G) {
  G_ = G;
  factored_ = false;
}

void ConstrainedSolver::factorize(const Eigen::SparseMatrix<double>& A, bool symmetric, const std::string& what) {
  const double t0 = log::now();
  what_ = what;
  const int n = int(A.rows());
  require(A.cols() == n, what + ": system matrix is not square");
  require(G_.rows() == 0 || G_.cols() == n, what + ": constraints do not match the system size");
  impl_->n = n;
  double maxdiag = 0, sumdiag = 0;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(A.coeff(i, i));
    maxdiag = std::max(maxdiag, d);
    sumdiag += d;
  }
  require(std::isfinite(sumdiag), what + ": the system matrix is not finite (the model has diverged)");
  require(maxdiag > 0, what + ": the system matrix is zero");
  scale_ = sumdiag / n;
  const int m = int(G_.rows());
  if (method_ == ConstraintMethod::penalty || m == 0) {
    impl_->matrix = A;
    alpha_ = penalty_ * maxdiag;
    if (m > 0) impl_->matrix += alpha_ * Eigen::SparseMatrix<double>(G_.transpose() * G_);
    impl_->use_chol = symmetric;
    if (symmetric) {
      impl_->chol.compute(impl_->matrix);
      if (impl_->chol.info() != Eigen::Success)
        throw Error(what + ": the system is singular or not positive definite (is every rigid motion constrained?)");
    } else {
      impl_->lu.compute(impl_->matrix);
      if (impl_->lu.info() != Eigen::Success)
        throw Error(what + ": the system is singular (is every rigid motion constrained?)");
    }
  } else {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(std::size_t(A.nonZeros() + 2 * G_.nonZeros()));
    for (int k = 0; k < A.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) t.emplace_back(int(it.row()), int(it.col()), it.value());
    for (int k = 0; k < G_.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(G_, k); it; ++it) {
        t.emplace_back(n + int(it.row()), int(it.col()), scale_ * it.value());
        t.emplace_back(int(it.col()), n + int(it.row()), scale_ * it.value());
      }
    impl_->matrix.resize(n + m, n + m);
    impl_->matrix.setFromTriplets(t.begin(), t.end());
    impl_->use_chol = false;
    impl_->lu.compute(impl_->matrix);
    if (impl_->lu.info() != Eigen::Success)
      throw Error(what + ": the constrained (KKT) system is singular (is every rigid motion constrained?)");
  }
  factored_ = true;
  factor_seconds_ = log::now() - t0;
}

Eigen::VectorXd ConstrainedSolver::solve(const Eigen::VectorXd& b) const {
  require(factored_, what_ + ": solve before factorize");
  const double t0 = log::now();
  const int n = impl_->n, m = int(G_.rows());
  Eigen::VectorXd x;
  if (method_ == ConstraintMethod::penalty || m == 0) {
    x = impl_->use_chol ? Eigen::VectorXd(impl_->chol.solve(b)) : Eigen::VectorXd(impl_->lu.solve(b));
    // Penalty reactions: λ = α G x (the constraint force the springs exert).
    lambda_ = m > 0 ? Eigen::VectorXd(alpha_ * (G_ * x)) : Eigen::VectorXd();
  } else {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
    rhs.head(n) = b;
    const Eigen::VectorXd y = impl_->lu.solve(rhs);
    x = y.head(n);
    lambda_ = scale_ * y.tail(m);
  }
  if (!x.allFinite()) throw Error(what_ + ": the solution is not finite (singular system)");
  // A singular matrix can factor "successfully" in floating point; check the solve did what it says.
  const double bn = b.norm();
  if (bn > 0) {
    Eigen::VectorXd full(impl_->matrix.rows());
    full.head(n) = x;
    if (full.size() > n) full.tail(m) = lambda_ / scale_;  // KKT unknowns are λ/s
    Eigen::VectorXd r = impl_->matrix * full;
    r.head(n) -= b;
    if (r.norm() > 1e-4 * bn)
      throw Error(what_ + ": the linear system is singular or badly conditioned (relative residual " +
                  std::to_string(r.norm() / bn) + "); is every rigid motion constrained?");
  }
  solve_seconds += log::now() - t0;
  return x;
}

}  // namespace ps::shell
