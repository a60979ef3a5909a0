#pragma once
// Stress resultants and face stresses at a point of the shell (docs/shell.md):
//   n = Eh/(1−ν²) H:α (membrane force per length),  m = Eh³/(12(1−ν²)) H:β (moment per length),
//   σ(±h/2) = n/h ± 6 m/h².
// Tensors are returned in the local orthonormal frame e1 = ā1/|ā1|, e2 = ā3 × e1 of the reference
// surface (on a plate with θ = (x, y): the usual n_xx, n_yy, n_xy and M_x, M_y, M_xy, with
// M_x = −D(w_xx + ν w_yy)). The principal stress is the eigen-decomposition of the face stress in that
// frame; its direction is returned as a 3-D vector.
#include <Eigen/Core>

#include "core/shell/kirchhoff_love.h"

namespace ps::shell {

struct PointStress {
  Vec3 membrane = Vec3::Zero();      // (n11, n22, n12) in the local frame
  Vec3 bending = Vec3::Zero();       // (m11, m22, m12)
  Vec3 top = Vec3::Zero(), bottom = Vec3::Zero();  // face stresses (σ11, σ22, σ12) at ξ = +h/2 (along ā3), −h/2
  double max_principal = 0;          // the largest principal face stress over both faces
  Vec3 direction = Vec3::Zero();     // its direction (unit, tangent to the reference surface)
  Vec3 e1 = Vec3::Zero(), e2 = Vec3::Zero();  // the local frame
  double membrane_energy = 0, bending_energy = 0;  // per unit reference area
};

PointStress point_stress(const Material& m, const ReferencePoint& ref, const Local& y, Kinematics kin);

}  // namespace ps::shell
