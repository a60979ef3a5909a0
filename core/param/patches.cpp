#include "core/param/patches.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <sstream>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/boundary_forms.h"
#include "core/param/chart.h"
#include "core/param/integrate.h"
#include "core/param/path_cut.h"
#include "core/param/zeros.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

namespace {

double frac(double x) { return x - std::floor(x); }

std::string where(const Vec3& x) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

// The distinct critical levels (θ2 mod 1 at the zeros), sorted in [0, 1); levels closer than `tol` around
// the circle are one level.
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

// Smallest circular gap between consecutive levels (1 for a single level).
double smallest_gap(const std::vector<double>& levels) {
  if (levels.size() < 2) return 1;
  double gap = levels.front() + 1 - levels.back();
  for (std::size_t i = 1; i < levels.size(); ++i) gap = std::min(gap, levels[i] - levels[i - 1]);
  return gap;
}

struct Form {
  std::vector<int> c;
  Eigen::VectorXd F;   // θ2 = Σ c_j f_j (jump c_j across cut j)
  Points w2;           // ω2 = Σ c_j ω_j
  ZeroPoints zeros;
  std::vector<double> levels;
  double gap = 0;
};

// Every combination of the forms with coefficients in {-1, 0, 1} (up to sign), ranked by the variance of
// log |ω| with the weakest 2 % (the zeros' neighbourhoods) left out, most uniform first; the first `keep`.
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

// A crossing of a critical level between two neighbours: from patch A's top side to patch B's bottom side.
struct Crossing {
  double along = 0;   // θ1 of the lower point in A's coordinates
  int to = -1;        // B
  double t1 = 0;      // θ1 translation A → B
};

// The form whose level curves cut the surface: θ2 (its level function) and θ1 = ∫ω1 on the surface cut
// along `cuts`, ω1 = −*ω2, ω2 = ∇θ2. Closed genus g >= 2: θ2 circle valued (period 1, integer jumps
// c2 across the homology cuts). Genus 0 with boundaries: θ2 real (an exact form: no jumps), constant on
// every boundary loop (the rims).
struct LevelForm {
  Eigen::VectorXd F;            // θ2
  bool circular = true;         // θ2 in R/Z (else in R)
  Points w1, w2;                // ω1, ω2
  Eigen::VectorXd T1;           // θ1 on the cut surface
  std::vector<double> p1, c2;   // jumps of θ1 and θ2 across each cut
  std::vector<int> zeros;       // one cloud point per zero
  std::vector<double> levels;   // distinct critical levels (θ2 at the zeros; mod 1 when circular), sorted
  std::vector<int> rim;         // per point: 1 + index of its boundary loop, 0 off the rims (empty: closed)
  std::vector<std::vector<int>> loops;  // the boundary loops, points in loop order
  // Per loop: ∂θ2/∂ν changes sign along it (zeros of ω on the rim, ZeroPoints::on_boundary). Such a rim is
  // not a whole side: its level is a critical level (in `levels`), the pieces meet it from both sides, and
  // each side there is partly the rim (free) and partly glued across the level curves that leave the rim at
  // its zeros. The torus with one hole: every closed form has flux 0 through the one rim, so every rim of
  // a handle form is such a rim.
  std::vector<char> partial;
  std::vector<int> rim_zeros;   // one cloud point per zero on a rim
};

// Steps 2-4 of §3.2 for a level form: intervals between the critical levels, cylinders = connected
// pieces of each, θ1 unwrapped on each and wrapped at one value (the slice), the seam table, the
// rectangles laid out apart in the plane. Writes theta, patch, lambda, distortion, patches, seams,
// zeros and omega1/2 of `out`, θ scaled so the mean λ is 1; returns that scale σ.
double cut_into_cylinders(const pointcloud::Cloud& cloud, const GradientOperator& grad, const std::vector<Cut>& cuts,
                          const LevelForm& form, const PatchOptions& options, Parameterization& out) {
  const std::size_t n = cloud.size();
  const int nc = int(cuts.size());
  const Points& x = cloud.positions();
  const double h = cloud.spacing();
  const Points& w1 = form.w1;
  // Zeros inside and on the rims: both are left out of the connectivity, the distortion and λ's estimate.
  std::vector<int> zero_points = form.zeros;
  zero_points.insert(zero_points.end(), form.rim_zeros.begin(), form.rim_zeros.end());
  const std::vector<int>& rim = form.rim;
  auto is_partial = [&](std::size_t i) {
    return !rim.empty() && rim[i] && !form.partial.empty() && form.partial[std::size_t(rim[i] - 1)];
  };
  // A rim that is a whole side (a level curve of θ2 with ∂θ2/∂ν of one sign).
  auto on_rim = [&](std::size_t i) { return !rim.empty() && rim[i] && !is_partial(i); };

  // Conformal factor and distortion of the multivalued map (θ1, θ2) with the cuts' jumps as slits:
  // the same Jacobians as the patches' (they differ from it by translations only).
  std::vector<Vec2> global(n);
  for (std::size_t i = 0; i < n; ++i) global[i] = Vec2(form.T1[Eigen::Index(i)], form.F[Eigen::Index(i)]);
  std::vector<Vec2> slits;
  for (int j = 0; j < nc; ++j) slits.push_back(Vec2(form.p1[std::size_t(j)], form.c2[std::size_t(j)]));
  const MapQuality q = map_quality(cloud, grad, global, {}, zero_points, 3 * h, cuts, slits);
  double sigma = 0;
  {
    double sum = 0;
    std::size_t cnt = 0;
    for (double l : q.lambda)
      if (l > 0 && std::isfinite(l)) sum += l, ++cnt;
    require(cnt > 0, "patches: the map is degenerate everywhere (all Jacobians vanish)");
    sigma = sum / double(cnt);  // θ scaled by σ: mean λ = 1
  }

  // === 3. Intervals between critical levels, cylinders = connected pieces of each.
  // Circular θ2: u = θ2 − (lowest level) mod 1, the m levels cut the circle into m intervals. Real θ2:
  // u = θ2, the m levels cut the line into m + 1 intervals (the outer ones end at rims).
  const int m = int(form.levels.size());
  require(m >= 1, "patches: the form has no critical level (no zeros)");
  const double base = form.circular ? form.levels.front() : 0.0;
  std::vector<double> edges;  // interior interval boundaries in u, increasing
  for (int k = form.circular ? 1 : 0; k < m; ++k)
    edges.push_back(form.circular ? frac(form.levels[std::size_t(k)] - base) : form.levels[std::size_t(k)]);
  const int intervals = form.circular ? m : m + 1;
  const double inf = std::numeric_limits<double>::infinity();
  auto interval_lo = [&](int k) { return k == 0 ? (form.circular ? 0.0 : -inf) : edges[std::size_t(k - 1)]; };
  auto interval_hi = [&](int k) { return k == intervals - 1 ? (form.circular ? 1.0 : inf) : edges[std::size_t(k)]; };
  auto above = [&](int k) { return form.circular ? (k + 1) % m : k + 1; };
  const int kg = std::min(options.graph_k, grad.k());
  std::vector<std::vector<int>> adj(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int* nb = grad.neighbours_of(int(i));
    for (int a = 0; a < kg; ++a) {
      adj[i].push_back(nb[a]);
      adj[std::size_t(nb[a])].push_back(int(i));
    }
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  std::vector<double> u(n);
  std::vector<int> interval(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = form.circular ? frac(form.F[Eigen::Index(i)] - base) : form.F[Eigen::Index(i)];
    interval[i] = int(std::upper_bound(edges.begin(), edges.end(), u[i]) - edges.begin());
  }
  // Critical level k in u, and the intervals just above and below it.
  auto level_u = [&](int k) { return form.circular ? (k == 0 ? 0.0 : edges[std::size_t(k - 1)]) : edges[std::size_t(k)]; };
  auto interval_above = [&](int k) { return form.circular ? k : k + 1; };
  auto interval_below = [&](int k) { return form.circular ? (k + m - 1) % m : k; };
  // A rim at a critical level (partial): each of its points lies exactly on the level (Dirichlet value) and
  // belongs to the side of the level its interior neighbours are on (where ∂θ2/∂ν > 0, the interval above;
  // the point is on that piece's bottom side), so the rim splits into free intervals of the pieces on both
  // sides of the level. Which level: the nearest to the rim's value.
  std::vector<int> rim_level(form.loops.size(), -1);
  std::vector<signed char> rim_side(n, 0);  // 2: on the bottom side of its piece, 3: on the top side
  for (std::size_t l = 0; l < form.loops.size(); ++l) {
    if (form.partial.empty() || !form.partial[l] || form.loops[l].empty()) continue;
    const double v = u[std::size_t(form.loops[l].front())];
    double best = inf;
    for (int k = 0; k < m; ++k) {
      double d = std::abs(v - level_u(k));
      if (form.circular) d = std::min(d, 1 - d);
      if (d < best) best = d, rim_level[l] = k;
    }
    const int k = rim_level[l];
    const double lu = level_u(k);
    for (int i : form.loops[l]) {
      double s = 0;
      for (int j : adj[std::size_t(i)]) {
        if (rim[std::size_t(j)]) continue;
        double d = u[std::size_t(j)] - lu;
        if (form.circular) d -= std::round(d);
        s += d;
      }
      if (s >= 0) {
        interval[std::size_t(i)] = interval_above(k);
        u[std::size_t(i)] = lu;
        rim_side[std::size_t(i)] = 2;
      } else {
        rim_side[std::size_t(i)] = 3;
        interval[std::size_t(i)] = interval_below(k);
        u[std::size_t(i)] = form.circular && k == 0 ? 1.0 : lu;
      }
    }
  }
  auto same_piece = [&](int i, int j) {
    return interval[std::size_t(i)] == interval[std::size_t(j)] &&
           (!form.circular || std::abs(u[std::size_t(i)] - u[std::size_t(j)]) < 0.5);
  };
  // Points next to a zero are left out of the connectivity: a neighbour pair there can join two pieces
  // across the saddle (opposite sectors of the same level range). They join the piece of their nearest
  // labelled neighbour afterwards.
  std::vector<char> near_zero(n, 0);
  for (int z : zero_points)
    for (int i : cloud.tree().radius(x[std::size_t(z)], 2 * h)) near_zero[std::size_t(i)] = 1;
  std::vector<int> label(n, -1);
  int pieces = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0 || near_zero[s]) continue;
    std::queue<int> queue;
    queue.push(int(s));
    label[s] = pieces;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      for (int j : adj[std::size_t(i)])
        if (label[std::size_t(j)] < 0 && !near_zero[std::size_t(j)] && same_piece(i, j)) {
          label[std::size_t(j)] = pieces;
          queue.push(j);
        }
    }
    ++pieces;
  }
  std::vector<int> parent(n, -1);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (label[i] >= 0) continue;
      double best_d = std::numeric_limits<double>::infinity();
      for (int j : adj[i])
        if (label[std::size_t(j)] >= 0 && same_piece(int(i), j) && (x[std::size_t(j)] - x[i]).norm() < best_d) {
          best_d = (x[std::size_t(j)] - x[i]).norm();
          parent[i] = j;
        }
      if (parent[i] >= 0) {
        label[i] = label[std::size_t(parent[i])];
        changed = true;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    require(label[i] >= 0, "patches: the point at " + where(x[i]) + " next to a zero joins no cylinder");
  const std::size_t np_ = std::size_t(pieces);
  std::vector<int> count(np_, 0), piece_interval(np_, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[std::size_t(label[i])], piece_interval[std::size_t(label[i])] = interval[i];

  // === 4. θ1 on each cylinder: unwrapped along a spanning tree, wrapped at one value (the ω2 slice).
  auto jumps = [&](int i, int j) {
    Eigen::VectorXi v(nc);
    for (int c = 0; c < nc; ++c) v[c] = cuts[std::size_t(c)].jump(i, j);
    return v;
  };
  Eigen::VectorXd P1(nc), C2(nc);
  for (int c = 0; c < nc; ++c) P1[c] = form.p1[std::size_t(c)], C2[c] = form.c2[std::size_t(c)];
  // A neighbour pair whose cut labels explain the difference of the global θ1 and θ2: the labels can be
  // inconsistent in a few places (where a loop's band folds, e.g. where the loop was closed), and an edge
  // there would count a cut crossing that is not one. Those pairs are left out of the spanning trees and
  // the cycle classes (the interval membership and the seams do not read labels).
  double w_median = 0;
  {
    std::vector<double> mag(n);
    for (std::size_t i = 0; i < n; ++i) mag[i] = w1[i].norm();
    std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(n / 2), mag.end());
    w_median = mag[n / 2];
  }
  auto consistent = [&](int i, int j) {
    const Eigen::VectorXd J = jumps(i, j).cast<double>();
    const Vec3 dx = x[std::size_t(j)] - x[std::size_t(i)];
    const double d1 = form.T1[j] - form.T1[i] - J.dot(P1) - 0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(dx);
    const double d2 = form.F[j] - form.F[i] - J.dot(C2) - 0.5 * (form.w2[std::size_t(i)] + form.w2[std::size_t(j)]).dot(dx);
    const double tol = 0.5 * h * (0.5 * (w1[std::size_t(i)].norm() + w1[std::size_t(j)].norm()) + 1e-3 * w_median);
    return std::abs(d1) < tol && std::abs(d2) < tol;
  };
  std::vector<Eigen::VectorXi> N(n);
  std::vector<double> T(n, 0);
  std::vector<int> root(np_, -1);
  for (std::size_t s = 0; s < n; ++s) {
    const int k = label[s];
    if (root[std::size_t(k)] >= 0 || near_zero[s]) continue;
    root[std::size_t(k)] = int(s);
    N[s] = Eigen::VectorXi::Zero(nc);
    T[s] = form.T1[Eigen::Index(s)];
    std::queue<int> queue;
    queue.push(int(s));
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      for (int j : adj[std::size_t(i)]) {
        if (label[std::size_t(j)] != k || N[std::size_t(j)].size() || near_zero[std::size_t(j)] || !same_piece(i, j) ||
            !consistent(i, j))
          continue;
        N[std::size_t(j)] = N[std::size_t(i)] + jumps(i, j);
        T[std::size_t(j)] = form.T1[Eigen::Index(j)] - N[std::size_t(j)].cast<double>().dot(P1);
        queue.push(j);
      }
    }
  }
  // Points the trees did not reach (next to a zero, or behind inconsistent labels): θ1 from a reached
  // neighbour of the same piece plus the local increment ∫ω1 (midpoint rule), no labels involved; then
  // snapped to the conjugate itself, T1 − n·P1 for the integer combination n nearest that estimate, when
  // one is nearest by far. ω1 is least accurate exactly where the trees could not go: on the opened bunny's
  // base, next to its rounded edge (a fold about 1.5 spacings across), the gradient stencil straddles the
  // fold, ω1 disagrees with the differences of T1 and F by 1.5-2× the tolerance above on most edges, and
  // four points filled by ∫ω1 sat 1.6-1.9 spacings off in θ1 (the "5-point defect", test_param_bunny_map).
  // T1 comes from the Laplacian, not from ω, and is smooth there.
  auto snapped = [&](int j, const Eigen::VectorXi& Nj, double estimate) {
    double best = std::numeric_limits<double>::infinity(), second = best, value = estimate;
    Eigen::VectorXi c = Eigen::VectorXi::Constant(nc, -1);
    for (;;) {
      const double v = form.T1[j] - (Nj + c).cast<double>().dot(P1), d = std::abs(v - estimate);
      if (d < best) second = best, best = d, value = v;
      else if (d < second) second = d;
      int a = 0;
      while (a < nc && c[a] == 1) c[a++] = -1;
      if (a == nc) break;
      ++c[a];
    }
    const double local = h * (w1[std::size_t(j)].norm() + 1e-3 * w_median);
    return best < 5 * local && second > 4 * best ? value : estimate;
  };
  std::vector<char> in_tree(n, 0);
  for (std::size_t i = 0; i < n; ++i) in_tree[i] = N[i].size() == nc;
  {
    std::queue<int> queue;
    for (std::size_t i = 0; i < n; ++i)
      if (in_tree[i]) queue.push(int(i));
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      for (int j : adj[std::size_t(i)]) {
        if (N[std::size_t(j)].size() || label[std::size_t(j)] != label[std::size_t(i)] || !same_piece(i, j)) continue;
        N[std::size_t(j)] = N[std::size_t(i)];
        T[std::size_t(j)] = snapped(j, N[std::size_t(j)],
                                    T[std::size_t(i)] + 0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(x[std::size_t(j)] - x[std::size_t(i)]));
        queue.push(j);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    require(N[i].size() == nc, "patches: the cylinder of the point at " + where(x[i]) + " is not connected");
  // The period of each cylinder: the mismatch T_i + ∫_i^j ω1 − T_j on the neighbour pairs that close a
  // cycle around it (0 on contractible cycles, ±P on the level circles). Measured without labels, then
  // snapped to the integer combination of the global periods it is (with zero θ2 period: a level curve).
  std::vector<std::vector<double>> closing(np_);
  const double small = 10 * h * w_median;
  for (std::size_t i = 0; i < n; ++i)
    for (int j : adj[i]) {
      if (label[std::size_t(j)] != label[i] || !same_piece(int(i), j)) continue;
      const double mis = T[i] + 0.5 * (w1[i] + w1[std::size_t(j)]).dot(x[std::size_t(j)] - x[i]) - T[std::size_t(j)];
      if (std::abs(mis) > small) closing[std::size_t(label[i])].push_back(std::abs(mis));
    }
  std::vector<Eigen::VectorXi> combos;
  {
    Eigen::VectorXi c = Eigen::VectorXi::Constant(nc, -1);
    for (;;) {
      if (!c.isZero() && std::abs(c.cast<double>().dot(C2)) < 0.5) combos.push_back(c);
      int j = 0;
      while (j < nc && c[j] == 1) c[j++] = -1;
      if (j == nc) break;
      ++c[j];
    }
  }
  // A piece that ends at a whole rim (one-signed ∂θ2/∂ν) is the rim's own cylinder: its level circles are
  // homologous to the rim, whose period is exact — the cut crossings of a walk around the rim times the
  // cuts' periods (θ1 is single valued on the cut surface). Measured on a unit sphere with 3 holes (6,000
  // points): the estimate from the 12 closing pairs of the cylinder at rim 0 was 1.495, its period 1.581,
  // and another rim's, 1.568, lay within 1 % of it: no snapping tolerance tells them apart.
  std::vector<double> rim_period(np_, 0);
  for (std::size_t l = 0; l < form.loops.size(); ++l) {
    const std::vector<int>& loop = form.loops[l];
    if (loop.empty() || !on_rim(std::size_t(loop.front()))) continue;
    Eigen::VectorXi N = Eigen::VectorXi::Zero(nc);
    for (std::size_t a = 0; a < loop.size(); ++a) N += jumps(loop[a], loop[(a + 1) % loop.size()]);
    const double P = std::abs(N.cast<double>().dot(P1));
    if (P > 0) rim_period[std::size_t(label[std::size_t(loop.front())])] = P;
  }
  std::vector<double> period(np_, 0);
  for (int k = 0; k < pieces; ++k) {
    const Vec3& at = x[std::size_t(root[std::size_t(k)])];
    std::vector<double>& m = closing[std::size_t(k)];
    if (m.empty())
      throw Error("patches: the piece of " + std::to_string(count[std::size_t(k)]) + " points at " + where(at) +
                  " between two critical levels of θ2 is not a cylinder (all its closed paths are contractible); the "
                  "zeros or the levels are inaccurate: resample more densely or use more neighbours");
    std::nth_element(m.begin(), m.begin() + std::ptrdiff_t(m.size() / 2), m.end());
    const double est = m[m.size() / 2];
    int odd = 0;
    for (double v : m)
      if (std::abs(v - est * std::round(v / est)) > 0.05 * est) ++odd;
    if (odd > int(m.size()) / 10)
      throw Error("patches: the piece of " + std::to_string(count[std::size_t(k)]) + " points at " + where(at) +
                  " between two critical levels of θ2 is not a cylinder (its closed paths have periods that are not "
                  "multiples of one); the zeros or the levels are inaccurate: resample more densely or use more "
                  "neighbours");
    double P = est, best = 0.02 * est;
    for (const Eigen::VectorXi& c : combos) {
      const double v = std::abs(c.cast<double>().dot(P1));
      if (std::abs(v - est) < best) best = std::abs(v - est), P = v;
    }
    if (P == est) {
      std::string known;
      for (int c = 0; c < nc; ++c) known += " " + std::to_string(P1[c]);
      log::detail("patches: cylinder period " + std::to_string(est) + " (" + std::to_string(m.size()) +
                  " closing pairs) matches no combination of the periods" + known);
    }
    if (rim_period[std::size_t(k)] > 0 && std::abs(rim_period[std::size_t(k)] - est) < 0.2 * est)
      P = rim_period[std::size_t(k)];
    period[std::size_t(k)] = P;
  }
  std::vector<double> start(np_);
  for (int k = 0; k < pieces; ++k) start[std::size_t(k)] = T[std::size_t(root[std::size_t(k)])];
  std::vector<Vec2> theta(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = label[i];
    const double P = period[std::size_t(k)], s = start[std::size_t(k)];
    theta[i] = Vec2(s + P * frac((T[i] - s) / P), u[i]);
  }

  // The θ2 sides of each piece: the critical levels that bound its interval, except where the piece ends
  // at a rim (a boundary loop, a level curve of θ2 in the genus-0 case): a free side at the rim's value.
  std::vector<double> bottom(np_), top(np_);
  std::vector<char> rim_bottom(np_, 0), rim_top(np_, 0);
  {
    std::vector<double> umin(np_, inf), umax(np_, -inf), rmin(np_, inf), rmax(np_, -inf);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = std::size_t(label[i]);
      umin[k] = std::min(umin[k], u[i]);
      umax[k] = std::max(umax[k], u[i]);
      if (on_rim(i)) rmin[k] = std::min(rmin[k], u[i]), rmax[k] = std::max(rmax[k], u[i]);
    }
    for (std::size_t k = 0; k < np_; ++k) {
      const int I = piece_interval[k];
      // A rim is a level curve of θ2 (Dirichlet values): it bounds the piece on the side its value is
      // nearer to (interior values may overshoot it slightly: the cotan operator has no maximum principle).
      if (rmin[k] <= rmax[k]) {
        rim_bottom[k] = rmin[k] - umin[k] < umax[k] - rmax[k];
        rim_top[k] = !rim_bottom[k];
      }
      bottom[k] = rim_bottom[k] ? umin[k] : interval_lo(I);
      top[k] = rim_top[k] ? umax[k] : interval_hi(I);
      if (!std::isfinite(bottom[k]) || !std::isfinite(top[k]))
        throw Error("patches: the piece of " + std::to_string(count[k]) + " points at " +
                    where(x[std::size_t(root[k])]) + " beyond the outermost critical level of θ2 does not end at a "
                    "boundary loop; the zeros are inaccurate: resample more densely or use more neighbours");
    }
  }

  // === 5. Seams: θ1 sides of each cylinder to each other; top sides to the bottoms of the pieces above.
  std::vector<std::vector<Crossing>> crossings(np_);
  for (std::size_t a = 0; a < n; ++a)
    for (int b : adj[a]) {
      int i = int(a), j = b;
      if (same_piece(i, j)) continue;
      const Vec3 dx = x[std::size_t(j)] - x[std::size_t(i)];
      Vec2 inc(0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(dx), 0.5 * (form.w2[std::size_t(i)] + form.w2[std::size_t(j)]).dot(dx));
      if (inc.y() < 0) std::swap(i, j), inc = -inc;
      const int ki = interval[std::size_t(i)], kj = interval[std::size_t(j)];
      if (kj != above(ki)) continue;  // jumps over a whole interval (a thin one): no side of A meets B here
      if (rim_top[std::size_t(label[std::size_t(i)])] || rim_bottom[std::size_t(label[std::size_t(j)])]) continue;
      Crossing cr;
      cr.along = theta[std::size_t(i)].x();
      cr.to = label[std::size_t(j)];
      cr.t1 = theta[std::size_t(j)].x() - theta[std::size_t(i)].x() - inc.x();
      crossings[std::size_t(label[std::size_t(i)])].push_back(cr);
    }
  // In θ1 units (before scaling) a translation error of about one spacing: tolerance 3 spacings.
  const double tol = 3 * h / sigma;
  // Free intervals of the sides at partial rims: consecutive loop points on the same side of the same piece,
  // their θ1 range (split where θ1 jumps by more than half the period: the piece's slice passes there).
  struct Free {
    int piece, side;  // side 2 (bottom) or 3 (top)
    double first, last;
  };
  std::vector<Free> frees;
  for (std::size_t l = 0; l < form.loops.size(); ++l) {
    if (rim_level[l] < 0) continue;
    const std::vector<int>& loop = form.loops[l];
    for (std::size_t a = 0; a < loop.size(); ++a) {
      const std::size_t i = std::size_t(loop[a]);
      const int piece = label[i], side = rim_side[i];
      const double t = theta[i].x();
      if (!frees.empty()) {
        Free& f = frees.back();
        const double P = period[std::size_t(piece)];
        if (a > 0 && f.piece == piece && f.side == side && std::min(std::abs(t - f.first), std::abs(t - f.last)) < 0.5 * P) {
          f.first = std::min(f.first, t), f.last = std::max(f.last, t);
          continue;
        }
      }
      frees.push_back({piece, side, t, t});
    }
  }
  for (const Free& f : frees)
    log::detail("patches: free interval of piece " + std::to_string(f.piece) + " side " + std::to_string(f.side) +
                ": θ1 " + std::to_string(f.first) + " .. " + std::to_string(f.last));
  std::vector<Seam> seams;
  for (int A = 0; A < pieces; ++A) {
    const double lo = start[std::size_t(A)], hi = lo + period[std::size_t(A)];
    {
      Seam s;  // the slice: θ1 min side ↔ θ1 max side
      s.patch_a = s.patch_b = A;
      s.side_a = 0;
      s.side_b = 1;
      s.translation = Vec2(period[std::size_t(A)], 0);
      s.from = bottom[std::size_t(A)];
      s.to = top[std::size_t(A)];
      seams.push_back(s);
    }
    if (rim_top[std::size_t(A)]) continue;  // a free side
    std::vector<std::pair<double, double>> free_top;  // free intervals of this top side (a partial rim)
    for (const Free& f : frees)
      if (f.piece == A && f.side == 3) free_top.push_back({f.first, f.last});
    auto& cr = crossings[std::size_t(A)];
    std::sort(cr.begin(), cr.end(), [](const Crossing& p, const Crossing& q) { return p.along < q.along; });
    struct Run {
      int to;
      std::vector<double> t1;
      double first, last;
    };
    // A free interval (its middle) between two crossings keeps them apart: they are not one run, nor folded
    // or merged across it.
    auto free_between = [&](double a, double b) {
      for (const auto& f : free_top)
        if (0.5 * (f.first + f.second) > a && 0.5 * (f.first + f.second) < b) return true;
      return false;
    };
    std::vector<Run> runs;
    for (const Crossing& c : cr) {
      if (runs.empty() || runs.back().to != c.to || std::abs(c.t1 - runs.back().t1.back()) > tol ||
          free_between(runs.back().last, c.along))
        runs.push_back({c.to, {}, c.along, c.along});
      runs.back().t1.push_back(c.t1);
      runs.back().last = c.along;
    }
    // Runs of fewer than 3 pairs are contacts at a zero's image (a corner) or noise; then equal
    // neighbours rejoin. So are runs inside a free interval (pairs next to the rim, on both sides of the
    // level near a rim zero).
    auto inside_free = [&](const Run& r) {
      for (const auto& f : free_top)
        if (r.first >= f.first - tol && r.last <= f.second + tol) return true;
      return false;
    };
    runs.erase(std::remove_if(runs.begin(), runs.end(), [&](const Run& r) { return r.t1.size() < 3 || inside_free(r); }),
               runs.end());
    // A short run between two runs of the same neighbour and translation is the two alternating where
    // the pairs straddle a zero's image (measured: 0.2 spacing long): fold it into them.
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t r = 1; r + 1 < runs.size(); ++r) {
        const Run &a = runs[r - 1], &b = runs[r + 1];
        if (a.to != b.to || std::abs(a.t1.back() - b.t1.front()) > tol || runs[r].last - runs[r].first > tol ||
            free_between(a.last, b.first))
          continue;
        runs.erase(runs.begin() + std::ptrdiff_t(r));
        changed = true;
        break;
      }
    }
    std::vector<Run> merged;
    for (Run& r : runs) {
      if (!merged.empty() && merged.back().to == r.to && std::abs(merged.back().t1.back() - r.t1.front()) <= tol &&
          !free_between(merged.back().last, r.first)) {
        merged.back().t1.insert(merged.back().t1.end(), r.t1.begin(), r.t1.end());
        merged.back().last = r.last;
      } else {
        merged.push_back(std::move(r));
      }
    }
    if (merged.empty() && free_top.empty())
      throw Error("patches: no neighbour pair crosses the top side of the cylinder at " +
                  where(x[std::size_t(root[std::size_t(A)])]) + "; its seams cannot be measured");
    // Where a glued interval ends: half way to the next run, or at the rim where a free interval lies
    // between (the two meet at a rim zero's image).
    auto end_after = [&](std::size_t r) {
      const double a = merged[r].last, b = r + 1 == merged.size() ? hi : merged[r + 1].first;
      double e = r + 1 == merged.size() ? hi : 0.5 * (a + b);
      for (const auto& f : free_top)
        if (f.second >= a - tol && f.first <= b + tol && f.second > f.first) e = std::min(e, std::max(a, f.first));
      return e;
    };
    auto start_before = [&](std::size_t r) {
      const double b = merged[r].first, a = r == 0 ? lo : merged[r - 1].last;
      double e = r == 0 ? lo : 0.5 * (a + b);
      for (const auto& f : free_top)
        if (f.first <= b + tol && f.second >= a - tol && f.second > f.first) e = std::max(e, std::min(b, f.second));
      return e;
    };
    for (std::size_t r = 0; r < merged.size(); ++r) {
      std::vector<double>& t = merged[r].t1;
      std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
      Seam s;
      s.patch_a = A;
      s.side_a = 3;
      s.patch_b = merged[r].to;
      s.side_b = 2;
      s.translation = Vec2(t[t.size() / 2], bottom[std::size_t(s.patch_b)] - top[std::size_t(A)]);
      s.from = start_before(r);
      s.to = end_after(r);
      log::detail("patches: seam " + std::to_string(A) + " top → " + std::to_string(s.patch_b) + " bottom, θ1 " +
                  std::to_string(s.from) + " .. " + std::to_string(s.to) + " (crossings " +
                  std::to_string(merged[r].first) + " .. " + std::to_string(merged[r].last) + "), translation " +
                  std::to_string(s.translation.x()) + " of period " + std::to_string(period[std::size_t(A)]));
      // The first and last intervals run to the ends of the side; their image may then pass the end of the
      // other side by the translation's offset (a side glued across its own slice, the torus with holes:
      // measured 0.8 spacing). That part continues through the other piece's slice: a seam of its own,
      // translated by that piece's period.
      const double lo_b = start[std::size_t(s.patch_b)], P_b = period[std::size_t(s.patch_b)];
      const double cut_lo = lo_b - s.translation.x(), cut_hi = lo_b + P_b - s.translation.x();
      if (s.from < cut_lo && s.to > cut_lo) {
        Seam wrapped = s;
        wrapped.to = cut_lo;
        wrapped.translation.x() += P_b;
        seams.push_back(wrapped);
        s.from = cut_lo;
      }
      if (s.to > cut_hi && s.from < cut_hi) {
        Seam wrapped = s;
        wrapped.from = cut_hi;
        wrapped.translation.x() -= P_b;
        seams.push_back(wrapped);
        s.to = cut_hi;
      }
      seams.push_back(s);
    }
  }

  // === 6. Layout: the rectangles apart in the plane (each patch's θ is only defined up to a translation;
  // the seams carry the offsets). The intervals are stacked along θ2, the pieces of one interval side by
  // side along θ1, a gap of 5 % of the longest period between any two.
  std::vector<Vec2> offset(np_, Vec2::Zero());
  {
    double longest = 0;
    for (double P : period) longest = std::max(longest, P);
    const double gap = 0.05 * longest;
    double cursor_y = 0;
    for (int I = 0; I < intervals; ++I) {
      double lo_y = inf, hi_y = -inf, cursor_x = 0;
      for (int k = 0; k < pieces; ++k)
        if (piece_interval[std::size_t(k)] == I) lo_y = std::min(lo_y, bottom[std::size_t(k)]), hi_y = std::max(hi_y, top[std::size_t(k)]);
      if (!(lo_y < hi_y)) continue;
      for (int k = 0; k < pieces; ++k) {
        if (piece_interval[std::size_t(k)] != I) continue;
        offset[std::size_t(k)] = Vec2(cursor_x - start[std::size_t(k)], cursor_y - lo_y);
        cursor_x += period[std::size_t(k)] + gap;
      }
      cursor_y += hi_y - lo_y + gap;
    }
  }
  for (std::size_t i = 0; i < n; ++i) theta[i] += offset[std::size_t(label[i])];
  for (Seam& s : seams) {
    const Vec2 oa = offset[std::size_t(s.patch_a)], ob = offset[std::size_t(s.patch_b)];
    s.translation += ob - oa;  // θ_b + o_b = (θ_a + o_a) + t + o_b − o_a
    const double along = s.side_a >= 2 ? oa.x() : oa.y();
    s.from += along;
    s.to += along;
  }

  // === 7. Output, scaled by σ (mean λ = 1).
  // λ → ∞ at a zero (ds = λ|dθ|, |dθ| = |ω| ds); the least-squares Jacobian within a few spacings of it
  // measures the stencil, not the map (the same points are left out of the distortion). Capped there at
  // the largest λ on the ring just outside: the shell's quadtree refines by the largest λ of a bin, and the
  // zero's own estimate (25 × the typical λ on the 10,000-point double torus) refined its cell below the
  // points' spacing in θ: at 1,600 nodes a node there had one cloud point in its support, with weight zero
  // ("node 195 influences no cloud point").
  std::vector<double> lambda = q.lambda;
  for (int z : zero_points) {
    const Vec3& at = x[std::size_t(z)];
    double cap = 0;
    for (int i : cloud.tree().radius(at, 4.5 * h))
      if ((x[std::size_t(i)] - at).norm() >= 3 * h) cap = std::max(cap, q.lambda[std::size_t(i)]);
    if (cap > 0)
      for (int i : cloud.tree().radius(at, 3 * h)) lambda[std::size_t(i)] = std::min(lambda[std::size_t(i)], cap);
  }
  out.theta.resize(n);
  out.patch = label;
  out.lambda.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.theta[i] = sigma * theta[i];
    out.lambda[i] = lambda[i] / sigma;
  }
  out.distortion = q.distortion;
  out.distortion_mean = q.mean;
  out.distortion_p95 = q.p95;
  out.distortion_max = q.max;
  out.patches.assign(np_, Patch{});
  for (int k = 0; k < pieces; ++k) {
    Patch& p = out.patches[std::size_t(k)];
    p.kind = "cylinder";
    const Vec2 o = offset[std::size_t(k)];
    p.domain = Eigen::AlignedBox2d(sigma * (o + Vec2(start[std::size_t(k)], bottom[std::size_t(k)])),
                                   sigma * (o + Vec2(start[std::size_t(k)] + period[std::size_t(k)], top[std::size_t(k)])));
  }
  for (std::size_t i = 0; i < n; ++i) out.patches[std::size_t(label[i])].points.push_back(int(i));
  for (Seam& s : seams) {
    s.translation *= sigma;
    s.from *= sigma;
    s.to *= sigma;
  }
  out.seams = std::move(seams);
  out.zeros = zero_points;
  out.omega1.resize(n);
  out.omega2.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.omega1[i] = sigma * w1[i], out.omega2[i] = sigma * form.w2[i];
  log::detail("patches: " + std::to_string(pieces) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
              std::to_string(m) + " critical levels");
  return sigma;
}

}  // namespace

void decompose_into_patches(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                            const HomologyBasis& hb, const PatchOptions& options, const HarmonicOptions& solver_options,
                            Parameterization& out) {
  log::ScopedTimer timer("patch decomposition (genus >= 2)");
  const int g = hb.genus, g2 = 2 * g;
  const std::size_t n = cloud.size();
  require(g >= 2, "patches: the decomposition into cylinders is for closed surfaces of genus >= 2");
  require(int(hb.functions.size()) == g2 && int(hb.forms.size()) == g2 && int(hb.cuts.size()) == g2,
          "patches: the homology basis lacks its forms");
  const Points& x = cloud.positions();
  const Points& normals = cloud.normals();
  const double h = cloud.spacing();

  // === 1. The form: ω2 with integer periods (closed integral curves of ω1), 2g − 2 zeros.
  std::vector<std::vector<int>> candidates;
  if (!options.form.empty()) {
    require(int(options.form.size()) == g2, "parameterization: a genus-" + std::to_string(g) + " surface needs " +
                                                std::to_string(g2) + " integer coefficients for the form (got " +
                                                std::to_string(options.form.size()) + ")");
    require(std::any_of(options.form.begin(), options.form.end(), [](int v) { return v != 0; }),
            "parameterization: the form's coefficients are all zero");
    candidates.push_back(options.form);
  } else {
    // Every combination with coefficients in {-1, 0, 1} (up to sign), most uniform |ω| first: a single
    // basis form is dual to a loop on one handle and nearly vanishes on the others (measured on the double
    // torus: θ2 varies by 1e-4 of its period over the far handle, both zeros sit there, λ is huge there).
    candidates = uniform_integer_combinations(hb.forms, 6);
  }
  // Each admissible candidate is integrated (θ1 = ∫ω1, ω1 = −*ω2, least squares on the surface cut along
  // every homology loop, periods unknown; one factorization for all). The rms residual of that fit says
  // whether ω1 is closed, i.e. ω2 co-closed: a form built on a cut with label conflicts (homology.h,
  // label_conflicts) is not, and its map came out with a distortion of 3 (8,000-point double torus, seed
  // 2: residual 0.29 spacing·|ω| against 0.004 for the other forms). The first candidate (most uniform)
  // with a small residual is kept, else the one with the smallest.
  std::vector<EdgeJumps> J;
  for (const Cut& cut : hb.cuts) J.push_back(jumps_from_cut(lap, cut));
  const HarmonicSolver solver(lap, {}, solver_options);
  Form best;
  best.gap = -1;
  Points w1;
  Integral I1;
  double best_residual = std::numeric_limits<double>::infinity();
  std::string failures;
  for (const auto& c : candidates) {
    Form f;
    f.c = c;
    f.F = Eigen::VectorXd::Zero(Eigen::Index(n));
    f.w2.assign(n, Vec3::Zero());
    for (int j = 0; j < g2; ++j) {
      if (c[std::size_t(j)] == 0) continue;
      f.F += double(c[std::size_t(j)]) * hb.functions[std::size_t(j)];
      for (std::size_t i = 0; i < n; ++i) f.w2[i] += double(c[std::size_t(j)]) * hb.forms[std::size_t(j)][i];
    }
    try {
      f.zeros = find_zeros(cloud, f.w2, 2 * g - 2);
    } catch (const Error& e) {
      failures += std::string("; ") + e.what();
      continue;
    }
    f.levels = critical_levels(f.F, f.zeros, options.same_level);
    f.gap = smallest_gap(f.levels);
    if (f.gap < options.min_gap) {
      failures += "; critical levels " + std::to_string(f.gap) + " apart (thinner than min_gap)";
      continue;
    }
    Points v(n);
    std::vector<double> mag(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = -normals[i].cross(f.w2[i]), mag[i] = v[i].norm();
    std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(n / 2), mag.end());
    Integral I = integrate_least_squares(solver, x, v, J);
    const double residual = I.rms_residual / (h * mag[n / 2]);
    log::detail("patches: candidate form with " + std::to_string(f.levels.size()) + " critical levels, smallest gap " +
                std::to_string(f.gap) + ", integration residual " + std::to_string(residual) + " spacing·|ω|");
    if (residual < best_residual) {
      best_residual = residual;
      best = std::move(f);
      w1 = std::move(v);
      I1 = std::move(I);
    }
    if (residual < options.max_residual) break;
  }
  if (best.gap < 0)
    throw Error("patches: no combination of the basis forms has the " + std::to_string(2 * g - 2) +
                " zeros a genus-" + std::to_string(g) + " surface requires, with critical levels at least " +
                std::to_string(options.min_gap) + " of the period apart" + failures);
  if (best_residual > options.fail_residual)
    throw Error("patches: every candidate 1-form integrates with an rms residual of at least " +
                std::to_string(best_residual) + " spacing·|ω| (bound " + std::to_string(options.fail_residual) +
                "): the harmonic forms are not co-closed, most likely because two strands of a homology loop run "
                "closer than the cut band and its labels conflict; resample more densely or use fewer operator "
                "neighbours");
  LevelForm level;
  level.F = best.F;
  level.circular = true;
  level.w1 = std::move(w1);
  level.w2 = best.w2;
  level.T1 = I1.theta;
  level.p1 = I1.periods;
  for (int c : best.c) level.c2.push_back(double(c));
  for (const ZeroPoint& z : best.zeros.zeros) level.zeros.push_back(z.point);
  level.levels = best.levels;
  const double sigma = cut_into_cylinders(cloud, grad, hb.cuts, level, options, out);
  // Periods of ω on the loops: ∮_{γ_i} (Σ_j p_j ω_j) = Σ_j I_ij p_j.
  out.periods.clear();
  const Eigen::MatrixXd I = hb.intersection.cast<double>();
  Eigen::VectorXd P1(g2), C2(g2);
  for (int c = 0; c < g2; ++c) P1[c] = I1.periods[std::size_t(c)], C2[c] = double(best.c[std::size_t(c)]);
  for (int i = 0; i < g2; ++i) out.periods.push_back({sigma * I.row(i).dot(P1), sigma * I.row(i).dot(C2)});
  out.basis = hb.forms;
  out.combination.assign(I1.periods.begin(), I1.periods.end());  // ω1 = Σ p_j ω_j: the form with the same periods
  for (double& c : out.combination) c *= sigma;
  timer.set_extra(std::to_string(out.patches.size()) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
                  std::to_string(level.levels.size()) + " critical levels");
}

void decompose_boundary_forms(const pointcloud::Cloud& cloud, const GradientOperator& grad, const FormsChart& fc,
                              const std::vector<std::vector<int>>& loops, const PatchOptions& options,
                              Parameterization& out) {
  log::ScopedTimer timer("patch decomposition (genus 0)");
  const std::size_t n = cloud.size(), b = loops.size();
  require(b >= 3, "patches: the genus-0 decomposition is for surfaces with at least 3 boundary loops");
  require(fc.chart.theta.size() == n && fc.slit_cuts.size() == b - 1 && fc.slits.size() == b - 1,
          "patches: the boundary-forms chart does not match the cloud");
  const Chart& ch = fc.chart;
  // The zeros of ω: 2g − 2 + b = b − 2 with multiplicity (saddles of the combined boundary function).
  if (ch.zeros.size() != b - 2)
    throw Error("patches: the combined boundary form has " + std::to_string(ch.zeros.size()) +
                " zeros found by index, a genus-0 surface with " + std::to_string(b) + " boundaries has " +
                std::to_string(b - 2) + " (2g - 2 + b); a zero closer to a boundary than its ring is not detected. "
                "Cut the holes farther apart or give other combine coefficients");
  LevelForm level;
  level.circular = false;
  level.F.resize(Eigen::Index(n));
  level.T1.resize(Eigen::Index(n));
  for (std::size_t i = 0; i < n; ++i) {
    level.F[Eigen::Index(i)] = ch.theta[i].x();    // the boundary function: θ2 of the patches
    level.T1[Eigen::Index(i)] = -ch.theta[i].y();  // its conjugate, negated: θ1 (orientation kept)
  }
  level.w2 = ch.omega1;
  level.w1.resize(n);
  for (std::size_t i = 0; i < n; ++i) level.w1[i] = -ch.omega2[i];  // ω1 = −*ω2
  for (const Vec2& s : fc.slits) level.p1.push_back(-s.y()), level.c2.push_back(s.x());
  double lo = level.F.minCoeff(), hi = level.F.maxCoeff();
  const double range = hi - lo;
  require(range > 0, "patches: the combined boundary function is constant");
  std::vector<double> v;
  for (int z : ch.zeros) {
    if (std::find(level.zeros.begin(), level.zeros.end(), z) == level.zeros.end()) level.zeros.push_back(z);
    v.push_back(level.F[z]);
  }
  std::sort(v.begin(), v.end());
  for (double l : v)
    if (level.levels.empty() || l - level.levels.back() >= options.same_level * range) level.levels.push_back(l);
  for (std::size_t k = 1; k < level.levels.size(); ++k)
    if (level.levels[k] - level.levels[k - 1] < options.min_gap * range)
      throw Error("patches: two critical levels of the boundary function are " +
                  std::to_string((level.levels[k] - level.levels[k - 1]) / range) + " of its range apart (min_gap " +
                  std::to_string(options.min_gap) + "): the cylinder between them would be too thin; give other "
                  "combine coefficients");
  level.rim.assign(n, 0);
  for (std::size_t l = 0; l < b; ++l)
    for (int i : loops[l]) level.rim[std::size_t(i)] = int(l) + 1;
  level.loops = loops;
  const double sigma = cut_into_cylinders(cloud, grad, fc.slit_cuts, level, options, out);
  // ω = ω1 + iω2 around boundary loop l ≥ 1 (the loops the cuts start from): ∮ω1 = −P_l, ∮ω2 = 0 (exact).
  out.periods.clear();
  for (const Vec2& s : fc.slits) out.periods.push_back({-sigma * s.y(), sigma * s.x()});
  out.basis = fc.basis;
  out.combination = fc.combination;  // ω2 = σ Σ c_k ∇f_k
  for (double& c : out.combination) c *= sigma;
  timer.set_extra(std::to_string(out.patches.size()) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
                  std::to_string(level.levels.size()) + " critical levels");
}

}  // namespace ps::param

namespace ps::param {

void decompose_with_boundaries(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                               const HomologyBasis& hb, const PatchOptions& options,
                               const HarmonicOptions& solver_options, Parameterization& out) {
  log::ScopedTimer timer("patch decomposition (genus >= 1 with boundaries)");
  const int g = hb.genus, g2 = 2 * g, b = hb.boundaries, nl = int(hb.loops.size());
  const std::size_t n = cloud.size();
  const auto& loops = cloud.boundaries().loops;
  require(g >= 1 && b >= 1, "patches: this decomposition is for genus >= 1 with boundaries");
  require(int(loops.size()) == b && nl == g2 + b - 1 && int(hb.functions.size()) == nl && int(hb.cuts.size()) == nl &&
              hb.symplectic.rows() == nl && int(hb.boundary_functions.size()) == b - 1,
          "patches: the homology basis does not match the cloud's " + std::to_string(loops.size()) + " boundaries");
  const Points& x = cloud.positions();
  const Points& normals = cloud.normals();
  const double h = cloud.spacing();

  // === 1. The handle forms (canonical rows a_k, b_k of the symplectic basis) and their functions: each
  // Σ_j S_kj f_j, jump S_kj across cut j, 0 on every rim.
  std::vector<Points> handle(std::size_t(g2), Points(n, Vec3::Zero()));
  std::vector<Eigen::VectorXd> handle_f(std::size_t(g2), Eigen::VectorXd::Zero(Eigen::Index(n)));
  for (int k = 0; k < g2; ++k)
    for (int j = 0; j < nl; ++j) {
      const int c = hb.symplectic(k, j);
      if (!c) continue;
      handle_f[std::size_t(k)] += double(c) * hb.functions[std::size_t(j)];
      for (std::size_t i = 0; i < n; ++i) handle[std::size_t(k)][i] += double(c) * hb.forms[std::size_t(j)][i];
    }
  std::vector<double> d0 = options.boundary;
  require(d0.empty() || int(d0.size()) == b - 1, "parameterization: a surface with " + std::to_string(b) +
                                                     " boundaries takes " + std::to_string(b - 1) +
                                                     " boundary-form coefficients after the handle ones");
  d0.resize(std::size_t(b - 1), 0.0);
  std::vector<std::vector<int>> candidates;
  if (!options.form.empty()) {
    require(int(options.form.size()) == g2, "parameterization: a genus-" + std::to_string(g) + " surface needs " +
                                                std::to_string(g2) + " integer coefficients for the handle forms (got " +
                                                std::to_string(options.form.size()) + ")");
    require(std::any_of(options.form.begin(), options.form.end(), [](int v) { return v != 0; }),
            "parameterization: the handle forms' coefficients are all zero");
    candidates.push_back(options.form);
  } else {
    candidates = uniform_integer_combinations(handle, 6);
  }
  // The boundary coefficients are the given ones (default 0). Searched over {0, ±0.5} per rim and ranked by
  // the uniformity of |ω|, they helped on 3 of 7 two-hole tori and hurt on 4 (mean σ1/σ2 1.0342 → 1.0978 on
  // one): not a default (docs/param.md).
  struct Choice {
    std::vector<int> c;
    std::vector<double> d;
  };
  // θ2 = Σ c_k h_k + Σ d_l f_l and its gradient ω2.
  auto combined = [&](const std::vector<int>& c, const std::vector<double>& d, Eigen::VectorXd& F, Points& w2) {
    F = Eigen::VectorXd::Zero(Eigen::Index(n));
    w2.assign(n, Vec3::Zero());
    for (int k = 0; k < g2; ++k) {
      if (!c[std::size_t(k)]) continue;
      F += double(c[std::size_t(k)]) * handle_f[std::size_t(k)];
      for (std::size_t i = 0; i < n; ++i) w2[i] += double(c[std::size_t(k)]) * handle[std::size_t(k)][i];
    }
    for (int l = 0; l + 1 < b; ++l) {
      if (d[std::size_t(l)] == 0) continue;
      F += d[std::size_t(l)] * hb.boundary_functions[std::size_t(l)];
      for (std::size_t i = 0; i < n; ++i) w2[i] += d[std::size_t(l)] * hb.boundary_forms[std::size_t(l)][i];
    }
  };
  std::vector<Choice> choices;
  for (const auto& c : candidates) choices.push_back({c, d0});

  // θ1 = ∫ω1 needs the surface cut along every homology loop, and with b >= 2 also from each rim l >= 1 to
  // rim 0: ω1 = −*∇θ2 has the flux of θ2 through rim l as its period around it, which no closed loop's cut
  // is crossed by (the rims are in the radical of the intersection form).
  std::vector<Cut> cuts = hb.cuts;
  if (b >= 2) {
    const double band = stencil_band(cloud, std::max(lap.k, grad.k()));
    for (int l = 1; l < b; ++l)
      cuts.push_back(cut_along_path(cloud, shortest_path(cloud, 8, loops[std::size_t(l)], loops[0]), band));
  }
  std::vector<EdgeJumps> J;
  for (const Cut& cut : cuts) J.push_back(jumps_from_cut(lap, cut));
  const HarmonicSolver solver(lap, {}, solver_options);
  std::vector<int> rim_of(n, 0);
  std::vector<char> near_rim(n, 0);
  for (int l = 0; l < b; ++l)
    for (int i : loops[std::size_t(l)]) {
      rim_of[std::size_t(i)] = l + 1;
      for (int q : cloud.tree().radius(x[std::size_t(i)], 3 * h)) near_rim[std::size_t(q)] = 1;
    }
  // The rms residual of the integration over the Laplacian's edges away from the rims: next to a rim the
  // one-sided gradient stencils are off and the residual there grows with the form's flux through the rim
  // (measured on the torus with two holes, 6,000 points: 0.002 for a loop form with flux 0.02, 0.012 for
  // the boundary form with flux 0.86, in model units), which says nothing about whether ω1 is closed.
  auto interior_residual = [&](const Integral& I, const Points& w) {
    double sum = 0;
    std::size_t cnt = 0;
    for (int col = 0; col < lap.L.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(lap.L, col); it; ++it) {
        const int i = int(it.row()), j = int(it.col());
        if (i == j || near_rim[std::size_t(i)] || near_rim[std::size_t(j)]) continue;
        double d = I.theta[j] - I.theta[i] - 0.5 * (w[std::size_t(i)] + w[std::size_t(j)]).dot(x[std::size_t(j)] - x[std::size_t(i)]);
        for (std::size_t c = 0; c < cuts.size(); ++c) d -= cuts[c].jump(i, j) * I.periods[c];
        sum += d * d;
        ++cnt;
      }
    return cnt ? std::sqrt(sum / double(cnt)) : 0.0;
  };

  struct Candidate {
    std::vector<int> c;
    std::vector<double> d;
    Eigen::VectorXd F;
    Points w1, w2;
    ZeroPoints zeros;
    std::vector<char> partial;
    std::vector<double> levels;
    Integral I;
    double residual = std::numeric_limits<double>::infinity();
  };
  std::string failures;
  // The decomposition of one candidate into `out`; throws (naming the piece) when a piece is not a cylinder
  // or a seam cannot be measured: then the next candidate is tried.
  auto finish = [&](const Candidate& best) {
    LevelForm level;
    level.F = best.F;
    level.circular = true;
    level.w1 = best.w1;
    level.w2 = best.w2;
    level.T1 = best.I.theta;
    level.p1 = best.I.periods;
    for (int j = 0; j < nl; ++j) {
      int c2 = 0;
      for (int k = 0; k < g2; ++k) c2 += best.c[std::size_t(k)] * hb.symplectic(k, j);
      level.c2.push_back(double(c2));
    }
    for (int l = 1; l < b; ++l) level.c2.push_back(0.0);  // the rim-to-rim path cuts: θ2 is single valued there
    for (const ZeroPoint& z : best.zeros.zeros) level.zeros.push_back(z.point);
    level.rim_zeros = best.zeros.boundary_points;
    level.levels = best.levels;
    level.rim = rim_of;
    level.loops = loops;
    level.partial = best.partial;
    const double sigma = cut_into_cylinders(cloud, grad, cuts, level, options, out);
    // Periods of ω = ω1 + iω2: on the canonical loops a_k, b_k (line integrals along the traced loops), then
    // around rims 1 .. b − 1.
    out.periods.clear();
    for (int k = 0; k < g2; ++k) {
      double p1 = 0, p2 = 0;
      for (int j = 0; j < nl; ++j) {
        const int c = hb.symplectic(k, j);
        if (!c) continue;
        p1 += c * loop_integral(hb.loops[std::size_t(j)].nearest, x, best.w1);
        p2 += c * loop_integral(hb.loops[std::size_t(j)].nearest, x, best.w2);
      }
      out.periods.push_back({sigma * p1, sigma * p2});
    }
    for (int l = 1; l < b; ++l)
      out.periods.push_back({sigma * loop_integral(loops[std::size_t(l)], x, best.w1),
                             sigma * loop_integral(loops[std::size_t(l)], x, best.w2)});
    out.basis = holomorphic_basis(hb);
    out.combination.clear();  // ω2 = ∇θ2 = σ (Σ c_k ω_k + Σ d_l ∇f_l): handle coefficients, then boundary ones
    for (int c : best.c) out.combination.push_back(sigma * c);
    for (double v : best.d) out.combination.push_back(sigma * v);
    timer.set_extra(std::to_string(out.patches.size()) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
                    std::to_string(level.levels.size()) + " critical levels, " + std::to_string(level.rim_zeros.size()) +
                    " rim zeros");
  };
  std::vector<Candidate> rest;  // integrated, but with a residual above max_residual: tried last, best first
  bool any_zeros = false;
  for (const auto& ch : choices) {
    Candidate f;
    f.c = ch.c;
    f.d = ch.d;
    combined(f.c, f.d, f.F, f.w2);
    try {
      f.zeros = find_zeros(cloud, f.w2, 2 * g - 2 + b);
    } catch (const Error& e) {
      failures += std::string("; ") + e.what();
      continue;
    }
    // Critical levels: the interior zeros' and those of the rims that carry zeros (a rim's value exactly:
    // its points are Dirichlet points, they must sit on the level they split).
    f.partial.assign(std::size_t(b), 0);
    for (int z : f.zeros.boundary_points) f.partial[std::size_t(rim_of[std::size_t(z)] - 1)] = 1;
    std::vector<std::pair<double, int>> v;  // (level mod 1, 1 for a rim)
    for (const ZeroPoint& z : f.zeros.zeros) v.push_back({frac(f.F[z.point]), 0});
    for (int l = 0; l < b; ++l)
      if (f.partial[std::size_t(l)]) v.push_back({frac(f.F[loops[std::size_t(l)].front()]), 1});
    std::sort(v.begin(), v.end());
    std::vector<std::pair<double, int>> kept;
    for (const auto& e : v) {
      if (!kept.empty() && e.first - kept.back().first < options.same_level) {
        if (e.second) kept.back() = e;  // a rim's value wins
        continue;
      }
      kept.push_back(e);
    }
    if (kept.size() > 1 && kept.front().first + 1 - kept.back().first < options.same_level) {
      if (kept.back().second && !kept.front().second) kept.front() = kept.back();  // a rim's value wins
      kept.pop_back();
      std::sort(kept.begin(), kept.end());
    }
    for (const auto& e : kept) f.levels.push_back(e.first);
    const double gap = smallest_gap(f.levels);
    if (f.levels.empty() || gap < options.min_gap) {
      failures += "; critical levels " + std::to_string(gap) + " apart (thinner than min_gap)";
      continue;
    }
    f.w1.resize(n);
    std::vector<double> mag(n);
    for (std::size_t i = 0; i < n; ++i) f.w1[i] = -normals[i].cross(f.w2[i]), mag[i] = f.w1[i].norm();
    std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(n / 2), mag.end());
    f.I = integrate_least_squares(solver, x, f.w1, J);
    f.residual = interior_residual(f.I, f.w1) / (h * mag[n / 2]);
    log::detail("patches: candidate form with " + std::to_string(f.zeros.count) + " interior zeros, " +
                std::to_string(f.zeros.on_boundary) + " on the rims, " + std::to_string(f.levels.size()) +
                " critical levels, smallest gap " + std::to_string(gap) + ", integration residual " +
                std::to_string(f.residual) + " spacing·|ω|");
    any_zeros = true;
    if (f.residual < options.max_residual) {
      try {
        finish(f);
        return;
      } catch (const Error& e) {
        failures += std::string("; ") + e.what();
        continue;
      }
    }
    rest.push_back(std::move(f));
  }
  std::sort(rest.begin(), rest.end(), [](const Candidate& a, const Candidate& b) { return a.residual < b.residual; });
  for (const Candidate& f : rest) {
    if (f.residual > options.fail_residual) break;
    try {
      finish(f);
      return;
    } catch (const Error& e) {
      failures += std::string("; ") + e.what();
    }
  }
  if (!any_zeros)
    throw Error("patches: no combination of the handle forms has the " + std::to_string(2 * g - 2 + b) +
                " zeros (2g - 2 + b, rim zeros counting one half) a genus-" + std::to_string(g) + " surface with " +
                std::to_string(b) + " boundaries requires, with critical levels at least " +
                std::to_string(options.min_gap) + " of the period apart" + failures);
  if (!rest.empty() && rest.front().residual > options.fail_residual)
    throw Error("patches: every candidate 1-form integrates with an rms residual of at least " +
                std::to_string(rest.front().residual) + " spacing·|ω| (bound " + std::to_string(options.fail_residual) +
                "): the harmonic forms are not co-closed; resample more densely or use fewer operator neighbours" +
                failures);
  throw Error("patches: no candidate 1-form decomposes into cylinders" + failures);
}

}  // namespace ps::param
