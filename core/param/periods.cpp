#include "core/param/periods.h"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/common/error.h"
#include "core/param/homology.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

double line_integral(const pointcloud::Cloud& cloud, const Loop& loop, const std::vector<Vec3>& field) {
  require(field.size() == cloud.size(), "line integral: one vector per cloud point expected");
  const Points& P = loop.points;
  const Points& normals = cloud.normals();
  double sum = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3& a = P[i];
    const Vec3& b = P[(i + 1) % P.size()];
    Vec3 mid = 0.5 * (a + b);
    Vec3 n = normals[std::size_t(cloud.nearest(mid))];
    sum += interpolate_field(cloud, field, mid, n, 8).dot(b - a);
  }
  return sum;
}

PeriodMatrix period_matrix(const pointcloud::Cloud& cloud, const HomologyBasis& basis) {
  const std::vector<Points>& forms = basis.forms;
  const int g2 = int(basis.loops.size());
  require(g2 > 0 && g2 % 2 == 0, "period matrix: needs the 2g loops of a closed surface of genus >= 1");
  require(int(forms.size()) == g2, "period matrix: " + std::to_string(forms.size()) + " forms for " +
                                       std::to_string(g2) + " loops");
  const Points& normals = cloud.normals();
  PeriodMatrix pm;
  pm.periods.resize(g2, g2);
  for (int j = 0; j < g2; ++j) {
    std::vector<Vec3> star(cloud.size());
    for (std::size_t p = 0; p < cloud.size(); ++p) star[p] = normals[p].cross(forms[std::size_t(j)][p]);
    for (int i = 0; i < g2; ++i)
      pm.periods(i, j) = {basis.loop_periods(i, j), line_integral(cloud, basis.loops[std::size_t(i)], star)};
  }
  const int g = g2 / 2;
  Eigen::MatrixXcd canon = basis.symplectic.cast<std::complex<double>>() * pm.periods;
  Eigen::MatrixXcd A(g, g2), B(g, g2);
  for (int k = 0; k < g; ++k) {
    A.row(k) = canon.row(2 * k);
    B.row(k) = canon.row(2 * k + 1);
  }
  // Holomorphic forms are a g-dimensional complex space: the 2g φ_j span it. K (2g × g) with A K = I
  // (least norm) combines them into the forms normalized on the a-cycles.
  Eigen::MatrixXcd AAh = A * A.adjoint();
  require(std::abs(AAh.determinant()) > 1e-12 * std::pow(AAh.norm(), g),
          "period matrix: the a-periods are degenerate (the forms do not span the holomorphic forms)");
  Eigen::MatrixXcd K = A.adjoint() * AAh.inverse();
  pm.omega = B * K;
  pm.asymmetry = (pm.omega - pm.omega.transpose()).norm() / pm.omega.norm();
  Eigen::MatrixXd im = pm.omega.imag();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (im + im.transpose()));
  pm.min_imaginary_eigenvalue = es.eigenvalues().minCoeff();
  return pm;
}

std::complex<double> reduce_modulus(std::complex<double> tau) {
  require(tau.imag() != 0 && std::isfinite(tau.real()) && std::isfinite(tau.imag()),
          "modulus: τ must be finite with a nonzero imaginary part");
  if (tau.imag() < 0) tau = std::conj(tau);  // the mirror torus: same lattice shape
  for (int it = 0; it < 100; ++it) {
    tau -= std::round(tau.real());
    if (std::abs(tau) < 1 - 1e-12) tau = -1.0 / tau;
    else break;
  }
  return tau;
}

}  // namespace ps::param
