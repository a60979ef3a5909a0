#include "core/render/seam_sides.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ps::render {

namespace {

struct Pair {
  int i, j;
  double reach;  // NaN: the bisector
  bool operator<(const Pair& o) const { return i != o.i ? i < o.i : j < o.j; }
  bool operator==(const Pair& o) const { return i == o.i && j == o.j; }
};

// Sorted, one entry per (i, j), with reach kept when any pair has one.
SeamSides from_pairs(std::vector<Pair> pairs, std::size_t n) {
  SeamSides s;
  if (pairs.empty()) return s;
  std::stable_sort(pairs.begin(), pairs.end());
  // One entry per pair; a reach wins over the bisector (a seam pair that is also a crack pair shows the crack).
  std::size_t kept = 0;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    if (kept > 0 && pairs[kept - 1] == pairs[q]) {
      if (std::isnan(pairs[kept - 1].reach)) pairs[kept - 1].reach = pairs[q].reach;
      continue;
    }
    pairs[kept++] = pairs[q];
  }
  pairs.resize(kept);
  s.begin.assign(n + 1, 0);
  s.across.reserve(pairs.size());
  bool any_reach = false;
  for (const Pair& p : pairs) ++s.begin[std::size_t(p.i) + 1], s.across.push_back(p.j), any_reach |= !std::isnan(p.reach);
  for (std::size_t i = 0; i < n; ++i) s.begin[i + 1] += s.begin[i];
  if (any_reach)
    for (const Pair& p : pairs) s.reach.push_back(p.reach);
  return s;
}

SeamSides from_pairs(const std::vector<std::pair<int, int>>& pairs, std::size_t n) {
  std::vector<Pair> p;
  p.reserve(pairs.size());
  for (const auto& [i, j] : pairs) p.push_back({i, j, std::nan("")});
  return from_pairs(std::move(p), n);
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Where the closed segment [p, q] meets [a, b]: the fraction along p → q, or NaN (a touch counts: a point on a
// crack line is cut off from the other side's neighbours; collinear segments do not cross).
double crossing(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = cross2(q - p, a - p), d2 = cross2(q - p, b - p);
  const double d3 = cross2(b - a, p - a), d4 = cross2(b - a, q - a);
  const bool meet = ((d1 <= 0 && d2 >= 0) || (d1 >= 0 && d2 <= 0)) && ((d3 <= 0 && d4 >= 0) || (d3 >= 0 && d4 <= 0));
  const double den = d3 - d4;
  if (!meet || (d1 == 0 && d2 == 0) || den == 0) return std::nan("");
  return std::clamp(d3 / den, 0.0, 1.0);
}

}  // namespace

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
  return from_pairs(std::move(pairs), n);
}

SeamSides cut_sides(const std::vector<int>& nb, int k, const std::vector<Vec2>& theta, const std::vector<int>& patch,
                    const std::vector<io::Polyline>& cuts, const Points& reference) {
  const std::size_t n = theta.size();
  std::vector<Pair> pairs;
  if (cuts.empty() || k <= 0 || patch.size() != n || reference.size() != n || nb.size() < n * std::size_t(k)) return {};
  struct Segment {
    Vec2 a, b, lo, hi;
  };
  int patches = 0;
  for (const io::Polyline& l : cuts) patches = std::max(patches, l.tag + 1);
  std::vector<std::vector<Segment>> per_patch(std::size_t(std::max(patches, 0)));
  for (const io::Polyline& l : cuts) {
    if (l.tag < 0) continue;
    for (std::size_t i = 1; i < l.points.size(); ++i) {
      const Vec2 a = l.points[i - 1].head<2>(), b = l.points[i].head<2>();
      per_patch[std::size_t(l.tag)].push_back({a, b, a.cwiseMin(b), a.cwiseMax(b)});
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int pi = patch[i];
    if (pi < 0 || pi >= patches || per_patch[std::size_t(pi)].empty()) continue;
    for (int c = 0; c < k; ++c) {
      const int j = nb[i * std::size_t(k) + std::size_t(c)];
      if (j < 0 || patch[std::size_t(j)] != pi) continue;
      const Vec2 p = theta[i], q = theta[std::size_t(j)];
      const Vec2 lo = p.cwiseMin(q), hi = p.cwiseMax(q);
      // The nearest crossing along i → j: each face reaches the crack's first line.
      double t = 2;
      for (const Segment& s : per_patch[std::size_t(pi)]) {
        if ((s.lo.array() > hi.array()).any() || (s.hi.array() < lo.array()).any()) continue;
        const double c = crossing(p, q, s.a, s.b);
        if (!std::isnan(c)) t = std::min(t, c);
      }
      if (t > 1) continue;
      const double d = (reference[std::size_t(j)] - reference[i]).norm();
      pairs.push_back({int(i), j, t * d});
      pairs.push_back({j, int(i), (1 - t) * d});
    }
  }
  return from_pairs(std::move(pairs), n);
}

SeamSides merge(const SeamSides& a, const SeamSides& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const std::size_t n = a.begin.size() - 1;
  std::vector<Pair> pairs;
  for (const SeamSides* s : {&a, &b})
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t q = s->begin[i]; q < s->begin[i + 1]; ++q)
        pairs.push_back({int(i), s->across[q], s->reach.empty() ? std::nan("") : s->reach[q]});
  return from_pairs(std::move(pairs), n);
}

}  // namespace ps::render
