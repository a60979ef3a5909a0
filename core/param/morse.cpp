#include "core/param/morse.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>
#include <string>

#include <Eigen/Dense>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/harmonic.h"
#include "core/param/laplacian.h"
#include "core/param/operators.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

namespace {

// Symmetrized k-neighbour graph as adjacency lists with edge lengths.
std::vector<std::vector<std::pair<int, double>>> symmetric_graph(const pointcloud::Cloud& cloud, int k) {
  const auto& nb = cloud.neighbours(k);
  std::vector<std::vector<std::pair<int, double>>> adj(cloud.size());
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const int* q = nb.of(p);
    const double* d = nb.dist_of(p);
    for (int j = 0; j < k; ++j) {
      adj[p].push_back({q[j], d[j]});
      adj[std::size_t(q[j])].push_back({int(p), d[j]});
    }
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end(), [](auto& x, auto& y) { return x.first == y.first; }), a.end());
  }
  return adj;
}

}  // namespace

std::vector<double> graph_distances(const pointcloud::Cloud& cloud, int k, const std::vector<int>& sources) {
  auto adj = symmetric_graph(cloud, k);
  std::vector<double> dist(cloud.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int s : sources) {
    dist[std::size_t(s)] = 0;
    heap.push({0, s});
  }
  while (!heap.empty()) {
    auto [d, p] = heap.top();
    heap.pop();
    if (d > dist[std::size_t(p)]) continue;
    for (auto [q, w] : adj[std::size_t(p)])
      if (d + w < dist[std::size_t(q)]) {
        dist[std::size_t(q)] = d + w;
        heap.push({d + w, q});
      }
  }
  return dist;
}

namespace {
MorseFunction morse_with(const pointcloud::Cloud& cloud, const MorseOptions& options);
}

// The umbrella graph of k = 12 joins facing sheets where a thin tube's strands pass close (knot1.off: tube
// ~0.1 wide at spacing 0.024): its harmonic function then shows 1 saddle (χ = 1, no surface). Measured on
// knot1 with k = 8: 2 saddles, genus 1, for every ring size tried (inner 1.5–3 spacings, width 1–2.5),
// while k = 12 gave χ = 1 for 8 of the 9 ring sizes and a silent genus 0 for one. So when the counts are
// inconsistent at the requested k, the sparser graph is tried once before giving up (the error is the
// first attempt's).
//
// Meshes of animals (bunny00.off closed or with holes at extreme points, cow, dino) still show extra extrema
// (closed bunny: 7): the harmonic function is nearly flat in protrusions far from the Dirichlet sets, and a
// single Dirichlet point is a weak source, flat in its own ear past a few spacings (3 of the 7 lie 0.05–0.1
// from the maximum point, 3 in the other ear). MorseOptions::tips (tried last) grows single-point sets into
// graph balls and adds the farthest points as further maximum balls (add_tips): every Dirichlet set is one
// cap, so χ = extrema − saddles still counts the genus. The closed bunny then gives genus 0 (the sphere
// message) with 2 tips. Such a function has saddles at the tips' bases that are no handle saddles, so
// homology refuses it for genus >= 1: the tips only count the genus.
MorseFunction fair_morse_function(const pointcloud::Cloud& cloud, const MorseOptions& options) {
  try {
    return morse_with(cloud, options);
  } catch (const Error& first) {
    std::vector<MorseOptions> retries;
    MorseOptions r = options;
    if (options.k > 8) {
      r.k = 8;
      retries.push_back(r);
    }
    if (options.tip_retry && !options.tips) {
      r = options;
      r.tips = true;
      retries.push_back(r);
      if (options.k > 8) {
        r.k = 8;
        retries.push_back(r);
      }
    }
    for (const MorseOptions& o : retries) {
      try {
        MorseFunction m = morse_with(cloud, o);
        log::detail(std::string("Morse function: k = ") + std::to_string(options.k) + " failed (" + first.what() +
                    "); k = " + std::to_string(o.k) +
                    (o.tips ? " with " + std::to_string(m.tips) + " tips and Dirichlet balls" : std::string()) +
                    " gives genus " + std::to_string(m.genus));
        return m;
      } catch (const Error&) {
      }
    }
    throw first;
  }
}

namespace {

// MorseOptions::tips: with L the largest graph distance from the minimum set and r = L / 20, a single-point
// minimum or maximum becomes the graph ball of radius r around it, and while some point lies at least L / 2
// from every set, the farthest one's ball joins the maximum as a set of its own (at most 8). Returns how
// many tips were added.
int add_tips(const pointcloud::Cloud& cloud, int k, MorseFunction& m) {
  const std::size_t n = cloud.size();
  auto finite_max = [](const std::vector<double>& d) {
    double best = 0;
    for (double v : d)
      if (std::isfinite(v)) best = std::max(best, v);
    return best;
  };
  const double L = finite_max(graph_distances(cloud, k, m.minimum));
  const double r = L / 20;
  auto ball = [&](int c, std::vector<int>& into) {
    const auto d = graph_distances(cloud, k, {c});
    for (std::size_t i = 0; i < n; ++i)
      if (int(i) != c && d[i] <= r) into.push_back(int(i));
    return d;
  };
  if (m.minimum.size() == 1) ball(m.minimum.front(), m.minimum);
  if (m.maximum.size() == 1) ball(m.maximum.front(), m.maximum);
  std::vector<int> sets = m.minimum;
  sets.insert(sets.end(), m.maximum.begin(), m.maximum.end());
  std::vector<double> d = graph_distances(cloud, k, sets);
  int tips = 0;
  for (; tips < 8; ++tips) {
    int far = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(d[i]) && (far < 0 || d[i] > d[std::size_t(far)])) far = int(i);
    if (far < 0 || d[std::size_t(far)] < L / 2) break;
    m.maximum.push_back(far);
    const auto dt = ball(far, m.maximum);
    for (std::size_t i = 0; i < n; ++i) d[i] = std::min(d[i], dt[i]);
    char line[128];
    const Vec3& x = cloud.position(std::size_t(far));
    std::snprintf(line, sizeof line, "morse: tip at (%.4g, %.4g, %.4g), %.3g from the other sets", x.x(), x.y(), x.z(),
                  L);
    log::detail(line);
  }
  return tips;
}

MorseFunction morse_with(const pointcloud::Cloud& cloud, const MorseOptions& options) {
  log::ScopedTimer timer("morse function");
  const std::size_t n = cloud.size();
  require(options.k >= 6, "Morse function: k must be at least 6");
  require(n > std::size_t(4 * std::max(options.k, options.gradient_k)),
          "Morse function: the cloud has only " + std::to_string(n) + " points for k = " +
              std::to_string(options.k));
  const pointcloud::BoundaryLoops& rims = options.boundaries ? *options.boundaries : cloud.boundaries();
  const auto& loops = rims.loops;
  const auto& is_boundary = rims.is_boundary;
  MorseFunction m;
  m.boundaries = int(loops.size());

  // === Dirichlet sets: the extremes of a graph diameter, or the boundary loops (see the header).
  if (loops.empty()) {
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : cloud.positions()) centroid += p;
    centroid /= double(n);
    int far = 0;
    for (std::size_t i = 0; i < n; ++i)
      if ((cloud.position(i) - centroid).norm() > (cloud.position(std::size_t(far)) - centroid).norm()) far = int(i);
    auto d0 = graph_distances(cloud, options.k, {far});
    int a = int(std::max_element(d0.begin(), d0.end()) - d0.begin());
    require(std::isfinite(d0[std::size_t(a)]),
            "Morse function: the neighbour graph (k = " + std::to_string(options.k) +
                ") has separate pieces; use more neighbours or a cloud of one piece");
    auto d1 = graph_distances(cloud, options.k, {a});
    int b = int(std::max_element(d1.begin(), d1.end()) - d1.begin());
    m.minimum = {a};
    m.maximum = {b};
  } else if (options.interior_minimum) {
    std::vector<int> all;
    for (const auto& l : loops) all.insert(all.end(), l.begin(), l.end());
    auto d = graph_distances(cloud, options.k, all);
    int a = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(d[i]) && d[i] > d[std::size_t(a)]) a = int(i);
    require(std::isfinite(d[std::size_t(a)]) && d[std::size_t(a)] > 0, "Morse function: the neighbour graph has separate pieces");
    m.minimum = {a};
    m.maximum = all;
  } else {
    m.minimum = loops[0];
    if (loops.size() == 1) {
      auto d = graph_distances(cloud, options.k, loops[0]);
      int b = int(std::max_element(d.begin(), d.end()) - d.begin());
      require(std::isfinite(d[std::size_t(b)]), "Morse function: the neighbour graph has separate pieces");
      m.maximum = {b};
    } else {
      for (std::size_t l = 1; l < loops.size(); ++l) m.maximum.insert(m.maximum.end(), loops[l].begin(), loops[l].end());
    }
  }
  m.minimum_point = m.minimum.front();
  m.maximum_point = m.maximum.front();
  if (options.tips) m.tips = add_tips(cloud, options.k, m);

  // === Harmonic function with the paper's umbrella operator (the symmetric form, weights 1/|e|
  // on the symmetrized graph). Its weights are positive, so f is a weighted mean of its neighbours off the
  // Dirichlet sets: no spurious extrema (discrete maximum principle), which is what topology needs. The
  // robust (cotan) operator is more accurate for the 1-forms but has no maximum principle.
  Laplacian lap = umbrella_laplacian(cloud, options.k);
  std::vector<int> fixed = m.minimum;
  fixed.insert(fixed.end(), m.maximum.begin(), m.maximum.end());
  HarmonicSolver solver(lap, fixed);
  Eigen::VectorXd values(Eigen::Index(fixed.size()));
  for (std::size_t i = 0; i < fixed.size(); ++i) values(Eigen::Index(i)) = i < m.minimum.size() ? 0.0 : 1.0;
  Eigen::VectorXd sol = solver.solve(values);
  m.f.assign(sol.data(), sol.data() + sol.size());
  GradientOperator grad(cloud, options.gradient_k);
  m.gradient = grad.gradient(sol);

  // === Critical points by index, away from the Dirichlet sets and boundaries (their stencils are cut).
  // A ring that encloses a Dirichlet point sees its index (+1): rings are kept clear of the Dirichlet sets
  // and the boundary (find_indexed_points shrinks them), and candidates within two spacings of those are
  // ignored (their stencils are cut, or the function is singular there).
  std::vector<char> excluded(n, 0), singular(n, 0);
  for (int i : m.minimum) singular[std::size_t(i)] = 1;
  for (int i : m.maximum) singular[std::size_t(i)] = 1;
  for (std::size_t i = 0; i < n; ++i)
    if (is_boundary[i]) singular[i] = 1;
  const double exclusion = 2 * cloud.spacing();
  auto exclude_around = [&](int i) {
    for (int q : cloud.tree().radius(cloud.position(std::size_t(i)), exclusion)) excluded[std::size_t(q)] = 1;
  };
  for (int i : m.minimum) exclude_around(i);
  for (int i : m.maximum) exclude_around(i);
  for (std::size_t i = 0; i < n; ++i)
    if (is_boundary[i]) exclude_around(int(i));
  const auto& f = m.f;
  auto changes = sign_changes(cloud, options.k, [&](int p, int q) { return f[std::size_t(q)] - f[std::size_t(p)]; });
  auto found = find_indexed_points(cloud, m.gradient, changes, excluded, singular, options.index);

  int extra_extrema = 0, unreliable = 0, dropped = 0;
  std::vector<int> extremum_points;  // where the extra extrema are, for the error (the user's next look)
  for (auto& c : found) {
    if (c.touches_singular) {
      ++dropped;
      continue;
    }
    {
      const Vec3& x = cloud.position(std::size_t(c.point));
      char line[256];
      std::snprintf(line, sizeof line,
                    "morse: index %d at point %d (%.4g, %.4g, %.4g), %d sign changes, %zu candidates, extent %.3g, "
                    "ring %.3g-%.3g%s%s",
                    c.index, c.point, x.x(), x.y(), x.z(), c.sign_changes, c.members.size(), c.extent, c.ring_inner,
                    c.ring_outer, c.reliable ? "" : ", unreliable", c.touches_singular ? ", next to a Dirichlet set" : "");
      log::detail(line);
    }
    if (!c.reliable) ++unreliable;
    if (c.index > 0) {
      extra_extrema += c.index;
      extremum_points.push_back(c.point);
    } else {
      m.saddle_count -= c.index;
      m.saddles.push_back(c);
    }
  }
  m.extrema = options.interior_minimum && !loops.empty() ? 1 + int(loops.size()) : std::max<int>(int(loops.size()), 2);
  m.extrema += m.tips;
  m.euler = m.extrema + extra_extrema - m.saddle_count;
  std::ostringstream what;
  what << "found " << m.extrema << " extrema (the Dirichlet sets";
  if (m.tips) what << ", " << m.tips << " of them tips";
  what << ")";
  if (extra_extrema) {
    what << " plus " << extra_extrema << " other extrema (";
    for (std::size_t e = 0; e < std::min<std::size_t>(3, extremum_points.size()); ++e) {
      const Vec3& x = cloud.position(std::size_t(extremum_points[e]));
      char at[96];
      std::snprintf(at, sizeof at, "%s(%.3g, %.3g, %.3g)", e ? ", " : "at ", x.x(), x.y(), x.z());
      what << at;
    }
    what << (extremum_points.size() > 3 ? ", ...)" : ")");
  }
  what << " and " << m.saddle_count << " saddles";
  if (unreliable) what << " (" << unreliable << " decided on an unreliable ring)";
  if (dropped) what << " (" << dropped << " candidates next to the Dirichlet sets or the boundary ignored)";
  what << ", Euler characteristic " << m.euler << " with " << loops.size() << " boundaries capped";
  if (extra_extrema)
    throw Error("Morse function is not fair: " + what.str() +
                "; the sampling is too irregular for k = " + std::to_string(options.k) +
                " (try more neighbours, or resample the cloud)");
  if (m.euler > 2 || (m.euler % 2) != 0)
    throw Error("topology: " + what.str() + ", which no closed orientable surface has (χ must be even and at most 2); "
                "the cloud may be non-manifold, noisy or too sparse here: try more neighbours, a larger index "
                "ring, or resample");
  m.genus = (2 - m.euler) / 2;
  timer.set_extra(what.str() + ", genus " + std::to_string(m.genus));
  return m;
}

}  // namespace

}  // namespace ps::param
