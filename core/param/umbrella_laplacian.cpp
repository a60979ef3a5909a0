// The paper's scale-dependent umbrella operator (§3.3), in symmetric form (see laplacian.h).
#include <algorithm>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/laplacian.h"
#include "core/param/operators.h"

namespace ps::param {

Laplacian umbrella_laplacian(const pointcloud::Cloud& cloud, int k) {
  log::ScopedTimer timer("umbrella laplacian");
  const std::size_t n = cloud.size();
  require(k >= 3, "umbrella laplacian: k must be at least 3");
  require(n > std::size_t(k), "umbrella laplacian: the cloud has " + std::to_string(n) + " points, fewer than k + 1");
  const pointcloud::Neighbours& nb = cloud.neighbours(k);
  // The symmetrized kNN graph (docs/param.md): an edge when either point lists the other.
  std::vector<std::pair<std::uint64_t, double>> edges;
  edges.reserve(n * std::size_t(k));
  const std::vector<char> keep = same_sheet_neighbours(cloud, k);  // no edges between facing sheets
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < k; ++a) {
      if (!keep[i * std::size_t(k) + std::size_t(a)]) continue;
      const std::size_t j = std::size_t(nb.of(i)[a]);
      const double d = nb.dist_of(i)[a];
      if (j == i) continue;
      require(d > 0, "umbrella laplacian: points " + std::to_string(i) + " and " + std::to_string(j) +
                         " coincide; remove duplicate points (resample the cloud)");
      const std::uint64_t key = (std::uint64_t(std::min(i, j)) << 32) | std::uint64_t(std::max(i, j));
      edges.emplace_back(key, 1.0 / d);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(), [](auto& a, auto& b) { return a.first == b.first; }),
              edges.end());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(edges.size() * 2 + n);
  Eigen::VectorXd deg = Eigen::VectorXd::Zero(Eigen::Index(n));
  for (const auto& [key, w] : edges) {
    const int i = int(key >> 32), j = int(key & 0xffffffffu);
    t.emplace_back(i, j, -w);
    t.emplace_back(j, i, -w);
    deg[i] += w;
    deg[j] += w;
  }
  for (std::size_t i = 0; i < n; ++i) t.emplace_back(int(i), int(i), deg[Eigen::Index(i)]);
  Laplacian lap;
  lap.L.resize(Eigen::Index(n), Eigen::Index(n));
  lap.L.setFromTriplets(t.begin(), t.end());
  lap.mass = deg;
  lap.kind = "umbrella";
  lap.k = k;
  return lap;
}

}  // namespace ps::param
