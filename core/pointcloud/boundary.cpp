#include "core/pointcloud/boundary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/common/error.h"
#include "core/pointcloud/cloud.h"

namespace ps::pointcloud {

namespace {

// Largest angular gap between the tangent-projected neighbours of point i, and the direction (in 3-D,
// tangent) of the gap's bisector: it points out of the surface at a boundary point.
double largest_gap(const Points& pts, const Frame& f, std::size_t i, const int* nb, int k, Vec3* outward) {
  std::vector<double> ang;
  ang.reserve(std::size_t(k));
  for (int j = 0; j < k; ++j) {
    Vec3 d = pts[std::size_t(nb[j])] - pts[i];
    double x = d.dot(f.t1), y = d.dot(f.t2);
    if (x * x + y * y > 0) ang.push_back(std::atan2(y, x));
  }
  if (ang.size() < 2) {
    *outward = f.t1;
    return 2 * M_PI;
  }
  std::sort(ang.begin(), ang.end());
  double best = ang.front() + 2 * M_PI - ang.back(), mid = ang.back() + best / 2;
  for (std::size_t j = 1; j < ang.size(); ++j) {
    double g = ang[j] - ang[j - 1];
    if (g > best) {
      best = g;
      mid = ang[j - 1] + g / 2;
    }
  }
  *outward = std::cos(mid) * f.t1 + std::sin(mid) * f.t2;
  return best;
}

// Orders a component of boundary points along the boundary: a walk that steps to the nearest unvisited
// neighbour ahead (along n × outward), then the points the walk skipped (boundary bands can be two points
// thick) are inserted next to their nearest visited point.
std::vector<int> order_loop(const std::vector<int>& comp, const Points& pts, const std::vector<Vec3>& ahead,
                            const Neighbours& nb, const std::vector<int>& comp_of, int id) {
  std::vector<char> visited(pts.size(), 0);
  std::vector<int> order{comp.front()};
  visited[std::size_t(comp.front())] = 1;
  int cur = comp.front();
  for (;;) {
    int best = -1;
    double best_d = 1e300;
    const int* n = nb.of(std::size_t(cur));
    for (int j = 0; j < nb.k; ++j) {
      int q = n[j];
      if (comp_of[std::size_t(q)] != id || visited[std::size_t(q)]) continue;
      Vec3 d = pts[std::size_t(q)] - pts[std::size_t(cur)];
      if (d.dot(ahead[std::size_t(cur)]) <= 0) continue;
      double dist = d.norm();
      if (dist < best_d) best_d = dist, best = q;
    }
    if (best < 0) break;
    visited[std::size_t(best)] = 1;
    order.push_back(best);
    cur = best;
  }
  for (int q : comp) {
    if (visited[std::size_t(q)]) continue;
    std::size_t at = 0;
    double best_d = 1e300;
    for (std::size_t s = 0; s < order.size(); ++s) {
      double d = (pts[std::size_t(order[s])] - pts[std::size_t(q)]).squaredNorm();
      if (d < best_d) best_d = d, at = s;
    }
    order.insert(order.begin() + std::ptrdiff_t(at) + 1, q);
    visited[std::size_t(q)] = 1;
  }
  return order;
}

}  // namespace

BoundaryLoops detect_boundaries(const Points& pts, const Points& normals, const Neighbours& nb,
                                const BoundaryOptions& options) {
  require(normals.size() == pts.size(), "boundary detection needs a normal per point");
  const std::size_t n = pts.size();
  BoundaryLoops out;
  out.is_boundary.assign(n, 0);
  std::vector<Vec3> ahead(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    Frame f = frame_from_normal(normals[i]);
    Vec3 outward;
    if (largest_gap(pts, f, i, nb.of(i), nb.k, &outward) > options.angle_gap) {
      out.is_boundary[i] = 1;
      ahead[i] = normals[i].cross(outward);
    }
  }

  // Components of boundary points in the (symmetrized) neighbour graph.
  std::vector<int> comp_of(n, -1);
  std::vector<std::vector<int>> adj(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.is_boundary[i]) continue;
    const int* q = nb.of(i);
    for (int j = 0; j < nb.k; ++j)
      if (out.is_boundary[std::size_t(q[j])]) {
        adj[i].push_back(q[j]);
        adj[std::size_t(q[j])].push_back(int(i));
      }
  }
  std::vector<std::vector<int>> comps;
  for (std::size_t s = 0; s < n; ++s) {
    if (!out.is_boundary[s] || comp_of[s] >= 0) continue;
    int id = int(comps.size());
    comps.emplace_back();
    std::vector<int> stack{int(s)};
    comp_of[s] = id;
    while (!stack.empty()) {
      int p = stack.back();
      stack.pop_back();
      comps.back().push_back(p);
      for (int q : adj[std::size_t(p)])
        if (comp_of[std::size_t(q)] < 0) comp_of[std::size_t(q)] = id, stack.push_back(q);
    }
  }
  for (std::size_t c = 0; c < comps.size(); ++c) {
    if (int(comps[c].size()) < options.min_loop_points) {
      for (int p : comps[c]) out.is_boundary[std::size_t(p)] = 0;
      continue;
    }
    std::sort(comps[c].begin(), comps[c].end());
    out.loops.push_back(order_loop(comps[c], pts, ahead, nb, comp_of, int(c)));
  }
  std::stable_sort(out.loops.begin(), out.loops.end(),
                   [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() > b.size(); });
  return out;
}

}  // namespace ps::pointcloud
