#pragma once
// Kirchhoff–Love thin-shell energy at one quadrature point (paper §4 eq. 6; Cirak, Ortiz & Schröder 2000;
// docs/shell.md). The kernel sees only what the discretization hands it: the shape-function derivatives of
// the active nodes at the point and their positions. Nothing here knows about quadtrees or MLS.
//
// Position x(θ) = Σ_I φ_I(θ) x_I, so the five local vectors
//   y = (a1, a2, a11, a12, a22) = Σ_I (φ_I,1, φ_I,2, φ_I,11, φ_I,12, φ_I,22) x_I      (15 numbers)
// are linear in the nodal positions. Energy, gradient and Hessian are formed with respect to y (15 and
// 15×15) and chained to the nodes with those constant coefficients: no derivative of φ is ever taken here.
#include <Eigen/Core>
#include <vector>

#include "core/common/types.h"
#include "core/shell/material.h"

namespace ps::shell {

// Rows: φ, φ_,1, φ_,2, φ_,11, φ_,12, φ_,22; one column per active node of the quadrature point.
using ShapeDerivs = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Local = Eigen::Matrix<double, 15, 1>;
using Local15 = Eigen::Matrix<double, 15, 15>;
using Strains = Eigen::Matrix<double, 6, 1>;   // (α11, α22, 2α12, β11, β22, 2β12)

enum class Kinematics {
  linear,     // strains linearized about the reference configuration (small displacements only)
  nonlinear,  // Green membrane strains and exact curvature change: rotation invariant
};

// y from nodal positions x_I (columns of x, 3×n) and the derivative table (6×n).
Local gather_local(const ShapeDerivs& d, const Eigen::Matrix3Xd& x);

// The surface at a point: covariant basis, unit normal, metric a_αβ, curvature b_αβ (Voigt: b11, b22, b12).
struct SurfaceFrame {
  Vec3 a1, a2, a3;
  Eigen::Matrix2d metric;
  Vec3 curvature;
  double jacobian = 0;  // |a1 × a2|: area element per unit parameter area
};
SurfaceFrame surface_frame(const Local& y);

// Everything about the reference configuration at one quadrature point that the energy needs.
struct ReferencePoint {
  Local y;                          // reference local vectors (ā1, ā2, ā11, ā12, ā22)
  SurfaceFrame frame;
  Eigen::Matrix2d metric_inverse;   // ā^{αβ}
  Eigen::Matrix3d D;                // Voigt H (material.h) on ā^{αβ}
  Eigen::Matrix<double, 6, 15> strain_jacobian;  // ∂s/∂y at the reference: the linear strains
};
// Throws ps::Error when the reference surface is degenerate at the point (a1 ∥ a2).
ReferencePoint make_reference(const Local& y_ref, double nu);

// Strains s = (α, β): α_αβ = ½(a_αβ − ā_αβ), β_αβ = b̄_αβ − b_αβ (docs/shell.md), shear slots doubled.
Strains strains(const ReferencePoint& ref, const Local& y, Kinematics kin);

// Energy per unit reference area at the point with its derivatives with respect to y.
struct LocalEnergy {
  double membrane = 0, bending = 0;
  Local gradient = Local::Zero();
  Local15 hessian = Local15::Zero();
  double total() const { return membrane + bending; }
};
// order 0: energy only; 1: and gradient; 2: and Hessian (the exact one, not Gauss–Newton).
LocalEnergy local_energy(const Material& m, const ReferencePoint& ref, const Local& y, Kinematics kin, int order);

// === Chain rule to the nodes (3 dofs per active node, node-major: x_0, y_0, z_0, x_1, ...).
Eigen::VectorXd nodal_gradient(const ShapeDerivs& d, const Local& g);
Eigen::MatrixXd nodal_hessian(const ShapeDerivs& d, const Local15& h);

// One quadrature point's contribution: energy (times the area weight w·J̄), gradient and Hessian in the
// nodal dofs. `weight` is the parameter-space quadrature weight; the reference area element is applied here.
struct PointContribution {
  double membrane = 0, bending = 0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};
PointContribution point_contribution(const Material& m, const ReferencePoint& ref, const ShapeDerivs& d,
                                     const Eigen::Matrix3Xd& x, double weight, Kinematics kin, int order);

}  // namespace ps::shell
