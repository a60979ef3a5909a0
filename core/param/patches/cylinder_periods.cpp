// Paper §3.2 step 3: the period P of each cylinder's level circles (θ1 is multivalued on it with that one
// period; the ω2 slice wraps it at one value).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

std::vector<double> cylinder_periods(const CutInput& in, const Graph& adj, const Levels& lv, const Pieces& pc,
                                     const Unwrapped& uw) {
  const LevelForm& form = in.form;
  const std::size_t n = in.cloud.size(), np_ = std::size_t(pc.count);
  const int nc = int(in.cuts.size());
  const Points& x = in.cloud.positions();
  const double h = in.cloud.spacing();
  const std::vector<int>& label = pc.label;
  const std::vector<double>& T = uw.T;
  Eigen::VectorXd P1(nc), C2(nc);
  for (int c = 0; c < nc; ++c) P1[c] = form.p1[std::size_t(c)], C2[c] = form.c2[std::size_t(c)];
  // The mismatch T_i + (increment i → j) − T_j on the neighbour pairs that close a cycle around the piece (0
  // on contractible cycles, ±P on the level circles), then snapped to the integer combination of the global
  // periods it is (with zero θ2 period: a level curve). The increment is the label-implied one,
  // T1_j − T1_i − J_ij·P1, on the pairs the labels explain (LabelCheck; the others are left out): then the
  // mismatch is exactly a combination of the periods. It was ∫ω1 (midpoint rule): on the bunny opened by
  // holes of 5 spacings the bottom cylinder's 1,390 closing pairs then spread over 0.106-0.164 around its
  // period 0.1507 (ω1 there is off by up to 10 spacings × |ω1|), and 838 of them counted as "not multiples
  // of one"; with the labels' increment all 1,390 are 0.1507.
  const LabelCheck consistent(in);
  std::vector<std::vector<double>> closing(np_);
  const double small = 10 * h * uw.w_median;
  for (std::size_t i = 0; i < n; ++i)
    for (int j : adj[i]) {
      if (label[std::size_t(j)] != label[i] || !lv.same_piece(int(i), j)) continue;
      if (!consistent(int(i), j)) continue;
      const double step =
          form.T1[Eigen::Index(j)] - form.T1[Eigen::Index(i)] - cut_jumps(in.cuts, int(i), j).cast<double>().dot(P1);
      const double mis = T[i] + step - T[std::size_t(j)];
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
    if (loop.empty() || !in.on_rim(std::size_t(loop.front()))) continue;
    Eigen::VectorXi N = Eigen::VectorXi::Zero(nc);
    for (std::size_t a = 0; a < loop.size(); ++a) N += cut_jumps(in.cuts, loop[a], loop[(a + 1) % loop.size()]);
    const double P = std::abs(N.cast<double>().dot(P1));
    if (P > 0) rim_period[std::size_t(label[std::size_t(loop.front())])] = P;
  }
  std::vector<double> period(np_, 0);
  for (int k = 0; k < pc.count; ++k) {
    const Vec3& at = x[std::size_t(uw.root[std::size_t(k)])];
    std::vector<double>& m = closing[std::size_t(k)];
    if (m.empty())
      throw Error("patches: the piece of " + std::to_string(pc.points[std::size_t(k)]) + " points at " + where(at) +
                  " between two critical levels of θ2 is not a cylinder (all its closed paths are contractible); the "
                  "zeros or the levels are inaccurate: resample more densely or use more neighbours");
    std::nth_element(m.begin(), m.begin() + std::ptrdiff_t(m.size() / 2), m.end());
    const double est = m[m.size() / 2];
    int odd = 0;
    for (double v : m)
      if (std::abs(v - est * std::round(v / est)) > 0.05 * est) ++odd;
    if (odd > int(m.size()) / 10)
      throw Error("patches: the piece of " + std::to_string(pc.points[std::size_t(k)]) + " points at " + where(at) +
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
  return period;
}

}  // namespace ps::param::patches
