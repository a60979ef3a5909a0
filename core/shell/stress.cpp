#include "core/shell/stress.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace ps::shell {

namespace {

// Contravariant Voigt (t11, t22, t12) → components in the orthonormal frame (e1, e2).
Vec3 to_frame(const Vec3& t, const Vec3& a1, const Vec3& a2, const Vec3& e1, const Vec3& e2) {
  // T = t^{αβ} a_α ⊗ a_β ; T_ij = e_iᵀ T e_j
  const Eigen::Vector2d p1(a1.dot(e1), a2.dot(e1)), p2(a1.dot(e2), a2.dot(e2));
  Eigen::Matrix2d T;
  T << t(0), t(2), t(2), t(1);
  return Vec3(p1.dot(T * p1), p2.dot(T * p2), p1.dot(T * p2));
}

}  // namespace

PointStress point_stress(const Material& m, const ReferencePoint& ref, const Local& y, Kinematics kin) {
  PointStress s;
  const Strains st = strains(ref, y, kin);
  const Vec3 n = m.membrane_stiffness() * (ref.D * Vec3(st.head<3>()));
  const Vec3 mo = m.bending_stiffness() * (ref.D * Vec3(st.tail<3>()));
  s.membrane_energy = 0.5 * n.dot(st.head<3>());
  s.bending_energy = 0.5 * mo.dot(st.tail<3>());
  const Vec3& a1 = ref.frame.a1;
  const Vec3& a2 = ref.frame.a2;
  s.e1 = a1.normalized();
  s.e2 = ref.frame.a3.cross(s.e1);
  s.membrane = to_frame(n, a1, a2, s.e1, s.e2);
  s.bending = to_frame(mo, a1, a2, s.e1, s.e2);
  const double h = m.thickness;
  s.top = s.membrane / h + 6 * s.bending / (h * h);
  s.bottom = s.membrane / h - 6 * s.bending / (h * h);
  bool first = true;
  for (const Vec3* f : {&s.top, &s.bottom}) {
    Eigen::Matrix2d S;
    S << (*f)(0), (*f)(2), (*f)(2), (*f)(1);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
    const double v = es.eigenvalues()(1);
    if (first || v > s.max_principal) {
      s.max_principal = v;
      const Eigen::Vector2d d = es.eigenvectors().col(1);
      s.direction = (d(0) * s.e1 + d(1) * s.e2).normalized();
      first = false;
    }
  }
  return s;
}

}  // namespace ps::shell
