// Paper §3.2 steps 2-4 for one level form: the steps of core/param/patches/internal.h in order.
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/chart.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

double cut_into_cylinders(const pointcloud::Cloud& cloud, const GradientOperator& grad, const std::vector<Cut>& cuts,
                          const LevelForm& form, const PatchOptions& options, Parameterization& out) {
  const std::size_t n = cloud.size();
  const int nc = int(cuts.size());
  const double h = cloud.spacing();
  CutInput in{cloud, grad, cuts, form, options, form.zeros};
  in.zero_points.insert(in.zero_points.end(), form.rim_zeros.begin(), form.rim_zeros.end());

  // Conformal factor and distortion of the multivalued map (θ1, θ2) with the cuts' jumps as slits:
  // the same Jacobians as the patches' (they differ from it by translations only).
  std::vector<Vec2> global(n);
  for (std::size_t i = 0; i < n; ++i) global[i] = Vec2(form.T1[Eigen::Index(i)], form.F[Eigen::Index(i)]);
  std::vector<Vec2> slits;
  for (int j = 0; j < nc; ++j) slits.push_back(Vec2(form.p1[std::size_t(j)], form.c2[std::size_t(j)]));
  const MapQuality q = map_quality(cloud, grad, global, {}, in.zero_points, 3 * h, cuts, slits);
  double sigma = 0;
  {
    double sum = 0;
    std::size_t cnt = 0;
    for (double l : q.lambda)
      if (l > 0 && std::isfinite(l)) sum += l, ++cnt;
    require(cnt > 0, "patches: the map is degenerate everywhere (all Jacobians vanish)");
    sigma = sum / double(cnt);  // θ scaled by σ: mean λ = 1
  }

  const Graph adj = neighbour_graph(grad, std::min(options.graph_k, grad.k()));
  const Levels lv = split_at_levels(in, adj);
  const Pieces pc = find_pieces(in, adj, lv);
  const Unwrapped uw = unwrap_theta1(in, adj, lv, pc);
  const std::vector<double> period = cylinder_periods(in, adj, lv, pc, uw);
  const Rectangles rect = slice_rectangles(in, lv, pc, uw, period);
  std::vector<Seam> seams = seam_table(in, adj, lv, pc, uw, rect, period, sigma);
  const std::vector<Vec2> offset = lay_out(lv, pc, rect, period);
  write_patches(in, pc, rect, period, offset, q, sigma, std::move(seams), out);
  log::detail("patches: " + std::to_string(pc.count) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
              std::to_string(lv.m) + " critical levels");
  return sigma;
}

}  // namespace ps::param::patches
