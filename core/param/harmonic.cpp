#include "core/param/harmonic.h"

#include <string>

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::param {

using SpMat = Eigen::SparseMatrix<double>;

struct HarmonicSolver::Impl {
  std::vector<int> free_index;   // per point: index in the free block, -1 if fixed or pinned
  std::vector<int> free_points;  // free block → point
  std::vector<int> bound;        // fixed then pinned points (the columns of L_FB)
  SpMat LFF, LFB;
  Eigen::CholmodDecomposition<SpMat, Eigen::Lower> cholmod;
  std::unique_ptr<Eigen::BiCGSTAB<SpMat, Eigen::DiagonalPreconditioner<double>>> bicgstab;
  HarmonicOptions options;
};

HarmonicSolver::~HarmonicSolver() = default;
HarmonicSolver::HarmonicSolver(HarmonicSolver&&) noexcept = default;
HarmonicSolver& HarmonicSolver::operator=(HarmonicSolver&&) noexcept = default;

HarmonicSolver::HarmonicSolver(const Laplacian& laplacian, std::vector<int> fixed, HarmonicOptions options)
    : impl_(std::make_unique<Impl>()), lap_(&laplacian), fixed_(std::move(fixed)) {
  log::ScopedTimer timer("harmonic factorization");
  const SpMat& L = laplacian.L;
  const int n = int(L.rows());
  require(n > 0 && L.cols() == n, "harmonic solver: empty or non-square Laplacian");
  require(options.solver == "cholmod" || options.solver == "bicgstab",
          "invalid solver '" + options.solver + "', expected one of: cholmod, bicgstab");
  impl_->options = options;
  std::vector<char> is_bound(std::size_t(n), 0);
  for (int f : fixed_) {
    require(f >= 0 && f < n, "harmonic solver: fixed point index " + std::to_string(f) + " out of range");
    require(!is_bound[std::size_t(f)], "harmonic solver: point " + std::to_string(f) + " is fixed twice");
    is_bound[std::size_t(f)] = 1;
  }
  // One pinned point per connected component without a fixed point (L is singular by constants there).
  int ncomp = 0;
  const std::vector<int> comp = components(L, &ncomp);
  std::vector<char> has_bound(std::size_t(ncomp), 0);
  for (int f : fixed_) has_bound[std::size_t(comp[std::size_t(f)])] = 1;
  for (int i = 0; i < n; ++i)
    if (!has_bound[std::size_t(comp[std::size_t(i)])]) {
      has_bound[std::size_t(comp[std::size_t(i)])] = 1;
      pinned_.push_back(i);
      is_bound[std::size_t(i)] = 1;
    }
  impl_->bound = fixed_;
  impl_->bound.insert(impl_->bound.end(), pinned_.begin(), pinned_.end());
  std::vector<int> bound_index(std::size_t(n), -1);
  for (std::size_t b = 0; b < impl_->bound.size(); ++b) bound_index[std::size_t(impl_->bound[b])] = int(b);
  impl_->free_index.assign(std::size_t(n), -1);
  for (int i = 0; i < n; ++i)
    if (!is_bound[std::size_t(i)]) {
      impl_->free_index[std::size_t(i)] = int(impl_->free_points.size());
      impl_->free_points.push_back(i);
    }
  const int nf = int(impl_->free_points.size());
  std::vector<Eigen::Triplet<double>> tff, tfb;
  tff.reserve(std::size_t(L.nonZeros()));
  for (int c = 0; c < L.outerSize(); ++c)
    for (SpMat::InnerIterator it(L, c); it; ++it) {
      const int fr = impl_->free_index[std::size_t(it.row())];
      if (fr < 0) continue;
      const int fc = impl_->free_index[std::size_t(it.col())];
      if (fc >= 0)
        tff.emplace_back(fr, fc, it.value());
      else
        tfb.emplace_back(fr, bound_index[std::size_t(it.col())], it.value());
    }
  impl_->LFF.resize(nf, nf);
  impl_->LFF.setFromTriplets(tff.begin(), tff.end());
  impl_->LFB.resize(nf, Eigen::Index(impl_->bound.size()));
  impl_->LFB.setFromTriplets(tfb.begin(), tfb.end());
  if (nf == 0) return;
  const double t0 = log::now();
  if (options.solver == "cholmod") {
    impl_->cholmod.compute(impl_->LFF);
    if (impl_->cholmod.info() != Eigen::Success)
      throw Error("harmonic solver: the Laplacian is not positive definite on the free points (" +
                  std::to_string(nf) + " of " + std::to_string(n) +
                  "); the sampling is probably non-manifold or too sparse: resample the cloud or change k");
  } else {
    impl_->bicgstab = std::make_unique<Eigen::BiCGSTAB<SpMat, Eigen::DiagonalPreconditioner<double>>>();
    impl_->bicgstab->setTolerance(options.tolerance);
    impl_->bicgstab->setMaxIterations(options.max_iterations);
    impl_->bicgstab->compute(impl_->LFF);
  }
  factor_seconds_ = log::now() - t0;
  timer.set_extra(options.solver + ", " + std::to_string(nf) + " unknowns");
}

Eigen::MatrixXd HarmonicSolver::solve_many(const Eigen::MatrixXd& fixed_values, const Eigen::MatrixXd& rhs) const {
  const int n = int(lap_->L.rows());
  const Eigen::Index cols = std::max(fixed_values.cols(), rhs.cols());
  require(cols > 0, "harmonic solver: nothing to solve");
  require(fixed_values.cols() == 0 || (fixed_values.rows() == Eigen::Index(fixed_.size()) && fixed_values.cols() == cols),
          "harmonic solver: " + std::to_string(fixed_values.rows()) + " fixed values for " +
              std::to_string(fixed_.size()) + " fixed points");
  require(rhs.cols() == 0 || (rhs.rows() == n && rhs.cols() == cols), "harmonic solver: right-hand side has the wrong size");
  const std::size_t nb = impl_->bound.size();
  Eigen::MatrixXd xb = Eigen::MatrixXd::Zero(Eigen::Index(nb), cols);
  if (fixed_values.cols()) xb.topRows(Eigen::Index(fixed_.size())) = fixed_values;
  const int nf = int(impl_->free_points.size());
  Eigen::MatrixXd bf = -(impl_->LFB * xb);
  if (rhs.cols())
    for (int a = 0; a < nf; ++a) bf.row(a) += rhs.row(impl_->free_points[std::size_t(a)]);
  Eigen::MatrixXd xf(nf, cols);
  if (nf > 0) {
    if (impl_->bicgstab) {
      last_iterations_ = 0;
      last_residual_ = 0;
      for (Eigen::Index c = 0; c < cols; ++c) {
        xf.col(c) = impl_->bicgstab->solve(bf.col(c));
        last_iterations_ = std::max(last_iterations_, int(impl_->bicgstab->iterations()));
        last_residual_ = std::max(last_residual_, impl_->bicgstab->error());
        if (impl_->bicgstab->info() != Eigen::Success)
          throw Error("harmonic solver: Bi-CGSTAB did not converge in " + std::to_string(impl_->bicgstab->iterations()) +
                      " iterations (residual " + std::to_string(impl_->bicgstab->error()) + "); use solver = \"cholmod\"");
      }
    } else {
      xf = impl_->cholmod.solve(bf);
      if (impl_->cholmod.info() != Eigen::Success) throw Error("harmonic solver: CHOLMOD solve failed");
    }
  }
  Eigen::MatrixXd f(n, cols);
  for (int a = 0; a < nf; ++a) f.row(impl_->free_points[std::size_t(a)]) = xf.row(a);
  for (std::size_t b = 0; b < nb; ++b) f.row(impl_->bound[b]) = xb.row(Eigen::Index(b));
  return f;
}

Eigen::VectorXd HarmonicSolver::solve(const Eigen::VectorXd& fixed_values, const Eigen::VectorXd& rhs) const {
  Eigen::MatrixXd fv = Eigen::MatrixXd::Zero(Eigen::Index(fixed_.size()), 1);
  if (fixed_values.size()) {
    require(fixed_values.size() == Eigen::Index(fixed_.size()),
            "harmonic solver: " + std::to_string(fixed_values.size()) + " fixed values for " +
                std::to_string(fixed_.size()) + " fixed points");
    fv.col(0) = fixed_values;
  }
  Eigen::MatrixXd r = rhs.size() ? Eigen::MatrixXd(rhs) : Eigen::MatrixXd(Eigen::MatrixXd::Zero(lap_->L.rows(), 1));
  return solve_many(fv, r).col(0);
}

Eigen::VectorXd HarmonicSolver::jump_rhs(const Cut& cut, double period) const {
  const SpMat& L = lap_->L;
  require(cut.side.size() == std::size_t(L.rows()), "harmonic solver: the cut labels " +
                                                        std::to_string(cut.side.size()) + " points, the cloud has " +
                                                        std::to_string(L.rows()));
  // Minimizing Σ w_ij (f_j - f_i - J_ij P)² gives (L f)_i = P Σ_j L_ij J_ij (L_ij = -w_ij).
  Eigen::VectorXd r = Eigen::VectorXd::Zero(L.rows());
  for (int c = 0; c < L.outerSize(); ++c)
    for (SpMat::InnerIterator it(L, c); it; ++it) {
      const int J = cut.jump(int(it.row()), int(it.col()));
      if (J) r[it.row()] += period * it.value() * J;
    }
  return r;
}

Eigen::VectorXd HarmonicSolver::solve_periodic(const Cut& cut, double period, const Eigen::VectorXd& fixed_values) const {
  Eigen::VectorXd fv = fixed_values;
  if (fv.size() == 0) fv = Eigen::VectorXd::Zero(Eigen::Index(fixed_.size()));
  return solve(fv, jump_rhs(cut, period));
}

}  // namespace ps::param
