// The critical levels of a level form θ2 (paper §3.2 step 2: the integral curves of ω1 through the zeros).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/param/patches/internal.h"

namespace ps::param::patches {

double frac(double x) { return x - std::floor(x); }

std::string where(const Vec3& x) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

std::vector<double> critical_levels(const Eigen::VectorXd& F, const ZeroPoints& z, double tol) {
  std::vector<double> v;
  for (const ZeroPoint& p : z.zeros) v.push_back(frac(F[p.point]));
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double l : v)
    if (out.empty() || l - out.back() >= tol) out.push_back(l);
  if (out.size() > 1 && out.front() + 1 - out.back() < tol) out.pop_back();
  return out;
}

std::vector<double> critical_levels_with_rims(const Eigen::VectorXd& F, const ZeroPoints& z,
                                              const std::vector<std::vector<int>>& loops,
                                              const std::vector<char>& partial, double tol) {
  std::vector<std::pair<double, int>> v;  // (level mod 1, 1 for a rim)
  for (const ZeroPoint& p : z.zeros) v.push_back({frac(F[p.point]), 0});
  for (std::size_t l = 0; l < loops.size(); ++l)
    if (partial[l]) v.push_back({frac(F[loops[l].front()]), 1});
  std::sort(v.begin(), v.end());
  std::vector<std::pair<double, int>> kept;
  for (const auto& e : v) {
    if (!kept.empty() && e.first - kept.back().first < tol) {
      if (e.second) kept.back() = e;  // a rim's value wins
      continue;
    }
    kept.push_back(e);
  }
  if (kept.size() > 1 && kept.front().first + 1 - kept.back().first < tol) {
    if (kept.back().second && !kept.front().second) kept.front() = kept.back();  // a rim's value wins
    kept.pop_back();
    std::sort(kept.begin(), kept.end());
  }
  std::vector<double> out;
  for (const auto& e : kept) out.push_back(e.first);
  return out;
}

double smallest_gap(const std::vector<double>& levels) {
  if (levels.size() < 2) return 1;
  double gap = levels.front() + 1 - levels.back();
  for (std::size_t i = 1; i < levels.size(); ++i) gap = std::min(gap, levels[i] - levels[i - 1]);
  return gap;
}

}  // namespace ps::param::patches
