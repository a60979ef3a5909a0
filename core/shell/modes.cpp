#include "core/shell/modes.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

namespace {

// y = (K − σM)⁻¹ x restricted to G y = 0, as Spectra's shift-invert operator.
class ConstrainedShiftInvert {
 public:
  using Scalar = double;
  ConstrainedShiftInvert(const SparseMatrix& K, const SparseMatrix& M, ConstrainedSolver& solver)
      : K_(K), M_(M), solver_(solver) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    SparseMatrix A = K_;
    A -= sigma * M_;
    solver_.factorize(A, true, "modes");
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const Eigen::VectorXd> xin(x, rows());
    Eigen::Map<Eigen::VectorXd>(y, rows()) = solver_.solve(xin);
  }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  ConstrainedSolver& solver_;
};

}  // namespace

ModesResult natural_modes(const Assembler& as, const SparseMatrix& G, ConstraintMethod method, double penalty,
                          int count, bool lumped, double shift) {
  log::ScopedTimer timer("shell: natural modes", log::Level::verbose);
  const double t0 = log::now();
  const int n = as.dofs();
  const int free_dofs = n - int(G.rows());
  require(count >= 1, "modes: the number of modes must be at least 1");
  require(count < free_dofs - 1, "modes: asked for " + std::to_string(count) + " modes but the model has only " +
                                     std::to_string(free_dofs) + " free dofs");
  const SparseMatrix K = as.assemble(Eigen::VectorXd::Zero(n), 2).stiffness;
  const SparseMatrix M = as.mass(lumped);
  ConstrainedSolver solver;
  solver.set_method(method, penalty);
  solver.set_constraints(G);
  ConstrainedShiftInvert op(K, M, solver);
  Spectra::SparseSymMatProd<double> Bop(M);
  const int ncv = std::min(free_dofs - 1, std::max(2 * count + 1, 20));
  Spectra::SymGEigsShiftSolver<ConstrainedShiftInvert, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      eig(op, Bop, count, ncv, shift);
  eig.init();
  eig.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  require(eig.info() == Spectra::CompInfo::Successful,
          "modes: the eigen solver did not converge (" + std::to_string(count) + " modes requested)");
  Eigen::VectorXd lam = eig.eigenvalues();
  Eigen::MatrixXd vecs = eig.eigenvectors();
  std::vector<int> order(std::size_t(lam.size()));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lam[a] < lam[b]; });
  ModesResult r;
  r.shapes.resize(n, Eigen::Index(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double l = lam[order[k]];
    require(l > -1e-8 * std::abs(lam.maxCoeff()), "modes: a negative eigenvalue (the model is unstable or unconstrained)");
    const double w = std::sqrt(std::max(l, 0.0));
    r.omega.push_back(w);
    r.frequency.push_back(w / (2 * M_PI));
    r.shapes.col(Eigen::Index(k)) = vecs.col(order[k]);
  }
  r.seconds = log::now() - t0;
  return r;
}

}  // namespace ps::shell
