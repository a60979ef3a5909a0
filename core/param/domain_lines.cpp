#include "core/param/domain_lines.h"

namespace ps::param {

std::vector<io::Polyline> patch_outlines(const Parameterization& p) {
  std::vector<io::Polyline> out;
  for (std::size_t k = 0; k < p.patches.size(); ++k) {
    const auto& box = p.patches[k].domain;
    io::Polyline line;
    line.tag = int(k);
    line.kind = io::line_kind::patch;
    const Vec2 lo = box.min(), hi = box.max();
    line.points = {Vec3(lo.x(), lo.y(), 0), Vec3(hi.x(), lo.y(), 0), Vec3(hi.x(), hi.y(), 0), Vec3(lo.x(), hi.y(), 0),
                   Vec3(lo.x(), lo.y(), 0)};
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<io::Polyline> seam_lines(const Parameterization& p) {
  std::vector<io::Polyline> out;
  for (std::size_t k = 0; k < p.seams.size(); ++k) {
    const Seam& seam = p.seams[k];
    const auto& box = p.patches[std::size_t(seam.patch_a)].domain;
    io::Polyline line;
    line.tag = int(k);
    line.kind = io::line_kind::seam;
    const bool along_theta1 = seam.side_a >= 2;  // sides 2, 3: θ2 = const, the glued interval runs along θ1
    const double at = seam.side_a == 0 ? box.min().x() : seam.side_a == 1 ? box.max().x()
                     : seam.side_a == 2 ? box.min().y() : box.max().y();
    line.points = {along_theta1 ? Vec3(seam.from, at, 0) : Vec3(at, seam.from, 0),
                   along_theta1 ? Vec3(seam.to, at, 0) : Vec3(at, seam.to, 0)};
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace ps::param
