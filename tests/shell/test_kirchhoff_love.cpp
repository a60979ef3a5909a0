// Kirchhoff–Love kernel: derivatives against finite differences, rigid-motion invariance, and the
// flat-plate reduction (docs/shell.md). Shape functions: the 9-node biquadratic Lagrange element on
// [-1, 1]², whose derivatives are exact polynomials, so the kernel is tested apart from the MLS code.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/shell/kirchhoff_love.h"

using namespace ps;
using namespace ps::shell;

namespace {

// 1-D quadratic Lagrange basis on nodes -1, 0, 1 and its first two derivatives.
void lag1(double t, double v[3], double d[3], double dd[3]) {
  v[0] = 0.5 * t * (t - 1); v[1] = 1 - t * t; v[2] = 0.5 * t * (t + 1);
  d[0] = t - 0.5; d[1] = -2 * t; d[2] = t + 0.5;
  dd[0] = 1; dd[1] = -2; dd[2] = 1;
}

ShapeDerivs lagrange9(double u, double v) {
  double a[3], da[3], dda[3], b[3], db[3], ddb[3];
  lag1(u, a, da, dda);
  lag1(v, b, db, ddb);
  ShapeDerivs d(6, 9);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int k = 3 * j + i;
      d.col(k) << a[i] * b[j], da[i] * b[j], a[i] * db[j], dda[i] * b[j], da[i] * db[j], a[i] * ddb[j];
    }
  return d;
}

// Reference nodes of a doubly curved patch z = 0.3 u² − 0.2 u v + 0.15 v² (scaled by s).
Eigen::Matrix3Xd curved_nodes(double s = 1) {
  Eigen::Matrix3Xd X(3, 9);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double u = i - 1.0, v = j - 1.0;
      X.col(3 * j + i) = s * Vec3(u, v, 0.3 * u * u - 0.2 * u * v + 0.15 * v * v);
    }
  return X;
}

Material test_material() {
  Material m;
  m.E = 2.1e3;
  m.nu = 0.3;
  m.thickness = 0.05;
  return m;
}

double energy_at(const Material& m, const ReferencePoint& ref, const ShapeDerivs& d, const Eigen::Matrix3Xd& x,
                 Kinematics kin) {
  auto c = point_contribution(m, ref, d, x, 1.0, kin, 0);
  return c.membrane + c.bending;
}

Eigen::VectorXd flat(const Eigen::Matrix3Xd& x) { return Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()); }
Eigen::Matrix3Xd unflat(const Eigen::VectorXd& v) { return Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, v.size() / 3); }

void check_derivatives(Kinematics kin, double amplitude) {
  const Material m = test_material();
  const ShapeDerivs d = lagrange9(0.31, -0.47);
  const Eigen::Matrix3Xd X = curved_nodes();
  const ReferencePoint ref = make_reference(gather_local(d, X), m.nu);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::Matrix3Xd x = X;
  for (int i = 0; i < x.size(); ++i) x.data()[i] += amplitude * U(rng);

  const auto c = point_contribution(m, ref, d, x, 1.0, kin, 2);
  const Eigen::VectorXd x0 = flat(x);
  const double h = 1e-5;
  Eigen::VectorXd g_fd(x0.size());
  Eigen::MatrixXd H_fd(x0.size(), x0.size());
  for (int i = 0; i < x0.size(); ++i) {
    Eigen::VectorXd xp = x0, xm = x0;
    xp(i) += h;
    xm(i) -= h;
    g_fd(i) = (energy_at(m, ref, d, unflat(xp), kin) - energy_at(m, ref, d, unflat(xm), kin)) / (2 * h);
    const auto cp = point_contribution(m, ref, d, unflat(xp), 1.0, kin, 1);
    const auto cm = point_contribution(m, ref, d, unflat(xm), 1.0, kin, 1);
    H_fd.col(i) = (cp.gradient - cm.gradient) / (2 * h);
  }
  EXPECT_GT(c.gradient.norm(), 0);
  EXPECT_LT((g_fd - c.gradient).norm(), 1e-6 * c.gradient.norm());
  EXPECT_LT((H_fd - c.hessian).norm(), 1e-6 * c.hessian.norm());
  EXPECT_LT((c.hessian - c.hessian.transpose()).norm(), 1e-12 * c.hessian.norm());
}

}  // namespace

TEST(KirchhoffLove, GradientHessianMatchFiniteDifferencesNonlinear) { check_derivatives(Kinematics::nonlinear, 0.2); }
TEST(KirchhoffLove, GradientHessianMatchFiniteDifferencesLinear) { check_derivatives(Kinematics::linear, 0.2); }

TEST(KirchhoffLove, NonlinearEnergyIsZeroUnderFiniteRigidMotion) {
  const Material m = test_material();
  const ShapeDerivs d = lagrange9(-0.2, 0.6);
  const Eigen::Matrix3Xd X = curved_nodes();
  const ReferencePoint ref = make_reference(gather_local(d, X), m.nu);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
  Eigen::Matrix3Xd x = (R * X).colwise() + Vec3(3, -2, 5);
  const auto c = point_contribution(m, ref, d, x, 1.0, Kinematics::nonlinear, 1);
  EXPECT_LT(c.membrane + c.bending, 1e-20);
  EXPECT_LT(c.gradient.norm(), 1e-9);
  // A non-rigid motion does store energy (the check above can fail).
  x.col(4) += Vec3(0, 0, 0.05);
  EXPECT_GT(energy_at(m, ref, d, x, Kinematics::nonlinear), 1e-6);
}

TEST(KirchhoffLove, LinearEnergyIsZeroUnderInfinitesimalRigidMotion) {
  const Material m = test_material();
  const ShapeDerivs d = lagrange9(0.5, 0.1);
  const Eigen::Matrix3Xd X = curved_nodes();
  const ReferencePoint ref = make_reference(gather_local(d, X), m.nu);
  const Vec3 omega(0.3, -0.2, 0.7), t(1, 2, 3);
  Eigen::Matrix3Xd x = X;
  for (int i = 0; i < 9; ++i) x.col(i) += 1e-3 * (omega.cross(X.col(i)) + t);
  EXPECT_LT(energy_at(m, ref, d, x, Kinematics::linear), 1e-22);
  // The linear strains are not rotation invariant: a finite rotation stores energy (why nonlinear exists).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Vec3::UnitX()).toRotationMatrix();
  EXPECT_GT(energy_at(m, ref, d, R * X, Kinematics::linear), 1e-3);
}

TEST(KirchhoffLove, FlatPlateReducesToPlateBendingEnergy) {
  // Flat reference plate θ = (x, y); displacement w(x, y) = c20 x² + c11 x y + c02 y² + c10 x.
  Material m = test_material();
  const ShapeDerivs d = lagrange9(0.13, -0.71);
  Eigen::Matrix3Xd X(3, 9), x(3, 9);
  const double c20 = 0.011, c11 = -0.007, c02 = 0.004, c10 = 0.002;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double u = i - 1.0, v = j - 1.0;
      X.col(3 * j + i) = Vec3(u, v, 0);
      x.col(3 * j + i) = Vec3(u, v, c20 * u * u + c11 * u * v + c02 * v * v + c10 * u);
    }
  const ReferencePoint ref = make_reference(gather_local(d, X), m.nu);
  const double wxx = 2 * c20, wyy = 2 * c02, wxy = c11, D = m.bending_stiffness(), nu = m.nu;
  const double expected = 0.5 * D * (wxx * wxx + wyy * wyy + 2 * nu * wxx * wyy + 2 * (1 - nu) * wxy * wxy);
  const auto lin = point_contribution(m, ref, d, x, 1.0, Kinematics::linear, 0);
  EXPECT_NEAR(lin.bending, expected, 1e-12 * expected);
  EXPECT_LT(lin.membrane, 1e-20);  // linear: out-of-plane motion has no membrane strain
  // Nonlinear: curvature of the exact normal differs at second order in the slopes.
  const auto nl = point_contribution(m, ref, d, x, 1.0, Kinematics::nonlinear, 0);
  EXPECT_NEAR(nl.bending, expected, 5e-3 * expected);
}

TEST(KirchhoffLove, MembraneEnergyOfUniformStretch) {
  // x = (1+e) X on a flat plate: Green strain α11 = α22 = ½((1+e)² − 1), energy Eh/(1−ν²)·(1+ν)·α².
  Material m = test_material();
  const ShapeDerivs d = lagrange9(0.4, 0.4);
  Eigen::Matrix3Xd X(3, 9);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) X.col(3 * j + i) = Vec3(i - 1.0, j - 1.0, 0);
  const ReferencePoint ref = make_reference(gather_local(d, X), m.nu);
  const double e = 0.01, a = 0.5 * ((1 + e) * (1 + e) - 1);
  const auto c = point_contribution(m, ref, d, (1 + e) * X, 1.0, Kinematics::nonlinear, 0);
  const double expected = m.membrane_stiffness() * (1 + m.nu) * a * a;
  EXPECT_NEAR(c.membrane, expected, 1e-12 * expected);
  EXPECT_LT(c.bending, 1e-20);
}

TEST(KirchhoffLove, DegenerateReferenceIsAnError) {
  const ShapeDerivs d = lagrange9(0.0, 0.0);
  Eigen::Matrix3Xd X = Eigen::Matrix3Xd::Zero(3, 9);
  for (int i = 0; i < 9; ++i) X(0, i) = i;  // all nodes on a line
  EXPECT_THROW(make_reference(gather_local(d, X), 0.3), ps::Error);
}
