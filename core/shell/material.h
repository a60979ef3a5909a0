#pragma once
// Isotropic linear-elastic shell material and its constitutive tensor in curvilinear coordinates
// (docs/shell.md; Cirak, Ortiz & Schröder 2000, eq. 14):
//   H^{αβγδ} = ν ā^{αβ} ā^{γδ} + ½(1 − ν)(ā^{αγ} ā^{βδ} + ā^{αδ} ā^{βγ}),
// written here as a 3×3 matrix acting on Voigt strain vectors (e11, e22, 2 e12) so that
//   H : e : e = eᵀ D e.
#include <Eigen/Core>

#include "core/common/error.h"

namespace ps::shell {

struct Material {
  double E = 1e7;          // Young's modulus
  double nu = 0.3;         // Poisson's ratio
  double thickness = 0.002;
  double density = 1000;   // mass per volume; the mass per reference area is density · thickness

  // Membrane stiffness Eh/(1 − ν²) and bending stiffness D = Eh³/(12(1 − ν²)).
  double membrane_stiffness() const { return E * thickness / (1 - nu * nu); }
  double bending_stiffness() const { return E * thickness * thickness * thickness / (12 * (1 - nu * nu)); }

  void check() const {
    require(E > 0, "Young's modulus E must be positive (got " + std::to_string(E) + ")");
    require(nu > -1 && nu < 0.5, "Poisson's ratio nu must lie in (-1, 0.5) (got " + std::to_string(nu) + ")");
    require(thickness > 0, "thickness must be positive (got " + std::to_string(thickness) + ")");
    require(density > 0, "density must be positive (got " + std::to_string(density) + ")");
  }
};

// D in eᵀ D e = H^{αβγδ} e_αβ e_γδ for a contravariant metric g = ā^{αβ}; Voigt e = (e11, e22, 2 e12).
inline Eigen::Matrix3d voigt_constitutive(const Eigen::Matrix2d& g, double nu) {
  auto H = [&](int a, int b, int c, int d) {
    return nu * g(a, b) * g(c, d) + 0.5 * (1 - nu) * (g(a, c) * g(b, d) + g(a, d) * g(b, c));
  };
  // Voigt slot k holds the index pairs (α, β) with the weight that turns e_k into e_αβ.
  const int pa[3] = {0, 1, 0}, pb[3] = {0, 1, 1};
  Eigen::Matrix3d D;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      // e_12 = e_21 = e3/2 and both orderings appear in the double sum: the factors 2·½ cancel,
      // so each shear slot carries the H value of one ordering.
      D(k, l) = H(pa[k], pb[k], pa[l], pb[l]);
    }
  return D;
}

}  // namespace ps::shell
