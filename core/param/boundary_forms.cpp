#include "core/param/boundary_forms.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/critical_points.h"
#include "core/param/integrate.h"
#include "core/param/path_cut.h"
#include "core/pointcloud/knn.h"

namespace ps::param {

namespace {
// cut_along_path labels every point within `band` (Euclidean) of the path. Where the surface is thinner
// than the band — the bunny's ears: a sheet a few spacings thick, band ≈ 12 spacings — that reaches
// through to the opposite face and labels points there whose "side" has nothing to do with this cut: the
// periodic solve then jumps across a spurious interface ending in the middle of the surface (a source of
// error, θ2 ragged by whole periods). Keep only the labels of points reached from the path through the
// neighbour graph within a geodesic distance of 1.5 × band (through the surface, not through the air).
void keep_band_on_the_surface(const pointcloud::Cloud& cloud, const std::vector<int>& path, Cut& cut) {
  const std::size_t n = cloud.size();
  const NeighbourGraph adj = neighbour_graph(cloud, 8);
  const double limit = 1.5 * cut.band;
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int s : path) dist[std::size_t(s)] = 0, q.push({0.0, s});
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (d > dist[std::size_t(i)]) continue;
    for (auto [j, w] : adj[std::size_t(i)])
      if (d + w < dist[std::size_t(j)] && d + w <= limit) {
        dist[std::size_t(j)] = d + w;
        q.push({d + w, j});
      }
  }
  Points at;
  for (int s : path) at.push_back(cloud.position(std::size_t(s)));
  const pointcloud::KdTree near(at);
  const Points& nrm = cloud.normals();
  for (std::size_t i = 0; i < n; ++i) {
    if (!cut.side[i]) continue;
    const int s = path[std::size_t(near.nearest(cloud.position(i)))];
    if (!(dist[i] <= limit) || nrm[i].dot(nrm[std::size_t(s)]) < 0.5) cut.side[i] = 0;
  }
}

double uniformity(const std::vector<Points>& basis, const Eigen::VectorXd& w, const std::vector<double>& c,
                  const std::vector<std::size_t>& sample) {
  std::vector<std::pair<double, double>> v;  // (log |ω|², weight)
  v.reserve(sample.size());
  for (std::size_t i : sample) {
    Vec3 g = Vec3::Zero();
    for (std::size_t k = 0; k < basis.size(); ++k) g += c[k] * basis[k][i];
    v.emplace_back(std::log(g.squaredNorm() + 1e-300), w[Eigen::Index(i)]);
  }
  std::sort(v.begin(), v.end());
  const std::size_t skip = v.size() / 50;
  double sw = 0, m = 0, m2 = 0;
  for (std::size_t a = skip; a < v.size(); ++a) sw += v[a].second, m += v[a].second * v[a].first;
  m /= sw;
  for (std::size_t a = skip; a < v.size(); ++a) m2 += v[a].second * (v[a].first - m) * (v[a].first - m);
  return m2 / sw;
}
}  // namespace

std::vector<double> most_uniform_combination(const std::vector<Points>& basis, const Eigen::VectorXd& weights) {
  const std::size_t d = basis.size();
  require(d >= 1, "combination: no basis forms");
  if (d == 1) return {1.0};
  const std::size_t n = basis[0].size();
  std::vector<std::size_t> sample;
  const std::size_t stride = std::max<std::size_t>(1, n / 4000);
  for (std::size_t i = 0; i < n; i += stride) sample.push_back(i);
  auto score = [&](const std::vector<double>& c) { return uniformity(basis, weights, c, sample); };
  if (d == 2) {
    auto at = [&](double a) { return score({std::cos(a), std::sin(a)}); };
    const int steps = 90;
    int best = 0;
    double best_v = at(0);
    for (int s = 1; s < steps; ++s) {
      const double v = at(M_PI * s / steps);
      if (v < best_v) best_v = v, best = s;
    }
    double lo = M_PI * (best - 1) / steps, hi = M_PI * (best + 1) / steps;
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int it = 0; it < 30; ++it) {
      const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
      if (at(a) < at(b)) hi = b; else lo = a;
    }
    const double a = 0.5 * (lo + hi);
    return {std::cos(a), std::sin(a)};
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> N;
  auto unit = [&](std::vector<double> c) {
    double s = 0;
    for (double x : c) s += x * x;
    for (double& x : c) x /= std::sqrt(s);
    return c;
  };
  std::vector<double> best(d, 0.0);
  best[0] = 1;
  double best_v = score(best);
  for (int t = 0; t < 300; ++t) {
    std::vector<double> c(d);
    for (double& x : c) x = N(rng);
    c = unit(c);
    const double v = score(c);
    if (v < best_v) best_v = v, best = c;
  }
  for (double step = 0.2; step > 1e-3; step *= 0.5)
    for (int t = 0; t < 40; ++t) {
      std::vector<double> c = best;
      for (double& x : c) x += step * N(rng);
      c = unit(c);
      const double v = score(c);
      if (v < best_v) best_v = v, best = c;
    }
  return best;
}

FormsChart boundary_forms_map(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                              const std::vector<std::vector<int>>& loops, const std::vector<double>& combine,
                              const HarmonicOptions& options, const std::string& integration) {
  log::ScopedTimer timer("boundary forms");
  const std::size_t b = loops.size(), n = cloud.size();
  require(b >= 2, "boundary forms: need at least 2 boundary loops");
  require(combine.empty() || combine.size() == b - 1,
          "parameterize: combine needs " + std::to_string(b - 1) + " coefficients (one per boundary form), got " +
              std::to_string(combine.size()));
  // === b - 1 Dirichlet problems on one fixed set (all loops): one factorization.
  std::vector<int> fixed;
  std::vector<std::size_t> owner;
  for (std::size_t l = 0; l < b; ++l)
    for (int i : loops[l]) fixed.push_back(i), owner.push_back(l);
  HarmonicSolver dirichlet(lap, fixed, options);
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(Eigen::Index(fixed.size()), Eigen::Index(b - 1));
  for (std::size_t a = 0; a < fixed.size(); ++a)
    if (owner[a] > 0) values(Eigen::Index(a), Eigen::Index(owner[a] - 1)) = 1;
  const Eigen::MatrixXd f = dirichlet.solve_many(values, Eigen::MatrixXd());
  FormsChart out;
  for (std::size_t k = 0; k + 1 < b; ++k) out.basis.push_back(grad.gradient(f.col(Eigen::Index(k))));
  const Eigen::VectorXd weights = lap.kind == "robust" ? lap.mass : Eigen::VectorXd::Ones(Eigen::Index(n));
  // Candidate combinations. Given: that one. Else the most uniform conformal factor first, then every split
  // of the loops into two groups at values 0 and 1 (loop 0 at 0; most uniform first). Kept: the first whose
  // combined function has its b − 2 saddles found by index (a zero closer to a rim than its ring escapes
  // the count) at levels that cut no thin cylinder: each zero's level at least min_gap of the range from
  // every rim's value and from every other zero's level (or at the same level). Measured: the most uniform
  // combination on a unit sphere with 3 holes at 120° puts the zero within 5 spacings of a rim ("0 zeros
  // found by index"); a split (one rim alone at 1) puts it between the two others, far from all three.
  std::vector<std::vector<double>> candidates;
  if (!combine.empty()) {
    candidates.push_back(combine);
  } else {
    candidates.push_back(most_uniform_combination(out.basis, weights));
    std::vector<std::size_t> sample;
    for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, n / 4000)) sample.push_back(i);
    std::vector<std::pair<double, std::vector<double>>> splits;
    for (unsigned mask = 1; mask < (1u << (b - 1)) && b <= 8; ++mask) {
      std::vector<double> c(b - 1);
      for (std::size_t k = 0; k + 1 < b; ++k) c[k] = (mask >> k) & 1u ? 1.0 : 0.0;
      splits.push_back({uniformity(out.basis, weights, c, sample), c});
    }
    std::sort(splits.begin(), splits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& sp : splits) candidates.push_back(std::move(sp.second));
  }
  // Zeros: saddles of the combined function by index, away from the boundaries (whose rings are cut).
  std::vector<char> excluded(n, 0), singular(n, 0);
  IndexOptions io;
  const double exclusion = (io.ring_inner + io.ring_width + 1) * cloud.spacing();
  for (int i : fixed) {
    singular[std::size_t(i)] = 1;
    for (int q : cloud.tree().radius(cloud.position(std::size_t(i)), exclusion)) excluded[std::size_t(q)] = 1;
  }
  struct Tried {
    Eigen::VectorXd F;
    Points w;
    std::vector<int> zeros;
    int extrema = 0;      // interior clusters of index +1: F is not a harmonic function there
    double thinnest = 0;  // fraction of the range
  };
  auto evaluate = [&](const std::vector<double>& c) {
    double norm = 0;
    for (double v : c) norm += std::abs(v);
    require(norm > 0, "parameterize: combine coefficients are all zero");
    Tried r;
    r.F = Eigen::VectorXd::Zero(Eigen::Index(n));
    r.w.assign(n, Vec3::Zero());
    for (std::size_t k = 0; k + 1 < b; ++k) {
      r.F += c[k] * f.col(Eigen::Index(k));
      for (std::size_t i = 0; i < n; ++i) r.w[i] += c[k] * out.basis[k][i];
    }
    const auto changes = sign_changes(cloud, io.k, [&](int p, int q) { return r.F[q] - r.F[p]; });
    for (const auto& z : find_indexed_points(cloud, r.w, changes, excluded, singular, io))
      if (z.index < 0 && !z.touches_singular)
        for (int m = 0; m < -z.index; ++m) r.zeros.push_back(z.point);
      else if (z.index > 0 && !z.touches_singular)
        ++r.extrema;
    // Thin cylinders: a zero's level next to a rim's value or to another zero's level.
    std::vector<double> rims{0.0};
    for (double v : c) rims.push_back(v);
    const double range = *std::max_element(rims.begin(), rims.end()) - *std::min_element(rims.begin(), rims.end());
    r.thinnest = 1;
    for (std::size_t a = 0; a < r.zeros.size(); ++a) {
      const double la = r.F[r.zeros[a]];
      for (double v : rims) r.thinnest = std::min(r.thinnest, std::abs(la - v) / range);
      for (std::size_t q = 0; q < a; ++q) {
        const double dl = std::abs(la - r.F[r.zeros[q]]) / range;
        if (dl > 0.01) r.thinnest = std::min(r.thinnest, dl);
      }
    }
    return r;
  };
  std::size_t chosen = 0;
  Tried kept = evaluate(candidates[0]);
  std::string tried;
  for (std::size_t t = 0;; ++t) {
    if (t > 0) {
      Tried r = evaluate(candidates[t]);
      if (r.zeros.size() == b - 2 && r.extrema == 0 && r.thinnest >= 0.05) {
        chosen = t;
        kept = std::move(r);
        break;
      }
      tried += " " + std::to_string(r.zeros.size()) + " zeros, " + std::to_string(r.extrema) +
               " extrema, thinnest level gap " + std::to_string(r.thinnest) + ";";
    } else if (kept.zeros.size() == b - 2 && kept.extrema == 0 && kept.thinnest >= 0.05) {
      break;
    } else {
      tried += " " + std::to_string(kept.zeros.size()) + " zeros, " + std::to_string(kept.extrema) +
               " extrema, thinnest level gap " + std::to_string(kept.thinnest) + ";";
    }
    if (t + 1 == candidates.size()) {
      kept = evaluate(candidates[0]);  // none better: the first, whose zeros the decomposition reports
      break;
    }
  }
  if (chosen > 0) log::detail("boundary forms: combination " + std::to_string(chosen) + " kept (before it:" + tried + ")");
  if (kept.zeros.size() != b - 2)
    log::warn("boundary forms: found " + std::to_string(kept.zeros.size()) + " zeros of the combined form, expected " +
              std::to_string(b - 2) + " (2g - 2 + b); a zero next to a boundary is not detected (tried:" + tried + ")");
  out.combination = candidates[chosen];
  Chart& ch = out.chart;
  ch.kind = "disk";
  const Eigen::VectorXd theta1 = std::move(kept.F);
  ch.omega1 = std::move(kept.w);
  ch.zeros = std::move(kept.zeros);
  // === ω2 = *ω1 and its periods around the loops.
  ch.omega2 = hodge_star(cloud.normals(), ch.omega1);
  const Points& x = cloud.positions();
  // θ2: cut from every loop l ≥ 1 to loop 0; one unknown period per cut.
  const double band = stencil_band(cloud, std::max(lap.k, grad.k()));
  for (std::size_t l = 1; l < b; ++l) {
    const std::vector<int> path = shortest_path(cloud, 8, loops[l], loops[0]);
    out.slit_cuts.push_back(cut_along_path(cloud, path, band));
    keep_band_on_the_surface(cloud, path, out.slit_cuts.back());
  }
  Eigen::VectorXd theta2;
  std::vector<double> P;
  if (integration == "tree") {
    // The paper's path sum; its disagreements across the cuts estimate the periods (for the slits).
    theta2 = integrate_tree(lap, x, ch.omega2, loops[0].front());
    for (std::size_t l = 1; l < b; ++l) P.push_back(loop_integral(loops[l], x, ch.omega2));
  } else {
    HarmonicSolver pinned(lap, {}, options);
    std::vector<double> flux;
    if (lap.kind == "robust")
      for (std::size_t l = 1; l < b; ++l) flux.push_back(discrete_flux(lap, theta1, loops[l]));
    const Integral I = integrate_harmonic(pinned, grad, ch.omega2, out.slit_cuts,
                                          lap.kind == "robust" ? lap.mass : Eigen::VectorXd::Ones(Eigen::Index(n)), flux);
    theta2 = I.theta;
    P = I.periods;
  }
  ch.theta.resize(n);
  for (std::size_t i = 0; i < n; ++i) ch.theta[i] = Vec2(theta1[Eigen::Index(i)], theta2[Eigen::Index(i)]);
  for (std::size_t l = 0; l + 1 < b; ++l) {
    ch.periods.push_back({0.0, P[l]});
    out.slits.push_back(Vec2(0, P[l]));
  }
  return out;
}

}  // namespace ps::param
