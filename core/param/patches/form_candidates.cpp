// Candidate level forms with integer periods (paper §3.2 step 1: the integral curves of ω1 must close).
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/param/patches/internal.h"

namespace ps::param::patches {

namespace {

// Variance of log |ω| over the points with the weakest 2 % (the zeros' neighbourhoods) left out.
double log_variance(const Points& w) {
  const std::size_t n = w.size();
  std::vector<double> sorted(n);
  for (std::size_t i = 0; i < n; ++i) sorted[i] = std::log(w[i].norm() + 1e-300);
  std::sort(sorted.begin(), sorted.end());
  const std::size_t from = n / 50;
  double mean = 0, var = 0;
  for (std::size_t i = from; i < n; ++i) mean += sorted[i];
  mean /= double(n - from);
  for (std::size_t i = from; i < n; ++i) var += (sorted[i] - mean) * (sorted[i] - mean);
  return var / double(n - from);
}

}  // namespace

std::vector<std::vector<int>> uniform_integer_combinations(const std::vector<Points>& forms, std::size_t keep) {
  const int g2 = int(forms.size());
  const std::size_t n = forms.empty() ? 0 : forms[0].size();
  std::vector<std::pair<double, std::vector<int>>> scored;
  std::vector<int> c(std::size_t(g2), -1);
  Points w(n);
  for (;;) {
    int first = 0;
    while (first < g2 && c[std::size_t(first)] == 0) ++first;
    if (first < g2 && c[std::size_t(first)] > 0) {
      for (std::size_t i = 0; i < n; ++i) {
        w[i] = Vec3::Zero();
        for (int j = 0; j < g2; ++j)
          if (c[std::size_t(j)]) w[i] += double(c[std::size_t(j)]) * forms[std::size_t(j)][i];
      }
      scored.push_back({log_variance(w), c});
    }
    int j = 0;
    while (j < g2 && c[std::size_t(j)] == 1) c[std::size_t(j++)] = -1;
    if (j == g2) break;
    ++c[std::size_t(j)];
  }
  std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<int>> out;
  for (std::size_t k = 0; k < scored.size() && k < keep; ++k) out.push_back(scored[k].second);
  return out;
}

}  // namespace ps::param::patches
