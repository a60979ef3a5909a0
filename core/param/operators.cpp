#include "core/param/operators.h"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::param {

std::vector<char> same_sheet_neighbours(const pointcloud::Cloud& cloud, int k) {
  const std::size_t n = cloud.size();
  const pointcloud::Neighbours& nb = cloud.neighbours(k);
  const int link = std::min(k, 8);
  const Points& x = cloud.positions();
  const Points& nrm = cloud.normals();
  std::vector<char> keep(n * std::size_t(k), 1);
  std::vector<int> stamp(n, -1), stack;
  const double one_sheet_cos = std::cos(25 * M_PI / 180), step_cos = 0.5, flat_sin = 0.5;
  for (std::size_t i = 0; i < n; ++i) {
    const int* q = nb.of(i);
    bool simple = true;
    for (int a = 0; a < k && simple; ++a) {
      const Vec3 e = x[std::size_t(q[a])] - x[i];
      simple = std::abs(nrm[i].dot(nrm[std::size_t(q[a])])) >= one_sheet_cos && std::abs(e.dot(nrm[i])) <= flat_sin * e.norm();
    }
    if (simple) continue;
    // The k-ball of i reached through the link graph; stamp[p] == i marks the reached points.
    const double r = nb.dist_of(i)[k - 1] * (1 + 1e-9);
    stamp[i] = int(i);
    stack.assign(1, int(i));
    while (!stack.empty()) {
      const std::size_t p = std::size_t(stack.back());
      stack.pop_back();
      const int* l = nb.of(p);
      for (int b = 0; b < link; ++b) {
        const std::size_t m = std::size_t(l[b]);
        if (stamp[m] == int(i) || (x[m] - x[i]).norm() > r || std::abs(nrm[p].dot(nrm[m])) < step_cos) continue;
        stamp[m] = int(i);
        stack.push_back(int(m));
      }
    }
    int kept = 0;
    for (int a = 0; a < k; ++a) kept += keep[i * std::size_t(k) + std::size_t(a)] = stamp[std::size_t(q[a])] == int(i);
    // A point whose neighbours are not reached at all (its normal disagrees with all of them: a sampling
    // that is no surface at this scale, femur.off's vertex clusters at its tiny handles) keeps them all:
    // the topology stages then say what they found there instead of an operator failing.
    if (kept < std::max(3, k / 3))
      for (int a = 0; a < k; ++a) keep[i * std::size_t(k) + std::size_t(a)] = 1;
  }
  return keep;
}

GradientOperator::GradientOperator(const pointcloud::Cloud& cloud, int k, int order)
    : n_(cloud.size()), k_(k), order_(order) {
  require(order == 1 || order == 2, "gradient: order must be 1 or 2");
  require(k >= (order == 1 ? 3 : 8), "gradient: k must be at least " + std::to_string(order == 1 ? 3 : 8) +
                                         " for order " + std::to_string(order) + " (got " + std::to_string(k) + ")");
  require(cloud.size() > std::size_t(k), "gradient: the cloud has " + std::to_string(cloud.size()) +
                                             " points, fewer than k + 1 = " + std::to_string(k + 1));
  const pointcloud::Neighbours& nb = cloud.neighbours(k);
  index_ = nb.index;
  frames_ = cloud.frames();
  coef_.assign(n_ * std::size_t(k), Eigen::Vector2d::Zero());
  const Points& x = cloud.positions();
  std::vector<Eigen::Vector2d> d(static_cast<std::size_t>(k));
  std::vector<double> w(static_cast<std::size_t>(k));
  const std::vector<char> keep = same_sheet_neighbours(cloud, k);
  for (std::size_t i = 0; i < n_; ++i) {
    const int* ni = nb.of(i);
    const double* di = nb.dist_of(i);
    const pointcloud::Frame& f = frames_[i];
    // Wendland weight (1 - r)^4 (4r + 1), support a little past the k-th neighbour so it keeps a weight.
    const double h = 1.1 * di[k - 1] + 1e-300;
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    for (int a = 0; a < k; ++a) {
      const Vec3 e = x[std::size_t(ni[a])] - x[i];
      d[a] = Eigen::Vector2d(e.dot(f.t1), e.dot(f.t2));
      const double r = std::min(1.0, di[a] / h);
      w[a] = keep[i * std::size_t(k) + std::size_t(a)] ? std::pow(1 - r, 4) * (4 * r + 1) : 0.0;
      A += w[a] * d[a] * d[a].transpose();
    }
    // Relative conditioning of the 2×2 moment matrix: tiny when the neighbours lie on a line.
    const double tr = A.trace(), det = A.determinant();
    if (!(det > 1e-10 * tr * tr))
      throw Error("gradient: the neighbourhood of point " + std::to_string(i) +
                  " is degenerate (its " + std::to_string(k) +
                  " neighbours lie on a line in the tangent plane); use more neighbours or resample the cloud");
    auto linear_fit = [&] {
      const Eigen::Matrix2d Ainv = A.inverse();
      for (int a = 0; a < k; ++a) coef_[i * std::size_t(k) + a] = w[a] * (Ainv * d[a]);
    };
    if (order == 1) {
      linear_fit();
      continue;
    }
    // Quadratic fit in scaled coordinates (u, v)/h for conditioning; rows 0-1 of the solution are h·∇f.
    using Vec5 = Eigen::Matrix<double, 5, 1>;
    Eigen::Matrix<double, 5, 5> Q = Eigen::Matrix<double, 5, 5>::Zero();
    std::vector<Vec5> b(static_cast<std::size_t>(k));
    for (int a = 0; a < k; ++a) {
      const Eigen::Vector2d u = d[a] / h;
      b[a] << u[0], u[1], u[0] * u[0], u[0] * u[1], u[1] * u[1];
      Q += w[a] * b[a] * b[a].transpose();
    }
    Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(Q);
    if (!(ldlt.info() == Eigen::Success && ldlt.rcond() > 1e-9)) {
      // The neighbours span the plane but not the quadratics: they lie on two lines (scan lines, a mesh's
      // vertex columns on a flat wall: three_peaks.off, whose 16 neighbours of a wall corner sit on two
      // columns, so u and u² are the same column of the fit), or on a conic (the ring of a cone's apex,
      // mask_cone.off). The linear fit above is well posed there (its 2×2 moments passed the line test):
      // use it at this point, first order instead of second, rather than refuse the cloud.
      linear_fit();
      ++linear_points_;
      continue;
    }
    // Rows 0-1 of Q⁻¹ (Q is symmetric: its columns 0-1), then each coefficient is a 2×5 product.
    const Eigen::Matrix<double, 5, 2> R = ldlt.solve(Eigen::Matrix<double, 5, 2>::Identity());
    for (int a = 0; a < k; ++a) coef_[i * std::size_t(k) + a] = (w[a] / h) * (R.transpose() * b[a]);
  }
  if (linear_points_ > 0)
    log::detail("gradient: " + std::to_string(linear_points_) + " of " + std::to_string(n_) +
                " points use the linear fit (their " + std::to_string(k) +
                " neighbours cannot carry the quadratic terms: two lines or a conic)");
}

Vec3 GradientOperator::at(int i, const Eigen::VectorXd& f, const Cut* cut, double period) const {
  const int* nb = neighbours_of(i);
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  const double fi = f[i];
  for (int a = 0; a < k_; ++a) g += (unwrapped(f, i, nb[a], cut, period) - fi) * coef_[std::size_t(i) * k_ + a];
  const pointcloud::Frame& fr = frames_[std::size_t(i)];
  return g[0] * fr.t1 + g[1] * fr.t2;
}

Points GradientOperator::gradient(const Eigen::VectorXd& f, const Cut* cut, double period) const {
  require(std::size_t(f.size()) == n_, "gradient: the function has " + std::to_string(f.size()) +
                                           " values for " + std::to_string(n_) + " points");
  require(!cut || cut->side.size() == n_, "gradient: the cut labels a different number of points");
  Points g(n_);
  for (std::size_t i = 0; i < n_; ++i) g[i] = at(int(i), f, cut, period);
  return g;
}

Points hodge_star(const Points& normals, const Points& v) {
  require(normals.size() == v.size(), "hodge_star: normals and vectors differ in count");
  Points r(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) r[i] = normals[i].cross(v[i]);
  return r;
}

}  // namespace ps::param
