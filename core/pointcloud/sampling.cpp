#include "core/pointcloud/sampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <random>

#include "core/common/error.h"
#include "core/common/progress.h"
#include "core/pointcloud/knn.h"

namespace ps::pointcloud {

std::vector<int> eliminate_samples(const Points& cand, std::size_t fixed, std::size_t target, double area) {
  require(target >= fixed, "sample elimination: more fixed points than the target count");
  require(cand.size() >= target, "sample elimination: fewer candidates than the target count");
  require(area > 0, "sample elimination: area must be positive");
  const double rmax = std::sqrt(area / (2.0 * std::sqrt(3.0) * double(target)));
  const double r2 = 2 * rmax;
  KdTree tree(cand);
  const std::size_t n = cand.size();
  // Neighbour lists in compressed rows (one allocation, not one per candidate).
  std::vector<std::size_t> start(n + 1, 0);
  std::vector<int> nbr;
  std::vector<float> wgt;
  nbr.reserve(n * 16);
  wgt.reserve(n * 16);
  std::vector<double> weight(n, 0.0);
  Progress progress("sampling", n);
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 4095) == 0) progress.update(i);
    for (int j : tree.radius(cand[i], r2)) {
      if (std::size_t(j) == i) continue;
      double t = 1.0 - (cand[std::size_t(j)] - cand[i]).norm() / r2;
      double t2 = t * t, t4 = t2 * t2, w = t4 * t4;  // (1 - d / 2r)^8, Yuksel's weight with α = 8
      nbr.push_back(j);
      wgt.push_back(float(w));
      weight[i] += w;
    }
    start[i + 1] = nbr.size();
  }
  std::vector<char> alive(n, 1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry> heap;
  for (std::size_t i = fixed; i < n; ++i) heap.emplace(weight[i], int(i));
  std::size_t count = n;
  while (count > target && !heap.empty()) {
    auto [w, i] = heap.top();
    heap.pop();
    if (!alive[std::size_t(i)] || w != weight[std::size_t(i)]) continue;  // stale entry
    alive[std::size_t(i)] = 0;
    --count;
    for (std::size_t e = start[std::size_t(i)]; e < start[std::size_t(i) + 1]; ++e) {
      int j = nbr[e];
      if (!alive[std::size_t(j)]) continue;
      weight[std::size_t(j)] -= wgt[e];
      if (std::size_t(j) >= fixed) heap.emplace(weight[std::size_t(j)], j);
    }
  }
  std::vector<int> keep;
  keep.reserve(target);
  for (std::size_t i = 0; i < n; ++i)
    if (alive[i]) keep.push_back(int(i));
  return keep;
}

std::vector<int> poisson_disk_subset(const Points& points, double radius, std::uint64_t seed) {
  require(radius > 0, "resample spacing must be positive");
  KdTree tree(points);
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<char> blocked(points.size(), 0);
  std::vector<int> keep;
  for (int i : order) {
    if (blocked[std::size_t(i)]) continue;
    keep.push_back(i);
    for (int j : tree.radius(points[std::size_t(i)], radius)) blocked[std::size_t(j)] = 1;
  }
  std::sort(keep.begin(), keep.end());
  return keep;
}

}  // namespace ps::pointcloud
