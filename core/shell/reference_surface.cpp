#include "core/shell/reference_surface.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

ReferenceFit fit_reference_surface(const Points& positions, const std::vector<ShapeValues>& shapes, int node_count) {
  log::ScopedTimer timer("shell: reference surface fit");
  const double t0 = log::now();
  require(positions.size() == shapes.size(), "shell: reference fit needs shape values at every cloud point");
  require(node_count > 0, "shell: reference fit without nodes");
  const int n = node_count;

  // Normal equations ΦᵀΦ X = Φᵀx with the sparse Φ_pI = φ_I(θ_p) (about 20 entries a row): forming
  // ΦᵀΦ by a sparse product is ~10× cheaper than summing per-point outer products.
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(n, 3);
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(n);
  std::size_t total = 0;
  for (const ShapeValues& s : shapes) total += std::size_t(s.size());
  triplets.reserve(total);
  for (std::size_t p = 0; p < shapes.size(); ++p) {
    const ShapeValues& s = shapes[p];
    const Eigen::RowVector3d x = positions[p].transpose();
    for (int a = 0; a < s.size(); ++a) {
      const int I = s.nodes[std::size_t(a)];
      require(I >= 0 && I < n, "shell: shape values name node " + std::to_string(I));
      rhs.row(I) += s.N[a] * x;
      mean.row(I) += std::abs(s.N[a]) * x;
      mass[I] += std::abs(s.N[a]);
      triplets.emplace_back(int(p), I, s.N[a]);
    }
  }
  Eigen::SparseMatrix<double> Phi(int(shapes.size()), n);
  Phi.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SparseMatrix<double> G = (Phi.transpose() * Phi).pruned();
  double diag = 0;
  for (int I = 0; I < n; ++I) {
    require(mass[I] > 0, "shell: node " + std::to_string(I) +
                             " influences no cloud point: the cloud is too sparse for this many nodes "
                             "(fewer nodes or a denser cloud)");
    diag += G.coeff(I, I);
    mean.row(I) /= mass[I];
  }
  // Tikhonov term toward the local mean: keeps the system definite where a node sees only a few points.
  const double mu = 1e-10 * diag / n;
  for (int I = 0; I < n; ++I) {
    G.coeffRef(I, I) += mu;
    rhs.row(I) += mu * mean.row(I);
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(G);
  require(solver.info() == Eigen::Success, "shell: the reference surface fit is singular");
  const Eigen::MatrixXd X = solver.solve(rhs);
  require(X.allFinite(), "shell: the reference surface fit produced non-finite positions");

  ReferenceFit fit;
  fit.nodal.resize(std::size_t(n));
  for (int I = 0; I < n; ++I) fit.nodal[std::size_t(I)] = X.row(I).transpose();
  Eigen::AlignedBox3d box;
  double sum = 0;
  for (std::size_t p = 0; p < shapes.size(); ++p) {
    box.extend(positions[p]);
    const double e = (shapes[p].interpolate(fit.nodal) - positions[p]).norm();
    sum += e * e;
    if (e > fit.report.max) {
      fit.report.max = e;
      fit.report.worst_point = int(p);
    }
  }
  fit.report.rms = std::sqrt(sum / double(std::max<std::size_t>(1, shapes.size())));
  const double diagonal = box.diagonal().norm();
  fit.report.relative_rms = diagonal > 0 ? fit.report.rms / diagonal : 0;
  fit.report.seconds = log::now() - t0;
  timer.set_extra("rms " + std::to_string(fit.report.rms) + ", max " + std::to_string(fit.report.max));
  return fit;
}

}  // namespace ps::shell
