#include "core/param/chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/common/error.h"

namespace ps::param {

Vec2 lattice_difference(const Vec2& a, const Vec2& b, const std::vector<Vec2>& lattice) {
  Vec2 d = b - a;
  if (lattice.empty()) return d;
  if (lattice.size() <= 2) {
    Vec2 best = d;
    const int m = lattice.size() > 1 ? 1 : 0;
    for (int s = -1; s <= 1; ++s)
      for (int t = -m; t <= m; ++t) {
        Vec2 c = d + double(s) * lattice[0];
        if (lattice.size() > 1) c += double(t) * lattice[1];
        if (c.squaredNorm() < best.squaredNorm()) best = c;
      }
    return best;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const Vec2& v : lattice)
      for (double s : {-1.0, 1.0})
        if ((d + s * v).squaredNorm() < d.squaredNorm() * (1 - 1e-12)) d += s * v, changed = true;
  }
  return d;
}

MapQuality map_quality(const pointcloud::Cloud& cloud, const GradientOperator& grad, const std::vector<Vec2>& theta,
                       const std::vector<Vec2>& lattice, const std::vector<int>& zeros, double exclusion,
                       const std::vector<Cut>& slit_cuts, const std::vector<Vec2>& slits) {
  const std::size_t n = cloud.size();
  MapQuality q;
  q.lambda.assign(n, 0);
  q.distortion.assign(n, 0);
  std::vector<char> excluded(n, 0);
  if (!zeros.empty() && exclusion > 0)
    for (int z : zeros)
      for (int i : cloud.tree().radius(cloud.position(std::size_t(z)), exclusion)) excluded[std::size_t(i)] = 1;
  std::vector<double> kept;
  kept.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix2d J =
        grad.jacobian(int(i), [&](int a, int b) {
          Vec2 d = lattice_difference(theta[std::size_t(a)], theta[std::size_t(b)], lattice);
          for (std::size_t c = 0; c < slit_cuts.size(); ++c) d -= double(slit_cuts[c].jump(a, b)) * slits[c];
          return d;
        });
    // Singular values of a 2×2 matrix in closed form: σ1² + σ2² = |J|_F², σ1 σ2 = |det J|.
    const double fro = J.squaredNorm(), det = std::abs(J.determinant());
    const double disc = std::sqrt(std::max(0.0, fro * fro - 4 * det * det));
    const double s1 = std::sqrt(0.5 * (fro + disc)), s2 = s1 > 0 ? det / s1 : 0;
    q.lambda[i] = s1 * s2 > 0 ? 1.0 / std::sqrt(s1 * s2) : 0;
    if (excluded[i]) continue;
    q.distortion[i] = s2 > 0 ? s1 / s2 : std::numeric_limits<double>::infinity();
    kept.push_back(q.distortion[i]);
  }
  if (!kept.empty()) {
    double sum = 0;
    for (double v : kept) sum += v;
    q.mean = sum / double(kept.size());
    std::sort(kept.begin(), kept.end());
    q.p95 = kept[std::min(kept.size() - 1, std::size_t(0.95 * double(kept.size())))];
    q.max = kept.back();
  }
  return q;
}

void finish_chart(const pointcloud::Cloud& cloud, const GradientOperator& grad, Chart chart, Parameterization& out) {
  const std::size_t n = cloud.size();
  require(chart.theta.size() == n, "parameterization: the chart has the wrong size");
  // Scale: mean λ = 1 (λ scales as 1/s when θ scales by s).
  std::vector<Vec2> unwrap = chart.lattice;
  {
    const MapQuality q0 = map_quality(cloud, grad, chart.theta, unwrap, {}, 0, chart.slit_cuts, chart.slits);
    double sum = 0;
    std::size_t cnt = 0;
    for (double l : q0.lambda)
      if (l > 0 && std::isfinite(l)) sum += l, ++cnt;
    require(cnt > 0, "parameterization: the map is degenerate everywhere (all Jacobians vanish)");
    const double s = sum / double(cnt);
    for (auto& t : chart.theta) t *= s;
    for (auto& l : chart.lattice) l *= s;
    for (auto& l : chart.slits) l *= s;
    for (auto& l : unwrap) l *= s;
    for (auto& p : chart.periods) p[0] *= s, p[1] *= s;
    for (auto& w : chart.omega1) w *= s;
    for (auto& w : chart.omega2) w *= s;
  }
  // Wrap into the fundamental domain spanned by the lattice, starting at the minimum corner.
  if (!chart.lattice.empty()) {
    Eigen::Matrix2d B = Eigen::Matrix2d::Identity();
    B.col(0) = chart.lattice[0];
    if (chart.lattice.size() > 1)
      B.col(1) = chart.lattice[1];
    else
      B.col(1) = Vec2(-chart.lattice[0].y(), chart.lattice[0].x()).normalized();
    const Eigen::Matrix2d Bi = B.inverse();
    Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    for (const auto& t : chart.theta) lo = lo.cwiseMin(Bi * t);
    for (auto& t : chart.theta) {
      Vec2 a = Bi * t;
      a[0] -= std::floor(a[0] - lo[0]);
      if (chart.lattice.size() > 1) a[1] -= std::floor(a[1] - lo[1]);
      t = B * a;
    }
  }
  // Domain from the origin.
  {
    Vec2 lo = chart.theta.front();
    for (const auto& t : chart.theta) lo = lo.cwiseMin(t);
    for (auto& t : chart.theta) t -= lo;
  }
  const MapQuality q =
      map_quality(cloud, grad, chart.theta, unwrap, chart.zeros, 3 * cloud.spacing(), chart.slit_cuts, chart.slits);
  out.theta = chart.theta;
  out.lambda = q.lambda;
  out.distortion = q.distortion;
  out.distortion_mean = q.mean;
  out.distortion_p95 = q.p95;
  out.distortion_max = q.max;
  out.omega1 = chart.omega1;
  out.omega2 = chart.omega2;
  out.zeros = chart.zeros;
  out.periods = chart.periods;
  out.patch.assign(n, 0);
  Patch p;
  p.kind = chart.kind;
  for (const auto& t : chart.theta) p.domain.extend(t);
  p.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.points[i] = int(i);
  out.patches = {p};
  out.seams.clear();
  // Periodic sides: lattice vectors along θ2 glue side 2 to side 3, along θ1 side 0 to side 1.
  for (const Vec2& l : chart.lattice) {
    Seam s;
    s.patch_a = s.patch_b = 0;
    const bool vertical = std::abs(l.y()) >= std::abs(l.x());
    s.side_a = vertical ? 2 : 0;
    s.side_b = vertical ? 3 : 1;
    // A point near the θ min side of patch_a is the point + l in patch_b's coordinates.
    s.translation = vertical ? (l.y() > 0 ? l : Vec2(-l)) : (l.x() > 0 ? l : Vec2(-l));
    s.from = vertical ? p.domain.min().x() : p.domain.min().y();
    s.to = vertical ? p.domain.max().x() : p.domain.max().y();
    out.seams.push_back(s);
  }
}

}  // namespace ps::param
