#include "core/fracture/crack_curves.h"

#include <algorithm>

#include "core/common/error.h"

namespace ps::fracture {

namespace {

// The deformed position at (patch, θ), or false where no shape function is defined (outside the material).
bool deformed_at(const shell::Shell& shell, int patch, const Vec2& theta, Vec3& x) {
  const shell::Discretization& d = shell.discretization();
  shell::ShapeValues s;
  try {
    s = d.evaluate(patch, theta, 0);
  } catch (const Error&) {
    return false;
  }
  const Eigen::VectorXd& u = shell.state().u;
  x = Vec3::Zero();
  for (int k = 0; k < s.size(); ++k) {
    const int I = s.nodes[std::size_t(k)];
    x += s.N[k] * (d.reference[std::size_t(I)] + (u.size() >= 3 * (I + 1) ? Vec3(u.segment<3>(3 * I)) : Vec3::Zero()));
  }
  return x.allFinite();
}

}  // namespace

std::vector<CrackCurve> crack_curves(const std::vector<Crack>& cracks, const shell::Shell& shell) {
  std::vector<CrackCurve> out;
  const shell::Discretization& d = shell.discretization();
  for (std::size_t k = 0; k < cracks.size(); ++k)
    for (const CrackPiece& piece : cracks[k].pieces) {
      CrackCurve c;
      c.crack = int(k);
      c.patch = piece.patch;
      const std::size_t n = piece.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 q = piece.points[i];
        const Vec2 e = n < 2 ? Vec2(1, 0)
                             : Vec2(piece.points[std::min(i + 1, n - 1)] - piece.points[i > 0 ? i - 1 : 0]).normalized();
        const int leaf = d.tree.locate(piece.patch, q);
        const double h = 1e-3 * (leaf >= 0 ? d.tree.cell(leaf).size.maxCoeff() : d.tree.spacing());
        const Vec2 side = h * Vec2(-e.y(), e.x());
        Vec3 a, b;
        const bool left = deformed_at(shell, piece.patch, q + side, a), right = deformed_at(shell, piece.patch, q - side, b);
        if (!left && !right && !deformed_at(shell, piece.patch, q, a)) continue;
        if (!left) a = right ? b : a;
        if (!right) b = a;
        c.theta.push_back(q);
        c.position.push_back(0.5 * (a + b));
        c.opening.push_back((a - b).norm());
      }
      if (!c.position.empty()) out.push_back(std::move(c));
    }
  return out;
}

io::PointData crack_curve_data(const std::vector<CrackCurve>& curves) {
  io::PointData data;
  std::vector<double> crack, patch, opening, theta;
  for (const CrackCurve& c : curves) {
    io::Polyline line;
    line.kind = io::line_kind::crack;
    line.tag = c.crack + 1;
    for (std::size_t i = 0; i < c.position.size(); ++i) {
      data.positions.push_back(c.position[i]);
      crack.push_back(c.crack + 1);
      patch.push_back(c.patch);
      opening.push_back(c.opening[i]);
      theta.insert(theta.end(), {c.theta[i].x(), c.theta[i].y()});
      line.points.push_back(c.position[i]);
    }
    if (line.points.size() >= 2) data.lines.push_back(std::move(line));
  }
  data.add_scalar("crack", crack);
  data.add_scalar("patch", patch);
  data.add_scalar("opening", opening);
  data.add("theta", 2, theta);
  return data;
}

}  // namespace ps::fracture
