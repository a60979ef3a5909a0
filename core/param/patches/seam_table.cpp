// The seam table (paper §3.2: one holomorphic form, so the transition maps are translations): each
// rectangle's θ1 sides are glued to each other by (P, 0); its top side meets the bottom sides of the
// rectangles above along intervals, each with its own translation, measured from the neighbour pairs that
// cross the critical level: translation = θ_B(q) − θ_A(p) − ∫_p^q ω (midpoint rule), clustered along the side.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

namespace {

// A crossing of a critical level between two neighbours: from patch A's top side to patch B's bottom side.
struct Crossing {
  double along = 0;   // θ1 of the lower point in A's coordinates
  int to = -1;        // B
  double t1 = 0;      // θ1 translation A → B
};

// Per piece: the neighbour pairs that leave its top side into the interval above.
std::vector<std::vector<Crossing>> level_crossings(const CutInput& in, const Graph& adj, const Levels& lv,
                                                   const Pieces& pc, const Rectangles& r) {
  const std::size_t n = in.cloud.size();
  const Points& x = in.cloud.positions();
  const Points& w1 = in.form.w1;
  const Points& w2 = in.form.w2;
  const std::vector<int>& label = pc.label;
  std::vector<std::vector<Crossing>> crossings(std::size_t(pc.count));
  for (std::size_t a = 0; a < n; ++a)
    for (int b : adj[a]) {
      int i = int(a), j = b;
      if (lv.same_piece(i, j)) continue;
      const Vec3 dx = x[std::size_t(j)] - x[std::size_t(i)];
      Vec2 inc(0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(dx), 0.5 * (w2[std::size_t(i)] + w2[std::size_t(j)]).dot(dx));
      if (inc.y() < 0) std::swap(i, j), inc = -inc;
      const int ki = lv.interval[std::size_t(i)], kj = lv.interval[std::size_t(j)];
      if (kj != lv.above(ki)) continue;  // jumps over a whole interval (a thin one): no side of A meets B here
      if (r.rim_top[std::size_t(label[std::size_t(i)])] || r.rim_bottom[std::size_t(label[std::size_t(j)])]) continue;
      Crossing cr;
      cr.along = r.theta[std::size_t(i)].x();
      cr.to = label[std::size_t(j)];
      cr.t1 = r.theta[std::size_t(j)].x() - r.theta[std::size_t(i)].x() - inc.x();
      crossings[std::size_t(label[std::size_t(i)])].push_back(cr);
    }
  return crossings;
}

struct Run {
  int to;                  // the piece above
  std::vector<double> t1;  // the crossings' translations
  double first, last;      // the crossings' θ1 range
};

// A free interval (its middle) between two crossings keeps them apart: they are not one run, nor folded
// or merged across it.
bool free_between(const std::vector<std::pair<double, double>>& free_top, double a, double b) {
  for (const auto& f : free_top)
    if (0.5 * (f.first + f.second) > a && 0.5 * (f.first + f.second) < b) return true;
  return false;
}

// The crossings of one top side (sorted along it) clustered into runs of one neighbour and one translation
// (within `tol`).
std::vector<Run> crossing_runs(const std::vector<Crossing>& cr, const std::vector<std::pair<double, double>>& free_top,
                               double tol) {
  std::vector<Run> runs;
  for (const Crossing& c : cr) {
    if (runs.empty() || runs.back().to != c.to || std::abs(c.t1 - runs.back().t1.back()) > tol ||
        free_between(free_top, runs.back().last, c.along))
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
          free_between(free_top, a.last, b.first))
        continue;
      runs.erase(runs.begin() + std::ptrdiff_t(r));
      changed = true;
      break;
    }
  }
  std::vector<Run> merged;
  for (Run& r : runs) {
    if (!merged.empty() && merged.back().to == r.to && std::abs(merged.back().t1.back() - r.t1.front()) <= tol &&
        !free_between(free_top, merged.back().last, r.first)) {
      merged.back().t1.insert(merged.back().t1.end(), r.t1.begin(), r.t1.end());
      merged.back().last = r.last;
    } else {
      merged.push_back(std::move(r));
    }
  }
  return merged;
}

// The seams of piece A's top side from its crossings: one per run, glued over the θ1 interval half way to
// the next run, or up to a free interval between.
void top_side_seams(int A, std::vector<Crossing>& cr, const std::vector<FreeInterval>& frees, const Unwrapped& uw,
                    const Rectangles& rect, const std::vector<double>& period, double tol, const Points& x,
                    std::vector<Seam>& seams) {
  const double lo = rect.start[std::size_t(A)], hi = lo + period[std::size_t(A)];
  std::vector<std::pair<double, double>> free_top;  // free intervals of this top side (a partial rim)
  for (const FreeInterval& f : frees)
    if (f.piece == A && f.side == 3) free_top.push_back({f.first, f.last});
  std::sort(cr.begin(), cr.end(), [](const Crossing& p, const Crossing& q) { return p.along < q.along; });
  std::vector<Run> merged = crossing_runs(cr, free_top, tol);
  if (merged.empty() && free_top.empty())
    throw Error("patches: no neighbour pair crosses the top side of the cylinder at " +
                where(x[std::size_t(uw.root[std::size_t(A)])]) + "; its seams cannot be measured");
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
    s.translation = Vec2(t[t.size() / 2], rect.bottom[std::size_t(s.patch_b)] - rect.top[std::size_t(A)]);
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
    const double lo_b = rect.start[std::size_t(s.patch_b)], P_b = period[std::size_t(s.patch_b)];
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

}  // namespace

std::vector<Seam> seam_table(const CutInput& in, const Graph& adj, const Levels& lv, const Pieces& pc,
                             const Unwrapped& uw, const Rectangles& r, const std::vector<double>& period, double sigma) {
  std::vector<std::vector<Crossing>> crossings = level_crossings(in, adj, lv, pc, r);
  // In θ1 units (before scaling) a translation error of about one spacing: tolerance 3 spacings.
  const double tol = 3 * in.cloud.spacing() / sigma;
  const std::vector<FreeInterval> frees = free_intervals(in, lv, pc, r, period);
  std::vector<Seam> seams;
  for (int A = 0; A < pc.count; ++A) {
    Seam s;  // the slice: θ1 min side ↔ θ1 max side
    s.patch_a = s.patch_b = A;
    s.side_a = 0;
    s.side_b = 1;
    s.translation = Vec2(period[std::size_t(A)], 0);
    s.from = r.bottom[std::size_t(A)];
    s.to = r.top[std::size_t(A)];
    seams.push_back(s);
    if (r.rim_top[std::size_t(A)]) continue;  // a free side
    top_side_seams(A, crossings[std::size_t(A)], frees, uw, r, period, tol, in.cloud.positions(), seams);
  }
  return seams;
}

}  // namespace ps::param::patches
