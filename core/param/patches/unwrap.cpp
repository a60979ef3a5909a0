// Paper §3.2 step 3: θ1 = ∫ω1 on each cylinder, unwrapped along a spanning tree of the piece's neighbour
// graph (the cut crossings are counted, so the class of every closing edge is known exactly).
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/common/error.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

Eigen::VectorXi cut_jumps(const std::vector<Cut>& cuts, int i, int j) {
  const int nc = int(cuts.size());
  Eigen::VectorXi v(nc);
  for (int c = 0; c < nc; ++c) v[c] = cuts[std::size_t(c)].jump(i, j);
  return v;
}

LabelCheck::LabelCheck(const CutInput& in) : in_(in) {
  const LevelForm& form = in.form;
  const std::size_t n = in.cloud.size();
  const int nc = int(in.cuts.size());
  P1.resize(nc);
  C2.resize(nc);
  for (int c = 0; c < nc; ++c) P1[c] = form.p1[std::size_t(c)], C2[c] = form.c2[std::size_t(c)];
  std::vector<double> mag(n);
  for (std::size_t i = 0; i < n; ++i) mag[i] = form.w1[i].norm();
  std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(n / 2), mag.end());
  w_median = mag[n / 2];
  // A wrong label shifts the label-implied increment by a whole jump of one cut: a quarter of the smallest
  // is never noise.
  for (int c = 0; c < nc; ++c) {
    if (P1[c] != 0) floor1 = std::min(floor1, 0.25 * std::abs(P1[c]));
    if (C2[c] != 0) floor2 = std::min(floor2, 0.25 * std::abs(C2[c]));
  }
  if (!std::isfinite(floor1)) floor1 = 0;
}

bool LabelCheck::operator()(int i, int j) const {
  const LevelForm& form = in_.form;
  const Points& x = in_.cloud.positions();
  const Points& w1 = form.w1;
  const double h = in_.cloud.spacing();
  const Eigen::VectorXd J = cut_jumps(in_.cuts, i, j).cast<double>();
  const Vec3 dx = x[std::size_t(j)] - x[std::size_t(i)];
  const double d1 = form.T1[j] - form.T1[i] - J.dot(P1) - 0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(dx);
  const double d2 = form.F[j] - form.F[i] - J.dot(C2) - 0.5 * (form.w2[std::size_t(i)] + form.w2[std::size_t(j)]).dot(dx);
  const double tol = 0.5 * h * (0.5 * (w1[std::size_t(i)].norm() + w1[std::size_t(j)].norm()) + 1e-3 * w_median);
  return std::abs(d1) < std::max(tol, floor1) && std::abs(d2) < std::max(tol, floor2);
}

Unwrapped unwrap_theta1(const CutInput& in, const Graph& adj, const Levels& lv, const Pieces& pc) {
  const LevelForm& form = in.form;
  const std::size_t n = in.cloud.size();
  const int nc = int(in.cuts.size());
  const Points& x = in.cloud.positions();
  const Points& w1 = form.w1;
  const double h = in.cloud.spacing();
  const std::vector<int>& label = pc.label;
  const std::vector<char>& near_zero = pc.near_zero;
  auto jumps = [&](int i, int j) { return cut_jumps(in.cuts, i, j); };
  const LabelCheck consistent(in);
  const Eigen::VectorXd& P1 = consistent.P1;
  Unwrapped uw;
  uw.w_median = consistent.w_median;
  const double w_median = uw.w_median;
  std::vector<Eigen::VectorXi>& N = uw.N;
  std::vector<double>& T = uw.T;
  N.assign(n, Eigen::VectorXi());
  T.assign(n, 0);
  uw.root.assign(std::size_t(pc.count), -1);
  for (std::size_t s = 0; s < n; ++s) {
    const int k = label[s];
    if (uw.root[std::size_t(k)] >= 0 || near_zero[s]) continue;
    uw.root[std::size_t(k)] = int(s);
    N[s] = Eigen::VectorXi::Zero(nc);
    T[s] = form.T1[Eigen::Index(s)];
    std::queue<int> queue;
    queue.push(int(s));
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      for (int j : adj[std::size_t(i)]) {
        if (label[std::size_t(j)] != k || N[std::size_t(j)].size() || near_zero[std::size_t(j)] || !lv.same_piece(i, j) ||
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
        if (N[std::size_t(j)].size() || label[std::size_t(j)] != label[std::size_t(i)] || !lv.same_piece(i, j)) continue;
        N[std::size_t(j)] = N[std::size_t(i)];
        T[std::size_t(j)] = snapped(j, N[std::size_t(j)],
                                    T[std::size_t(i)] + 0.5 * (w1[std::size_t(i)] + w1[std::size_t(j)]).dot(x[std::size_t(j)] - x[std::size_t(i)]));
        queue.push(j);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    require(N[i].size() == nc, "patches: the cylinder of the point at " + where(x[i]) + " is not connected");
  return uw;
}

}  // namespace ps::param::patches
