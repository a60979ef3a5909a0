// Paper §3.2 step 2: the intervals of θ2 between its critical levels, and which side of its level each
// point of a rim that carries zeros belongs to.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

bool CutInput::is_partial(std::size_t i) const {
  return !form.rim.empty() && form.rim[i] && !form.partial.empty() && form.partial[std::size_t(form.rim[i] - 1)];
}

bool CutInput::on_rim(std::size_t i) const { return !form.rim.empty() && form.rim[i] && !is_partial(i); }

Graph neighbour_graph(const GradientOperator& grad, int k) {
  const std::size_t n = grad.size();
  Graph adj(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int* nb = grad.neighbours_of(int(i));
    for (int a = 0; a < k; ++a) {
      adj[i].push_back(nb[a]);
      adj[std::size_t(nb[a])].push_back(int(i));
    }
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

double Levels::lo(int k) const {
  return k == 0 ? (circular ? 0.0 : -std::numeric_limits<double>::infinity()) : edges[std::size_t(k - 1)];
}

double Levels::hi(int k) const {
  return k == intervals - 1 ? (circular ? 1.0 : std::numeric_limits<double>::infinity()) : edges[std::size_t(k)];
}

int Levels::above(int k) const { return circular ? (k + 1) % m : k + 1; }

double Levels::level_u(int k) const { return circular ? (k == 0 ? 0.0 : edges[std::size_t(k - 1)]) : edges[std::size_t(k)]; }

int Levels::interval_above(int k) const { return circular ? k : k + 1; }

int Levels::interval_below(int k) const { return circular ? (k + m - 1) % m : k; }

bool Levels::same_piece(int i, int j) const {
  return interval[std::size_t(i)] == interval[std::size_t(j)] &&
         (!circular || std::abs(u[std::size_t(i)] - u[std::size_t(j)]) < 0.5);
}

Levels split_at_levels(const CutInput& in, const Graph& adj) {
  const LevelForm& form = in.form;
  const std::size_t n = in.cloud.size();
  Levels lv;
  lv.circular = form.circular;
  lv.m = int(form.levels.size());
  const int m = lv.m;
  require(m >= 1, "patches: the form has no critical level (no zeros)");
  lv.base = form.circular ? form.levels.front() : 0.0;
  for (int k = form.circular ? 1 : 0; k < m; ++k)
    lv.edges.push_back(form.circular ? frac(form.levels[std::size_t(k)] - lv.base) : form.levels[std::size_t(k)]);
  lv.intervals = form.circular ? m : m + 1;
  lv.u.resize(n);
  lv.interval.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    lv.u[i] = form.circular ? frac(form.F[Eigen::Index(i)] - lv.base) : form.F[Eigen::Index(i)];
    lv.interval[i] = int(std::upper_bound(lv.edges.begin(), lv.edges.end(), lv.u[i]) - lv.edges.begin());
  }
  // A rim at a critical level (partial): each of its points lies exactly on the level (Dirichlet value) and
  // belongs to the side of the level its interior neighbours are on (where ∂θ2/∂ν > 0, the interval above;
  // the point is on that piece's bottom side), so the rim splits into free intervals of the pieces on both
  // sides of the level. Which level: the nearest to the rim's value.
  lv.rim_level.assign(form.loops.size(), -1);
  lv.rim_side.assign(n, 0);
  for (std::size_t l = 0; l < form.loops.size(); ++l) {
    if (form.partial.empty() || !form.partial[l] || form.loops[l].empty()) continue;
    const double v = lv.u[std::size_t(form.loops[l].front())];
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < m; ++k) {
      double d = std::abs(v - lv.level_u(k));
      if (form.circular) d = std::min(d, 1 - d);
      if (d < best) best = d, lv.rim_level[l] = k;
    }
    const int k = lv.rim_level[l];
    const double lu = lv.level_u(k);
    for (int i : form.loops[l]) {
      double s = 0;
      for (int j : adj[std::size_t(i)]) {
        if (form.rim[std::size_t(j)]) continue;
        double d = lv.u[std::size_t(j)] - lu;
        if (form.circular) d -= std::round(d);
        s += d;
      }
      if (s >= 0) {
        lv.interval[std::size_t(i)] = lv.interval_above(k);
        lv.u[std::size_t(i)] = lu;
        lv.rim_side[std::size_t(i)] = 2;
      } else {
        lv.rim_side[std::size_t(i)] = 3;
        lv.interval[std::size_t(i)] = lv.interval_below(k);
        lv.u[std::size_t(i)] = form.circular && k == 0 ? 1.0 : lu;
      }
    }
  }
  return lv;
}

}  // namespace ps::param::patches
