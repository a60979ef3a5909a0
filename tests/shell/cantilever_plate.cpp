#include "tests/shell/cantilever_plate.h"

#include <algorithm>

namespace ps::shell::testing {

CantileverPlate::CantileverPlate(int points) : shape(plate(1.0, 0.5, points)) {
  for (std::size_t i = 0; i < shape.cloud->size(); ++i) {
    const Vec3& x = shape.cloud->position(i);
    if (x.x() < -0.5 + 1e-9) edge.push_back(int(i));
    if ((x - Vec3(0.5, 0.25, 0)).norm() < 0.03 || (x - Vec3(0.5, -0.25, 0)).norm() < 0.03) corners.push_back(int(i));
  }
  tip = shape.cloud->nearest(Vec3(0.5, 0.25, 0));
}

ShellOptions CantileverPlate::options(bool nonlinear, int nodes) const {
  ShellOptions o;
  o.material.E = 7e10;
  o.material.nu = 0.33;
  o.material.thickness = 0.002;
  o.material.density = 2700;
  o.damping_mass = 2.0;
  o.nonlinear = nonlinear;
  o.discretization.target_nodes = nodes;
  o.discretization.basis = Basis::cubic;
  return o;
}

void CantileverPlate::load(Shell& s) const {
  s.clamp(edge);
  s.force(corners, [](double t) { return Vec3(0, 0, -2.0 * std::min(t / 0.1, 1.0)); });
}

}  // namespace ps::shell::testing
