#include "core/param/path_cut.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "core/common/error.h"

namespace ps::param {

NeighbourGraph neighbour_graph(const pointcloud::Cloud& cloud, int k) {
  const std::size_t n = cloud.size();
  const pointcloud::Neighbours& nb = cloud.neighbours(k);
  NeighbourGraph adj(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < k; ++a) {
      const int j = nb.of(i)[a];
      adj[i].emplace_back(j, nb.dist_of(i)[a]);
      adj[std::size_t(j)].emplace_back(int(i), nb.dist_of(i)[a]);
    }
  return adj;
}

std::vector<int> shortest_path(const pointcloud::Cloud& cloud, int k, const std::vector<int>& from,
                               const std::vector<int>& to) {
  const std::size_t n = cloud.size();
  require(!from.empty() && !to.empty(), "path: empty end sets");
  const NeighbourGraph adj = neighbour_graph(cloud, k);
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<char> target(n, 0);
  for (int t : to) target[std::size_t(t)] = 1;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int s : from) dist[std::size_t(s)] = 0, q.push({0.0, s});
  int hit = -1;
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (d > dist[std::size_t(i)]) continue;
    if (target[std::size_t(i)]) {
      hit = i;
      break;
    }
    for (auto [j, w] : adj[std::size_t(i)])
      if (d + w < dist[std::size_t(j)]) {
        dist[std::size_t(j)] = d + w;
        prev[std::size_t(j)] = i;
        q.push({d + w, j});
      }
  }
  require(hit >= 0, "path: the boundary loops are not connected through the neighbour graph (k = " +
                        std::to_string(k) + "); raise k or resample");
  std::vector<int> path;
  for (int i = hit; i >= 0; i = prev[std::size_t(i)]) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

Cut cut_along_path(const pointcloud::Cloud& cloud, const std::vector<int>& path, double band) {
  require(path.size() >= 2, "cut: the path needs at least two points");
  const std::size_t n = cloud.size();
  Cut cut;
  cut.band = band;
  cut.side.assign(n, 0);
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  const Points& nrm = cloud.normals();
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const Vec3 a = cloud.position(std::size_t(path[s])), b = cloud.position(std::size_t(path[s + 1]));
    const Vec3 t = b - a;
    const double len2 = t.squaredNorm();
    if (len2 == 0) continue;
    for (int q : cloud.tree().radius(0.5 * (a + b), band + 0.5 * std::sqrt(len2))) {
      const Vec3& x = cloud.position(std::size_t(q));
      const double u = std::clamp((x - a).dot(t) / len2, 0.0, 1.0);
      const Vec3 c = a + u * t;
      const double d = (x - c).norm();
      if (d > band || d >= best[std::size_t(q)]) continue;
      best[std::size_t(q)] = d;
      cut.side[std::size_t(q)] = t.cross(x - c).dot(nrm[std::size_t(q)]) >= 0 ? 1 : -1;
    }
  }
  return cut;
}

double stencil_band(const pointcloud::Cloud& cloud, int k) {
  const pointcloud::Neighbours& nb = cloud.neighbours(k);
  double r = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) r = std::max(r, nb.dist_of(i)[k - 1]);
  return r;
}

}  // namespace ps::param
