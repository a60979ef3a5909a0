#include "core/shell/kirchhoff_love.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/error.h"

namespace ps::shell {

namespace {

using Mat3 = Eigen::Matrix3d;

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// Blocks of y: 0 a1, 1 a2, 2 a11, 3 a12, 4 a22.
inline Vec3 blk(const Local& y, int b) { return y.segment<3>(3 * b); }

// Which y block holds a_αβ for the curvature slot k (b11, b22, b12).
constexpr int curvature_block[3] = {2, 4, 3};

// Derivatives of the unit normal n = c/|c|, c = a1 × a2, needed for b_αβ = a_αβ · n.
struct NormalDerivs {
  Vec3 n;
  double j;
  Mat3 P;        // I − n nᵀ
  Mat3 dn_da1;   // ∂n/∂a1 (3×3, row = component of n)
  Mat3 dn_da2;
};

NormalDerivs normal_derivs(const Vec3& a1, const Vec3& a2) {
  NormalDerivs r;
  const Vec3 c = a1.cross(a2);
  r.j = c.norm();
  require(r.j > 0 && std::isfinite(r.j), "Kirchhoff-Love: degenerate surface (a1 parallel to a2) at a quadrature point");
  r.n = c / r.j;
  r.P = Mat3::Identity() - r.n * r.n.transpose();
  // ∂c/∂a1 = −[a2]×, ∂c/∂a2 = [a1]×; ∂n/∂c = P/j.
  r.dn_da1 = -r.P * skew(a2) / r.j;
  r.dn_da2 = r.P * skew(a1) / r.j;
  return r;
}

// Second derivatives of f(a1, a2) = v · n(a1, a2) for a fixed v: blocks (a1a1, a1a2, a2a2).
void normal_second(const NormalDerivs& nd, const Vec3& a1, const Vec3& a2, const Vec3& v, Mat3& h11, Mat3& h12,
                   Mat3& h22) {
  const double vn = v.dot(nd.n);
  const Mat3 G = (-v * nd.n.transpose() - nd.n * v.transpose() -
                  vn * (Mat3::Identity() - 3.0 * nd.n * nd.n.transpose())) / (nd.j * nd.j);
  const Mat3 C1 = -skew(a2), C2 = skew(a1);
  const Vec3 w = nd.P * v / nd.j;  // ∇_c (v · c/|c|)
  h11 = C1.transpose() * G * C1;
  h22 = C2.transpose() * G * C2;
  // c = a1 × a2 is bilinear: ∂²(w·c)/∂a1∂a2 = −[w]×.
  h12 = C1.transpose() * G * C2 - skew(w);
}

// Jacobian ∂s/∂y of the six strains at y (the same in the linear and nonlinear kinematics at y = ȳ).
Eigen::Matrix<double, 6, 15> strain_jacobian_at(const Local& y, const NormalDerivs& nd) {
  Eigen::Matrix<double, 6, 15> S = Eigen::Matrix<double, 6, 15>::Zero();
  const Vec3 a1 = blk(y, 0), a2 = blk(y, 1);
  S.block<1, 3>(0, 0) = a1.transpose();
  S.block<1, 3>(1, 3) = a2.transpose();
  S.block<1, 3>(2, 0) = a2.transpose();
  S.block<1, 3>(2, 3) = a1.transpose();
  for (int k = 0; k < 3; ++k) {
    const double f = (k == 2) ? -2.0 : -1.0;  // β = b̄ − b, shear slot doubled
    const int vb = curvature_block[k];
    const Vec3 v = blk(y, vb);
    S.block<1, 3>(3 + k, 0) = f * (nd.dn_da1.transpose() * v).transpose();
    S.block<1, 3>(3 + k, 3) = f * (nd.dn_da2.transpose() * v).transpose();
    S.block<1, 3>(3 + k, 3 * vb) = f * nd.n.transpose();
  }
  return S;
}

}  // namespace

Local gather_local(const ShapeDerivs& d, const Eigen::Matrix3Xd& x) {
  require(d.cols() == x.cols(), "Kirchhoff-Love: shape table and node positions disagree in size");
  Local y;
  for (int b = 0; b < 5; ++b) y.segment<3>(3 * b) = x * d.row(b + 1).transpose();
  return y;
}

SurfaceFrame surface_frame(const Local& y) {
  SurfaceFrame f;
  f.a1 = blk(y, 0);
  f.a2 = blk(y, 1);
  const Vec3 c = f.a1.cross(f.a2);
  f.jacobian = c.norm();
  f.a3 = f.jacobian > 0 ? Vec3(c / f.jacobian) : Vec3::Zero();
  f.metric << f.a1.dot(f.a1), f.a1.dot(f.a2), f.a1.dot(f.a2), f.a2.dot(f.a2);
  f.curvature = Vec3(blk(y, 2).dot(f.a3), blk(y, 4).dot(f.a3), blk(y, 3).dot(f.a3));
  return f;
}

ReferencePoint make_reference(const Local& y_ref, double nu) {
  ReferencePoint r;
  r.y = y_ref;
  r.frame = surface_frame(y_ref);
  const double det = r.frame.metric.determinant();
  require(r.frame.jacobian > 0 && det > 1e-300 && std::isfinite(det),
          "Kirchhoff-Love: degenerate reference surface at a quadrature point (a1 x a2 = 0)");
  r.metric_inverse = r.frame.metric.inverse();
  r.D = voigt_constitutive(r.metric_inverse, nu);
  r.strain_jacobian = strain_jacobian_at(y_ref, normal_derivs(r.frame.a1, r.frame.a2));
  return r;
}

Strains strains(const ReferencePoint& ref, const Local& y, Kinematics kin) {
  if (kin == Kinematics::linear) return ref.strain_jacobian * (y - ref.y);
  const SurfaceFrame f = surface_frame(y);
  require(f.jacobian > 0 && std::isfinite(f.jacobian),
          "Kirchhoff-Love: the deformed surface degenerates at a quadrature point (a1 parallel to a2)");
  const Eigen::Matrix2d& A = ref.frame.metric;
  Strains s;
  s << 0.5 * (f.metric(0, 0) - A(0, 0)), 0.5 * (f.metric(1, 1) - A(1, 1)), f.metric(0, 1) - A(0, 1),
      ref.frame.curvature(0) - f.curvature(0), ref.frame.curvature(1) - f.curvature(1),
      2 * (ref.frame.curvature(2) - f.curvature(2));
  return s;
}

LocalEnergy local_energy(const Material& m, const ReferencePoint& ref, const Local& y, Kinematics kin, int order) {
  LocalEnergy e;
  const double cm = m.membrane_stiffness(), cb = m.bending_stiffness();
  const Strains s = strains(ref, y, kin);
  const Vec3 sm = s.head<3>(), sb = s.tail<3>();
  const Vec3 nm = cm * (ref.D * sm), nb = cb * (ref.D * sb);  // stress resultants n, m (Voigt)
  e.membrane = 0.5 * sm.dot(nm);
  e.bending = 0.5 * sb.dot(nb);
  if (order < 1) return e;

  Strains sigma;
  sigma << nm, nb;
  Eigen::Matrix<double, 6, 6> Dblk = Eigen::Matrix<double, 6, 6>::Zero();
  Dblk.topLeftCorner<3, 3>() = cm * ref.D;
  Dblk.bottomRightCorner<3, 3>() = cb * ref.D;

  if (kin == Kinematics::linear) {
    const auto& S = ref.strain_jacobian;
    e.gradient = S.transpose() * sigma;
    if (order >= 2) e.hessian = S.transpose() * Dblk * S;
    return e;
  }

  const Vec3 a1 = blk(y, 0), a2 = blk(y, 1);
  const NormalDerivs nd = normal_derivs(a1, a2);
  const Eigen::Matrix<double, 6, 15> S = strain_jacobian_at(y, nd);
  e.gradient = S.transpose() * sigma;
  if (order < 2) return e;

  // Material part Sᵀ D S plus the geometric part Σ_k σ_k ∂²s_k/∂y².
  e.hessian = S.transpose() * Dblk * S;
  const Mat3 I = Mat3::Identity();
  e.hessian.block<3, 3>(0, 0) += sigma(0) * I;
  e.hessian.block<3, 3>(3, 3) += sigma(1) * I;
  e.hessian.block<3, 3>(0, 3) += sigma(2) * I;
  e.hessian.block<3, 3>(3, 0) += sigma(2) * I;
  for (int k = 0; k < 3; ++k) {
    const double f = ((k == 2) ? -2.0 : -1.0) * sigma(3 + k);
    if (f == 0) continue;
    const int vb = curvature_block[k];
    Mat3 h11, h12, h22;
    normal_second(nd, a1, a2, blk(y, vb), h11, h12, h22);
    e.hessian.block<3, 3>(0, 0) += f * h11;
    e.hessian.block<3, 3>(3, 3) += f * h22;
    e.hessian.block<3, 3>(0, 3) += f * h12;
    e.hessian.block<3, 3>(3, 0) += f * h12.transpose();
    // ∂²(v·n)/∂v∂a_γ = ∂n/∂a_γ.
    e.hessian.block<3, 3>(3 * vb, 0) += f * nd.dn_da1;
    e.hessian.block<3, 3>(0, 3 * vb) += f * nd.dn_da1.transpose();
    e.hessian.block<3, 3>(3 * vb, 3) += f * nd.dn_da2;
    e.hessian.block<3, 3>(3, 3 * vb) += f * nd.dn_da2.transpose();
  }
  return e;
}

Eigen::VectorXd nodal_gradient(const ShapeDerivs& d, const Local& g) {
  const int n = int(d.cols());
  Eigen::VectorXd out(3 * n);
  for (int I = 0; I < n; ++I) {
    Vec3 gi = Vec3::Zero();
    for (int b = 0; b < 5; ++b) gi += d(b + 1, I) * g.segment<3>(3 * b);
    out.segment<3>(3 * I) = gi;
  }
  return out;
}

Eigen::MatrixXd nodal_hessian(const ShapeDerivs& d, const Local15& h) {
  const int n = int(d.cols());
  // G = h · Φ where Φ (15 × 3n) maps nodal dofs to y; then K = Φᵀ G. Φ is block-diagonal per component,
  // so both products are formed block by block.
  Eigen::Matrix<double, 15, Eigen::Dynamic> G(15, 3 * n);
  for (int J = 0; J < n; ++J) {
    Eigen::Matrix<double, 15, 3> gj = Eigen::Matrix<double, 15, 3>::Zero();
    for (int b = 0; b < 5; ++b) gj.noalias() += d(b + 1, J) * h.middleCols<3>(3 * b);
    G.middleCols<3>(3 * J) = gj;
  }
  Eigen::MatrixXd K(3 * n, 3 * n);
  for (int I = 0; I < n; ++I) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> row = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 3 * n);
    for (int b = 0; b < 5; ++b) row.noalias() += d(b + 1, I) * G.middleRows<3>(3 * b);
    K.middleRows<3>(3 * I) = row;
  }
  return K;
}

PointContribution point_contribution(const Material& m, const ReferencePoint& ref, const ShapeDerivs& d,
                                     const Eigen::Matrix3Xd& x, double weight, Kinematics kin, int order) {
  const double w = weight * ref.frame.jacobian;
  const LocalEnergy e = local_energy(m, ref, gather_local(d, x), kin, order);
  PointContribution c;
  c.membrane = w * e.membrane;
  c.bending = w * e.bending;
  if (order >= 1) c.gradient = w * nodal_gradient(d, e.gradient);
  if (order >= 2) c.hessian = w * nodal_hessian(d, e.hessian);
  return c;
}

}  // namespace ps::shell
