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
#include "core/param/chart.h"
#include "core/param/integrate.h"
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

// A crossing of a critical level between two neighbours: from patch A's top side to patch B's bottom side.
struct Crossing {
  double along = 0;   // θ1 of the lower point in A's coordinates
  int to = -1;        // B
  double t1 = 0;      // θ1 translation A → B
};

}  // namespace

void decompose_into_patches(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                            const HomologyBasis& hb, const PatchOptions& options, const HarmonicOptions& solver_options,
                            Parameterization& out) {
  log::ScopedTimer timer("patch decomposition");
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
    std::vector<std::pair<double, std::vector<int>>> scored;
    std::vector<int> c(std::size_t(g2), -1);
    std::vector<double> logs(n);
    for (;;) {
      int first = 0;
      while (first < g2 && c[std::size_t(first)] == 0) ++first;
      if (first < g2 && c[std::size_t(first)] > 0) {
        for (std::size_t i = 0; i < n; ++i) {
          Vec3 w = Vec3::Zero();
          for (int j = 0; j < g2; ++j)
            if (c[std::size_t(j)]) w += double(c[std::size_t(j)]) * hb.forms[std::size_t(j)][i];
          logs[i] = std::log(w.norm() + 1e-300);
        }
        // Variance of log|ω| with the weakest 2 % (the zeros' neighbourhoods) left out.
        std::vector<double> sorted = logs;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t from = n / 50;
        double mean = 0, var = 0;
        for (std::size_t i = from; i < n; ++i) mean += sorted[i];
        mean /= double(n - from);
        for (std::size_t i = from; i < n; ++i) var += (sorted[i] - mean) * (sorted[i] - mean);
        scored.push_back({var / double(n - from), c});
      }
      int j = 0;
      while (j < g2 && c[std::size_t(j)] == 1) c[std::size_t(j++)] = -1;
      if (j == g2) break;
      ++c[std::size_t(j)];
    }
    std::sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < scored.size() && k < 6; ++k) candidates.push_back(scored[k].second);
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
  const Form& form = best;
  const int m = int(form.levels.size());
  const std::vector<double>& p1 = I1.periods;

  // Conformal factor and distortion of the multivalued map (θ1, θ2) with the cuts' jumps as slits:
  // the same Jacobians as the patches' (they differ from it by translations only).
  std::vector<Vec2> global(n);
  for (std::size_t i = 0; i < n; ++i) global[i] = Vec2(I1.theta[Eigen::Index(i)], form.F[Eigen::Index(i)]);
  std::vector<Vec2> slits;
  for (int j = 0; j < g2; ++j) slits.push_back(Vec2(p1[std::size_t(j)], double(form.c[std::size_t(j)])));
  std::vector<int> zero_points;
  for (const ZeroPoint& z : form.zeros.zeros) zero_points.push_back(z.point);
  const MapQuality q = map_quality(cloud, grad, global, {}, zero_points, 3 * h, hb.cuts, slits);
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
  const double base = form.levels.front();
  std::vector<double> lv(std::size_t(m) + 1);
  for (int k = 0; k < m; ++k) lv[std::size_t(k)] = frac(form.levels[std::size_t(k)] - base);
  lv[std::size_t(m)] = 1;
  std::vector<double> u(n);
  std::vector<int> interval(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = frac(form.F[Eigen::Index(i)] - base);
    interval[i] = int(std::upper_bound(lv.begin(), lv.end() - 1, u[i]) - lv.begin()) - 1;
  }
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
  auto same_piece = [&](int i, int j) {
    return interval[std::size_t(i)] == interval[std::size_t(j)] && std::abs(u[std::size_t(i)] - u[std::size_t(j)]) < 0.5;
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
    Eigen::VectorXi v(g2);
    for (int c = 0; c < g2; ++c) v[c] = hb.cuts[std::size_t(c)].jump(i, j);
    return v;
  };
  Eigen::VectorXd P1(g2), C2(g2);
  for (int c = 0; c < g2; ++c) P1[c] = p1[std::size_t(c)], C2[c] = double(form.c[std::size_t(c)]);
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
    const double d1 = I1.theta[j] - I1.theta[i] - J.dot(P1) - 0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(dx);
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
    N[s] = Eigen::VectorXi::Zero(g2);
    T[s] = I1.theta[Eigen::Index(s)];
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
        T[std::size_t(j)] = I1.theta[Eigen::Index(j)] - N[std::size_t(j)].cast<double>().dot(P1);
        queue.push(j);
      }
    }
  }
  // Points the trees did not reach (next to a zero, or behind inconsistent labels): θ1 from a reached
  // neighbour of the same piece plus the local increment ∫ω1 (midpoint rule), no labels involved.
  std::vector<char> in_tree(n, 0);
  for (std::size_t i = 0; i < n; ++i) in_tree[i] = N[i].size() == g2;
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
        T[std::size_t(j)] = T[std::size_t(i)] + 0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(x[std::size_t(j)] - x[std::size_t(i)]);
        queue.push(j);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    require(N[i].size() == g2, "patches: the cylinder of the point at " + where(x[i]) + " is not connected");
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
    Eigen::VectorXi c = Eigen::VectorXi::Constant(g2, -1);
    for (;;) {
      if (!c.isZero() && std::abs(c.cast<double>().dot(C2)) < 0.5) combos.push_back(c);
      int j = 0;
      while (j < g2 && c[j] == 1) c[j++] = -1;
      if (j == g2) break;
      ++c[j];
    }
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
    if (P == est) log::detail("patches: cylinder period " + std::to_string(est) + " matches no combination of the periods");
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
      if (kj != (ki + 1) % m) continue;  // jumps over a whole interval (a thin one): no side of A meets B here
      Crossing cr;
      cr.along = theta[std::size_t(i)].x();
      cr.to = label[std::size_t(j)];
      cr.t1 = theta[std::size_t(j)].x() - theta[std::size_t(i)].x() - inc.x();
      crossings[std::size_t(label[std::size_t(i)])].push_back(cr);
    }
  // In θ1 units (before scaling) a translation error of about one spacing: tolerance 3 spacings.
  const double tol = 3 * h / sigma;
  std::vector<Seam> seams;
  for (int A = 0; A < pieces; ++A) {
    const double lo = start[std::size_t(A)], hi = lo + period[std::size_t(A)];
    const double top = lv[std::size_t(piece_interval[std::size_t(A)]) + 1];
    {
      Seam s;  // the slice: θ1 min side ↔ θ1 max side
      s.patch_a = s.patch_b = A;
      s.side_a = 0;
      s.side_b = 1;
      s.translation = Vec2(period[std::size_t(A)], 0);
      s.from = lv[std::size_t(piece_interval[std::size_t(A)])];
      s.to = top;
      seams.push_back(s);
    }
    auto& cr = crossings[std::size_t(A)];
    std::sort(cr.begin(), cr.end(), [](const Crossing& p, const Crossing& q) { return p.along < q.along; });
    struct Run {
      int to;
      std::vector<double> t1;
      double first, last;
    };
    std::vector<Run> runs;
    for (const Crossing& c : cr) {
      if (runs.empty() || runs.back().to != c.to || std::abs(c.t1 - runs.back().t1.back()) > tol)
        runs.push_back({c.to, {}, c.along, c.along});
      runs.back().t1.push_back(c.t1);
      runs.back().last = c.along;
    }
    // Runs of fewer than 3 pairs are contacts at a zero's image (a corner) or noise; then equal
    // neighbours rejoin.
    runs.erase(std::remove_if(runs.begin(), runs.end(), [](const Run& r) { return r.t1.size() < 3; }), runs.end());
    // A short run between two runs of the same neighbour and translation is the two alternating where
    // the pairs straddle a zero's image (measured: 0.2 spacing long): fold it into them.
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t r = 1; r + 1 < runs.size(); ++r) {
        const Run &a = runs[r - 1], &b = runs[r + 1];
        if (a.to != b.to || std::abs(a.t1.back() - b.t1.front()) > tol || runs[r].last - runs[r].first > tol) continue;
        runs.erase(runs.begin() + std::ptrdiff_t(r));
        changed = true;
        break;
      }
    }
    std::vector<Run> merged;
    for (Run& r : runs) {
      if (!merged.empty() && merged.back().to == r.to && std::abs(merged.back().t1.back() - r.t1.front()) <= tol) {
        merged.back().t1.insert(merged.back().t1.end(), r.t1.begin(), r.t1.end());
        merged.back().last = r.last;
      } else {
        merged.push_back(std::move(r));
      }
    }
    if (merged.empty())
      throw Error("patches: no neighbour pair crosses the top side of the cylinder at " +
                  where(x[std::size_t(root[std::size_t(A)])]) + "; its seams cannot be measured");
    for (std::size_t r = 0; r < merged.size(); ++r) {
      std::vector<double>& t = merged[r].t1;
      std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
      Seam s;
      s.patch_a = A;
      s.side_a = 3;
      s.patch_b = merged[r].to;
      s.side_b = 2;
      const double bottom_b = lv[std::size_t(piece_interval[std::size_t(s.patch_b)])];
      s.translation = Vec2(t[t.size() / 2], bottom_b - top);
      s.from = r == 0 ? lo : 0.5 * (merged[r - 1].last + merged[r].first);
      s.to = r + 1 == merged.size() ? hi : 0.5 * (merged[r].last + merged[r + 1].first);
      seams.push_back(s);
    }
  }

  // === 6. Output, scaled by σ (mean λ = 1).
  out.theta.resize(n);
  out.patch = label;
  out.lambda.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.theta[i] = sigma * theta[i];
    out.lambda[i] = q.lambda[i] / sigma;
  }
  out.distortion = q.distortion;
  out.distortion_mean = q.mean;
  out.distortion_p95 = q.p95;
  out.distortion_max = q.max;
  out.patches.assign(np_, Patch{});
  for (int k = 0; k < pieces; ++k) {
    Patch& p = out.patches[std::size_t(k)];
    p.kind = "cylinder";
    const double lo2 = lv[std::size_t(piece_interval[std::size_t(k)])], hi2 = lv[std::size_t(piece_interval[std::size_t(k)]) + 1];
    p.domain = Eigen::AlignedBox2d(sigma * Vec2(start[std::size_t(k)], lo2),
                                   sigma * Vec2(start[std::size_t(k)] + period[std::size_t(k)], hi2));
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
  // Periods of ω on the loops: ∮_{γ_i} (Σ_j p_j ω_j) = Σ_j I_ij p_j.
  out.periods.clear();
  const Eigen::MatrixXd I = hb.intersection.cast<double>();
  for (int i = 0; i < g2; ++i) out.periods.push_back({sigma * I.row(i).dot(P1), sigma * I.row(i).dot(C2)});
  out.basis = hb.forms;
  out.combination.assign(p1.begin(), p1.end());  // ω1 = Σ p_j ω_j: the form with the same periods
  for (double& c : out.combination) c *= sigma;
  timer.set_extra(std::to_string(pieces) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
                  std::to_string(m) + " critical levels");
}

}  // namespace ps::param
