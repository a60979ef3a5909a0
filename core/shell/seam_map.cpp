#include "core/shell/seam_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"

namespace ps::shell {

double side_line(const Eigen::AlignedBox2d& domain, int side) {
  switch (side) {
    case 0: return domain.min().x();
    case 1: return domain.max().x();
    case 2: return domain.min().y();
    default: return domain.max().y();
  }
}

double beyond_side(const Eigen::AlignedBox2d& domain, int side, const Vec2& theta) {
  switch (side) {
    case 0: return domain.min().x() - theta.x();
    case 1: return theta.x() - domain.max().x();
    case 2: return domain.min().y() - theta.y();
    default: return theta.y() - domain.max().y();
  }
}

namespace {

// A point on the side's line at coordinate s along it.
Vec2 point_on_side(const Eigen::AlignedBox2d& domain, int side, double s) {
  Vec2 p;
  p[across_axis(side)] = side_line(domain, side);
  p[along_axis(side)] = s;
  return p;
}

}  // namespace

std::vector<SeamMap> seam_maps(const param::Parameterization& param) {
  std::vector<SeamMap> maps;
  const int np = int(param.patches.size());
  for (std::size_t k = 0; k < param.seams.size(); ++k) {
    const param::Seam& s = param.seams[k];
    const std::string what = "seam " + std::to_string(k);
    require(s.patch_a >= 0 && s.patch_a < np && s.patch_b >= 0 && s.patch_b < np,
            what + ": patch index out of range (" + std::to_string(np) + " patches)");
    require(s.side_a >= 0 && s.side_a < 4 && s.side_b >= 0 && s.side_b < 4, what + ": side must be 0..3");
    require((s.rotation.transpose() * s.rotation - Eigen::Matrix2d::Identity()).norm() < 1e-9,
            what + ": transition map rotation is not orthogonal");
    const Eigen::AlignedBox2d& da = param.patches[std::size_t(s.patch_a)].domain;
    const Eigen::AlignedBox2d& db = param.patches[std::size_t(s.patch_b)].domain;
    SeamMap f;
    f.from_patch = s.patch_a;
    f.side = s.side_a;
    f.to_patch = s.patch_b;
    f.rotation = s.rotation;
    f.translation = s.translation;
    const int ax = along_axis(s.side_a);
    if (s.from < s.to) {
      f.lo = s.from;
      f.hi = s.to;
    } else {
      f.lo = da.min()[ax];
      f.hi = da.max()[ax];
    }
    maps.push_back(f);

    SeamMap b;
    b.from_patch = s.patch_b;
    b.side = s.side_b;
    b.to_patch = s.patch_a;
    b.rotation = s.rotation.transpose();
    b.translation = -(s.rotation.transpose() * s.translation);
    // The glued interval seen from patch_b: the images of its end points, along side_b.
    const Vec2 e0 = f.apply(point_on_side(da, s.side_a, f.lo));
    const Vec2 e1 = f.apply(point_on_side(da, s.side_a, f.hi));
    const int bx = along_axis(s.side_b);
    b.lo = std::min(e0[bx], e1[bx]);
    b.hi = std::max(e0[bx], e1[bx]);
    (void)db;
    maps.push_back(b);
  }
  return maps;
}

bool crosses_glued_part(const SeamMap& map, const Eigen::AlignedBox2d& domain, const Vec2& inside,
                        const Vec2& outside) {
  const int ac = across_axis(map.side), al = along_axis(map.side);
  const double line = side_line(domain, map.side);
  const double den = outside[ac] - inside[ac];
  double s;
  if (std::abs(den) < 1e-300) {
    s = inside[al];
  } else {
    double t = (line - inside[ac]) / den;
    t = std::clamp(t, 0.0, 1.0);
    s = inside[al] + t * (outside[al] - inside[al]);
  }
  const double tol = 1e-9 * (domain.sizes().maxCoeff() + 1.0);
  return s >= map.lo - tol && s <= map.hi + tol;
}

}  // namespace ps::shell
