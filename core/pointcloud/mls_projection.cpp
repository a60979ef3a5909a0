#include "core/pointcloud/mls_projection.h"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/common/error.h"
#include "core/pointcloud/cloud.h"

namespace ps::pointcloud {

MlsProjector::MlsProjector(const Cloud& cloud, MlsOptions options) : cloud_(cloud), options_(options) {
  require(options_.k >= 6, "MLS projection needs k >= 6 samples per fit (got " + std::to_string(options_.k) + ")");
  require(options_.degree == 1 || options_.degree == 2, "MLS projection degree must be 1 or 2");
  require(options_.width > 0, "MLS projection width must be positive");
  require(cloud_.size() >= std::size_t(options_.k),
          "MLS projection: the cloud has " + std::to_string(cloud_.size()) + " points, fewer than k = " +
              std::to_string(options_.k));
  cloud_.tree();
  cloud_.normals();
  spacing_ = cloud_.spacing();
  h_ = options_.width * spacing_;
}

MlsPoint MlsProjector::project(const Vec3& x) const {
  require(x.allFinite(), "MLS projection of a non-finite point");
  const KdTree& tree = cloud_.tree();
  const Points& pts = cloud_.positions();
  const Points& normals = cloud_.normals();
  const int k = options_.k;
  const double inv_h2 = 1.0 / (h_ * h_);

  MlsPoint out;
  Vec3 y = x;  // current estimate of the surface point: the centre of the weights
  std::vector<double> d2;
  std::vector<double> w(static_cast<std::size_t>(k));
  for (int it = 0; it < options_.max_iterations; ++it) {
    std::vector<int> nb = tree.knn(y, k, &d2);
    // Weights relative to the nearest sample so that a point far off the surface does not underflow.
    double wsum = 0;
    Vec3 c = Vec3::Zero(), navg = Vec3::Zero();
    for (int j = 0; j < k; ++j) {
      w[j] = std::exp(-(d2[j] - d2[0]) * inv_h2);
      wsum += w[j];
      c += w[j] * pts[nb[j]];
      navg += w[j] * normals[nb[j]];
    }
    c /= wsum;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j = 0; j < k; ++j) {
      Vec3 d = pts[nb[j]] - c;
      cov += w[j] * d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Vec3 n = es.eigenvectors().col(0);
    if (es.eigenvalues()(1) <= 1e-12 * es.eigenvalues()(2))
      throw Error("MLS projection: the samples near (" + std::to_string(y.x()) + ", " + std::to_string(y.y()) +
                  ", " + std::to_string(y.z()) + ") are collinear; the cloud is too sparse here for k = " +
                  std::to_string(k));
    if (n.dot(navg) < 0) n = -n;
    Frame f = frame_from_normal(n);

    // Foot of x on the reference plane; the polynomial is centred there and scaled by h for conditioning.
    const double ux = (x - c).dot(f.t1), vx = (x - c).dot(f.t2);
    const int m = options_.degree == 2 ? 6 : 3;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
    Eigen::VectorXd basis(m);
    for (int j = 0; j < k; ++j) {
      Vec3 d = pts[nb[j]] - c;
      double u = (d.dot(f.t1) - ux) / h_, v = (d.dot(f.t2) - vx) / h_, z = d.dot(n);
      basis(0) = 1;
      basis(1) = u;
      basis(2) = v;
      if (m == 6) {
        basis(3) = u * u;
        basis(4) = u * v;
        basis(5) = v * v;
      }
      a.noalias() += w[j] * basis * basis.transpose();
      rhs.noalias() += w[j] * z * basis;
    }
    Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
    Eigen::VectorXd coef;
    if (ldlt.info() == Eigen::Success && ldlt.rcond() > 1e-10) {
      coef = ldlt.solve(rhs);
    } else {
      // The samples do not determine a quadratic (too few spread around the foot): fall back to the plane.
      coef = Eigen::VectorXd::Zero(m);
    }
    Vec3 ynew = c + ux * f.t1 + vx * f.t2 + coef(0) * n;
    out.normal = (n - (coef(1) / h_) * f.t1 - (coef(2) / h_) * f.t2).normalized();
    out.iterations = it + 1;
    double moved = (ynew - y).norm();
    y = ynew;
    if (it > 0 && moved < options_.tolerance * spacing_) break;
  }
  out.position = y;
  out.nearest = tree.nearest(y);
  return out;
}

}  // namespace ps::pointcloud
