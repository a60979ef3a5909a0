#include "core/param/harmonic.h"

#include <cstdint>
#include <cstring>
#include <string>

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::param {

using SpMat = Eigen::SparseMatrix<double>;

namespace {
// One factored free block: everything a solve needs, shareable between solvers on the same L and fixed set.
struct Factored {
  std::vector<int> free_index;   // per point: index in the free block, -1 if fixed or pinned
  std::vector<int> free_points;  // free block → point
  std::vector<int> bound;        // fixed then pinned points (the columns of L_FB)
  std::vector<int> pinned;
  SpMat LFF, LFB;                // LFF is kept only for Bi-CGSTAB (CHOLMOD holds its own factor)
  Eigen::CholmodDecomposition<SpMat, Eigen::Lower> cholmod;
  std::unique_ptr<Eigen::BiCGSTAB<SpMat, Eigen::DiagonalPreconditioner<double>>> bicgstab;
  double seconds = 0;
};

// A hash of L's pattern and values (64-bit words, multiply-xorshift): tells a copy of L that was changed
// afterwards from the operator a cached factor was made for.
std::uint64_t matrix_hash(const SpMat& L) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull ^ std::uint64_t(L.rows());
  auto mix = [&h](std::uint64_t w) {
    h ^= w + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xFF51AFD7ED558CCDull;
  };
  for (int c = 0; c < L.outerSize(); ++c)
    for (SpMat::InnerIterator it(L, c); it; ++it) {
      std::uint64_t v;
      const double x = it.value();
      std::memcpy(&v, &x, sizeof v);
      mix(v);
      mix(std::uint64_t(it.row()) << 32 | std::uint64_t(c));
    }
  return h;
}
}  // namespace

// Factorizations kept with a Laplacian (laplacian.h): the two most recent (fixed set, L) pairs.
struct HarmonicFactorCache {
  struct Entry {
    std::uint64_t hash;
    std::vector<int> fixed;
    std::shared_ptr<const Factored> factored;
  };
  std::vector<Entry> entries;
  static constexpr std::size_t capacity = 2;
};

struct HarmonicSolver::Impl {
  std::shared_ptr<const Factored> f;
  HarmonicOptions options;
};

HarmonicSolver::~HarmonicSolver() = default;
HarmonicSolver::HarmonicSolver(HarmonicSolver&&) noexcept = default;
HarmonicSolver& HarmonicSolver::operator=(HarmonicSolver&&) noexcept = default;

namespace {
std::shared_ptr<const Factored> factor(const SpMat& L, const std::vector<int>& fixed, const HarmonicOptions& options) {
  const int n = int(L.rows());
  auto F = std::make_shared<Factored>();
  std::vector<char> is_bound(std::size_t(n), 0);
  for (int f : fixed) {
    require(f >= 0 && f < n, "harmonic solver: fixed point index " + std::to_string(f) + " out of range");
    require(!is_bound[std::size_t(f)], "harmonic solver: point " + std::to_string(f) + " is fixed twice");
    is_bound[std::size_t(f)] = 1;
  }
  // One pinned point per connected component without a fixed point (L is singular by constants there).
  int ncomp = 0;
  const std::vector<int> comp = components(L, &ncomp);
  std::vector<char> has_bound(std::size_t(ncomp), 0);
  for (int f : fixed) has_bound[std::size_t(comp[std::size_t(f)])] = 1;
  for (int i = 0; i < n; ++i)
    if (!has_bound[std::size_t(comp[std::size_t(i)])]) {
      has_bound[std::size_t(comp[std::size_t(i)])] = 1;
      F->pinned.push_back(i);
      is_bound[std::size_t(i)] = 1;
    }
  F->bound = fixed;
  F->bound.insert(F->bound.end(), F->pinned.begin(), F->pinned.end());
  std::vector<int> bound_index(std::size_t(n), -1);
  for (std::size_t b = 0; b < F->bound.size(); ++b) bound_index[std::size_t(F->bound[b])] = int(b);
  F->free_index.assign(std::size_t(n), -1);
  for (int i = 0; i < n; ++i)
    if (!is_bound[std::size_t(i)]) {
      F->free_index[std::size_t(i)] = int(F->free_points.size());
      F->free_points.push_back(i);
    }
  const int nf = int(F->free_points.size());
  std::vector<Eigen::Triplet<double>> tff, tfb;
  tff.reserve(std::size_t(L.nonZeros()));
  for (int c = 0; c < L.outerSize(); ++c)
    for (SpMat::InnerIterator it(L, c); it; ++it) {
      const int fr = F->free_index[std::size_t(it.row())];
      if (fr < 0) continue;
      const int fc = F->free_index[std::size_t(it.col())];
      if (fc >= 0)
        tff.emplace_back(fr, fc, it.value());
      else
        tfb.emplace_back(fr, bound_index[std::size_t(it.col())], it.value());
    }
  F->LFF.resize(nf, nf);
  F->LFF.setFromTriplets(tff.begin(), tff.end());
  F->LFB.resize(nf, Eigen::Index(F->bound.size()));
  F->LFB.setFromTriplets(tfb.begin(), tfb.end());
  if (nf == 0) return F;
  const double t0 = log::now();
  if (options.solver == "cholmod") {
    F->cholmod.compute(F->LFF);
    if (F->cholmod.info() != Eigen::Success)
      throw Error("harmonic solver: the Laplacian is not positive definite on the free points (" +
                  std::to_string(nf) + " of " + std::to_string(n) +
                  "); the sampling is probably non-manifold or too sparse: resample the cloud or change k");
    F->LFF = SpMat();  // CHOLMOD keeps its own copy of what it needs
  } else {
    F->bicgstab = std::make_unique<Eigen::BiCGSTAB<SpMat, Eigen::DiagonalPreconditioner<double>>>();
    F->bicgstab->setTolerance(options.tolerance);
    F->bicgstab->setMaxIterations(options.max_iterations);
    F->bicgstab->compute(F->LFF);
  }
  F->seconds = log::now() - t0;
  return F;
}
}  // namespace

HarmonicSolver::HarmonicSolver(const Laplacian& laplacian, std::vector<int> fixed, HarmonicOptions options)
    : impl_(std::make_unique<Impl>()), lap_(&laplacian), fixed_(std::move(fixed)) {
  log::ScopedTimer timer("harmonic factorization");
  const SpMat& L = laplacian.L;
  const int n = int(L.rows());
  require(n > 0 && L.cols() == n, "harmonic solver: empty or non-square Laplacian");
  require(options.solver == "cholmod" || options.solver == "bicgstab",
          "invalid solver '" + options.solver + "', expected one of: cholmod, bicgstab");
  impl_->options = options;
  // CHOLMOD factors are reused from the Laplacian's cache (same L, same fixed set); Bi-CGSTAB, being the
  // measured baseline, always starts afresh.
  const bool cache = options.solver == "cholmod";
  const std::uint64_t hash = cache ? matrix_hash(L) : 0;
  if (cache && laplacian.factors)
    for (const auto& e : laplacian.factors->entries)
      if (e.hash == hash && e.fixed == fixed_) impl_->f = e.factored;
  const bool reused = impl_->f != nullptr;
  if (!reused) {
    impl_->f = factor(L, fixed_, options);
    if (cache) {
      if (!laplacian.factors) laplacian.factors = std::make_shared<HarmonicFactorCache>();
      auto& entries = laplacian.factors->entries;
      entries.push_back({hash, fixed_, impl_->f});
      if (entries.size() > HarmonicFactorCache::capacity) entries.erase(entries.begin());
    }
  }
  reused_ = reused;
  pinned_ = impl_->f->pinned;
  factor_seconds_ = reused ? 0 : impl_->f->seconds;
  timer.set_extra(options.solver + ", " + std::to_string(impl_->f->free_points.size()) + " unknowns" +
                  (reused ? ", factor reused" : ""));
}

Eigen::MatrixXd HarmonicSolver::solve_many(const Eigen::MatrixXd& fixed_values, const Eigen::MatrixXd& rhs) const {
  const int n = int(lap_->L.rows());
  const Eigen::Index cols = std::max(fixed_values.cols(), rhs.cols());
  require(cols > 0, "harmonic solver: nothing to solve");
  require(fixed_values.cols() == 0 || (fixed_values.rows() == Eigen::Index(fixed_.size()) && fixed_values.cols() == cols),
          "harmonic solver: " + std::to_string(fixed_values.rows()) + " fixed values for " +
              std::to_string(fixed_.size()) + " fixed points");
  require(rhs.cols() == 0 || (rhs.rows() == n && rhs.cols() == cols), "harmonic solver: right-hand side has the wrong size");
  const std::size_t nb = impl_->f->bound.size();
  Eigen::MatrixXd xb = Eigen::MatrixXd::Zero(Eigen::Index(nb), cols);
  if (fixed_values.cols()) xb.topRows(Eigen::Index(fixed_.size())) = fixed_values;
  const int nf = int(impl_->f->free_points.size());
  Eigen::MatrixXd bf = -(impl_->f->LFB * xb);
  if (rhs.cols())
    for (int a = 0; a < nf; ++a) bf.row(a) += rhs.row(impl_->f->free_points[std::size_t(a)]);
  Eigen::MatrixXd xf(nf, cols);
  if (nf > 0) {
    if (impl_->f->bicgstab) {
      last_iterations_ = 0;
      last_residual_ = 0;
      for (Eigen::Index c = 0; c < cols; ++c) {
        xf.col(c) = impl_->f->bicgstab->solve(bf.col(c));
        last_iterations_ = std::max(last_iterations_, int(impl_->f->bicgstab->iterations()));
        last_residual_ = std::max(last_residual_, impl_->f->bicgstab->error());
        if (impl_->f->bicgstab->info() != Eigen::Success)
          throw Error("harmonic solver: Bi-CGSTAB did not converge in " + std::to_string(impl_->f->bicgstab->iterations()) +
                      " iterations (residual " + std::to_string(impl_->f->bicgstab->error()) + "); use solver = \"cholmod\"");
      }
    } else {
      xf = impl_->f->cholmod.solve(bf);
      if (impl_->f->cholmod.info() != Eigen::Success) throw Error("harmonic solver: CHOLMOD solve failed");
    }
  }
  Eigen::MatrixXd f(n, cols);
  for (int a = 0; a < nf; ++a) f.row(impl_->f->free_points[std::size_t(a)]) = xf.row(a);
  for (std::size_t b = 0; b < nb; ++b) f.row(impl_->f->bound[b]) = xb.row(Eigen::Index(b));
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
