#include "core/pointcloud/normals.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/common/error.h"
#include "core/common/progress.h"

namespace ps::pointcloud {

// Written here rather than through CGAL's pca/jet_estimate_normals + mst_orient_normals: those build
// their own search structures (CGAL 5.5, measured on bunny00: 1.5 s for jet normals; this file with the
// cloud's cached kNN: see docs/pointcloud.md) and leave points of a second component unoriented.

namespace {

// Plane fit: the eigenvector of the smallest eigenvalue of the neighbourhood's covariance.
Vec3 pca_normal(const Points& pts, std::size_t i, const int* nb, int k) {
  Vec3 mean = pts[i];
  for (int j = 0; j < k; ++j) mean += pts[std::size_t(nb[j])];
  mean /= double(k + 1);
  Eigen::Matrix3d cov = (pts[i] - mean) * (pts[i] - mean).transpose();
  for (int j = 0; j < k; ++j) {
    Vec3 d = pts[std::size_t(nb[j])] - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);
  return es.eigenvectors().col(0);
}

// Jet fit (Cazals & Pouget): height function z = c0 + c1 x + c2 y + c3 x² + c4 xy + c5 y² over the PCA
// frame at the point, least squares over the neighbours; the normal of the fitted quadric at the point.
// Exact to second order where the plane fit is exact to first.
Vec3 jet_normal(const Points& pts, std::size_t i, const int* nb, int k) {
  Vec3 n0 = pca_normal(pts, i, nb, k);
  Vec3 a = std::abs(n0.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  Vec3 t1 = (a - a.dot(n0) * n0).normalized(), t2 = n0.cross(t1);
  // Scale by the neighbourhood radius for conditioning.
  double h = 0;
  for (int j = 0; j < k; ++j) h = std::max(h, (pts[std::size_t(nb[j])] - pts[i]).norm());
  if (h <= 0) return n0;
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  auto add = [&](const Vec3& d) {
    double x = d.dot(t1) / h, y = d.dot(t2) / h, z = d.dot(n0) / h;
    Eigen::Matrix<double, 6, 1> m;
    m << 1, x, y, x * x, x * y, y * y;
    A += m * m.transpose();
    b += z * m;
  };
  add(Vec3::Zero());
  for (int j = 0; j < k; ++j) add(pts[std::size_t(nb[j])] - pts[i]);
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return n0;  // degenerate: keep the plane fit
  Eigen::Matrix<double, 6, 1> c = ldlt.solve(b);
  Vec3 n = -c[1] * t1 - c[2] * t2 + n0;
  return n.normalized();
}

// Consistent orientation by propagation along a minimum spanning tree of the symmetric kNN graph with
// weights 1 - |n_i · n_j| (Hoppe et al. 1992): flips travel along the smoothest paths first. Each
// connected component starts from its highest point, whose normal is made to point up (+z): outward
// on a closed surface.
void orient(const Points& pts, const Neighbours& nb, Points& normals) {
  const std::size_t n = pts.size();
  std::vector<std::vector<int>> adj(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < nb.k; ++j) {
      int q = nb.of(i)[j];
      adj[i].push_back(q);
      adj[std::size_t(q)].push_back(int(i));
    }
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return pts[std::size_t(a)].z() > pts[std::size_t(b)].z(); });
  std::vector<char> done(n, 0);
  using Item = std::pair<double, std::pair<int, int>>;  // (weight, (point, parent))
  for (int seed : order) {
    if (done[std::size_t(seed)]) continue;
    if (normals[std::size_t(seed)].z() < 0) normals[std::size_t(seed)] = -normals[std::size_t(seed)];
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    heap.push({0.0, {seed, -1}});
    while (!heap.empty()) {
      auto [w, pp] = heap.top();
      heap.pop();
      auto [p, parent] = pp;
      if (done[std::size_t(p)]) continue;
      done[std::size_t(p)] = 1;
      if (parent >= 0 && normals[std::size_t(p)].dot(normals[std::size_t(parent)]) < 0)
        normals[std::size_t(p)] = -normals[std::size_t(p)];
      for (int q : adj[std::size_t(p)])
        if (!done[std::size_t(q)])
          heap.push({1.0 - std::abs(normals[std::size_t(p)].dot(normals[std::size_t(q)])), {q, p}});
    }
  }
}

}  // namespace

Points estimate_normals(const Points& points, const Neighbours& nb, const NormalOptions& options) {
  require(options.k >= 3, "normal estimation needs k >= 3 neighbours (got " + std::to_string(options.k) + ")");
  require(options.method == "pca" || options.method == "jet",
          "invalid normal method '" + options.method + "', expected one of: pca, jet");
  require(nb.k == options.k, "normal estimation: neighbour table has the wrong k");
  const bool jet = options.method == "jet";
  require(!jet || options.k >= 6, "jet normals need k >= 6 neighbours (a quadric has 6 coefficients)");
  Points normals(points.size());
  Progress progress("normals", points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((i & 4095) == 0) progress.update(i);
    Vec3 v = jet ? jet_normal(points, i, nb.of(i), nb.k) : pca_normal(points, i, nb.of(i), nb.k);
    require(v.allFinite() && v.norm() > 0.5,
            "normal estimation failed at point " + std::to_string(i + 1) +
                ": degenerate neighbourhood (all neighbours collinear or coincident); try a larger k");
    normals[i] = v.normalized();
  }
  progress.finish();
  orient(points, nb, normals);
  return normals;
}

}  // namespace ps::pointcloud
