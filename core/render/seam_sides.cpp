#include "core/render/seam_sides.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ps::render {

SeamSides seam_sides(const Points& x, const std::vector<int>& nb, int k, const io::Array* patch,
                     const io::Array* theta) {
  const std::size_t n = x.size();
  std::vector<std::pair<int, int>> pairs;
  std::vector<double> ratio(std::size_t(std::max(k, 0))), sorted;
  auto dtheta = [&](std::size_t i, std::size_t j) {
    return Vec2(theta->at(j, 0) - theta->at(i, 0), theta->at(j, 1) - theta->at(i, 1)).norm();
  };
  for (std::size_t i = 0; i < n && k > 0; ++i) {
    const int* row = nb.data() + i * std::size_t(k);
    double threshold = HUGE_VAL;
    if (theta) {
      sorted.clear();
      for (int a = 0; a < k; ++a) {
        const int j = row[a];
        if (j < 0) continue;
        const double dx = (x[std::size_t(j)] - x[i]).norm();
        ratio[std::size_t(a)] = dx > 0 ? dtheta(i, std::size_t(j)) / dx : 0;
        sorted.push_back(ratio[std::size_t(a)]);
      }
      std::sort(sorted.begin(), sorted.end());
      if (!sorted.empty()) threshold = 2.5 * sorted[sorted.size() / 4];
    }
    for (int a = 0; a < k; ++a) {
      const int j = row[a];
      if (j < 0) continue;
      const bool other_patch = patch && patch->at(std::size_t(j)) != patch->at(i);
      const bool jump = theta && ratio[std::size_t(a)] > threshold;
      if (other_patch || jump) pairs.emplace_back(int(i), j), pairs.emplace_back(j, int(i));
    }
  }
  SeamSides s;
  if (pairs.empty()) return s;
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  s.begin.assign(n + 1, 0);
  s.across.reserve(pairs.size());
  for (const auto& [i, j] : pairs) ++s.begin[std::size_t(i) + 1], s.across.push_back(j);
  for (std::size_t i = 0; i < n; ++i) s.begin[i + 1] += s.begin[i];
  return s;
}

}  // namespace ps::render
