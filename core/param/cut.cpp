#include "core/param/cut.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/pointcloud/cloud.h"
#include "core/pointcloud/knn.h"

namespace ps::param {

namespace {
double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }
}  // namespace

void mark_crossings(const pointcloud::Cloud& cloud, const Points& curve, bool closed, int k, Cut& cut,
                    const Eigen::SparseMatrix<double>* pattern) {
  const std::size_t n = cloud.size(), m = curve.size();
  require(cut.side.size() == n, "cut: labels " + std::to_string(cut.side.size()) + " points, the cloud has " +
                                    std::to_string(n));
  require(m >= 2, "cut: the curve needs at least two points");
  require(k >= 1 && std::size_t(k) < n, "cut: k out of range");
  const pointcloud::KdTree tree(curve);
  double longest = 0;  // longest curve segment: a segment crossing the pair starts within this of the crossing
  const std::size_t segments = closed ? m : m - 1;
  for (std::size_t s = 0; s < segments; ++s) longest = std::max(longest, (curve[(s + 1) % m] - curve[s]).norm());
  const auto& nb = cloud.neighbours(k);
  const Points& x = cloud.positions();
  const Points& normals = cloud.normals();

  // The traced loops pass through cloud points (the saddle, the minimum, the separatrices' start points, the
  // graph paths that close them): a pair ending on the curve would be classified in its own projection
  // plane, differently for each pair of that point (measured on the 5,000-point torus: 16 of 234 crossing
  // pairs disagreed with the labels, self-periods -0.12 instead of 0). A point within δ = 0.1 spacing of
  // the curve is therefore moved once, for all its pairs, to 2δ on the left (+) side of its nearest curve
  // segment: a point on the curve lies on one definite side of it.
  const double delta = 0.1 * cloud.spacing();
  std::vector<Vec3> moved_to(n);
  std::vector<char> is_moved(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!cut.side[i]) continue;
    double best = delta;
    for (int v : tree.radius(x[i], delta + longest)) {
      for (int s = -1; s <= 0; ++s) {
        if (!closed && (v + s < 0 || std::size_t(v + s) + 1 >= m)) continue;
        const std::size_t a0 = (std::size_t(v + s) + m) % m, a1 = (a0 + 1) % m;
        const Vec3 t = curve[a1] - curve[a0];
        const double l2 = t.squaredNorm();
        if (l2 == 0) continue;
        const double u = std::clamp((x[i] - curve[a0]).dot(t) / l2, 0.0, 1.0);
        const Vec3 foot = curve[a0] + u * t;
        const double d = (x[i] - foot).norm();
        if (d >= best) continue;
        best = d;
        moved_to[i] = foot + 2 * delta * normals[i].cross(t).normalized();
        is_moved[i] = 1;
      }
    }
  }
  auto moved = [&](std::size_t i) { return is_moved[i] ? moved_to[i] : x[i]; };
  // Signed crossings of the segment a → b with the polyline.
  auto crossings = [&](std::size_t i, std::size_t j) {
    if (normals[i].dot(normals[j]) <= 0) return 0;
    const Vec3 a = moved(i), d = moved(j) - a;
    const double len = d.norm();
    if (len == 0) return 0;
    const Vec3 nrm = (normals[i] + normals[j]).normalized();
    const pointcloud::Frame f = pointcloud::frame_from_normal(nrm);
    const double dx = d.dot(f.t1), dy = d.dot(f.t2);
    int count = 0;
    for (int v : tree.radius(a + 0.5 * d, 0.5 * len + longest)) {
      if (!closed && std::size_t(v) + 1 >= m) continue;
      const Vec3& p = curve[std::size_t(v)];
      const Vec3 t = curve[(std::size_t(v) + 1) % m] - p;
      const double tx = t.dot(f.t1), ty = t.dot(f.t2);
      const double D = cross2(dx, dy, tx, ty);
      if (std::abs(D) <= 1e-14 * len * t.norm()) continue;  // parallel in projection
      const Vec3 w = p - a;
      const double wx = w.dot(f.t1), wy = w.dot(f.t2);
      const double s = cross2(wx, wy, tx, ty) / D;  // along the pair
      const double u = cross2(wx, wy, dx, dy) / D;  // along the curve segment
      // Half-open on both: a crossing through a vertex of either is counted once.
      if (s < 0 || s >= 1 || u < 0 || u >= 1) continue;
      // Off-plane gap between the two crossing points: another sheet's strand projects across the pair.
      if (std::abs((a + s * d - (p + u * t)).dot(nrm)) > 0.5 * len) continue;
      count += D > 0 ? -1 : 1;  // n · (t × d) > 0: d points to the left of t (τ⁻ → τ⁺)
    }
    return count;
  };

  require(!pattern || std::size_t(pattern->rows()) == n, "cut: the operator pattern does not match the cloud");
  std::vector<std::uint64_t> candidates;  // unordered pairs (lo << 32 | hi) with a band point
  for (std::size_t i = 0; i < n; ++i) {
    if (!cut.side[i]) continue;
    auto add = [&](std::size_t j) {
      if (j != i) candidates.push_back(std::uint64_t(std::min(i, j)) << 32 | std::max(i, j));
    };
    const int* q = nb.of(i);
    for (int a = 0; a < k; ++a) add(std::size_t(q[a]));
    if (pattern)
      for (Eigen::SparseMatrix<double>::InnerIterator it(*pattern, Eigen::Index(i)); it; ++it) add(std::size_t(it.row()));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<std::pair<std::uint64_t, signed char>> pairs;
  for (std::uint64_t key : candidates) {
    const std::size_t lo = std::size_t(key >> 32), hi = std::size_t(key & 0xffffffffu);
    const int c = crossings(lo, hi);
    if (c == 0) continue;
    pairs.emplace_back(key, static_cast<signed char>(c));
    pairs.emplace_back(std::uint64_t(hi) << 32 | lo, static_cast<signed char>(-c));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  cut.crossing_keys.clear();
  cut.crossing_jumps.clear();
  for (const auto& [key, c] : pairs) {
    cut.crossing_keys.push_back(key);
    cut.crossing_jumps.push_back(c);
  }
  cut.by_edges = true;
}

}  // namespace ps::param
