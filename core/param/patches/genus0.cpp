// Genus 0 with b >= 3 boundaries (paper §3.2 on the boundary forms, eq. 1): θ2 = the combined boundary
// function, constant on every rim; its critical level curves through the b − 2 zeros cut the surface into
// 2b − 3 cylinders.
#include <algorithm>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/patches.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

using patches::LevelForm;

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
  const double sigma = patches::cut_into_cylinders(cloud, grad, fc.slit_cuts, level, options, out);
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
