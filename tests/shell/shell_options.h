#pragma once
// The shell options the mechanics tests share: a material (E, ν, h), the node target and the MLS basis with
// its quadrature order. Each test states only what its benchmark fixes; the rest are ShellOptions defaults.
#include "core/shell/shell.h"

namespace ps::shell::testing {

// The default discretization (basis, quadrature, η) with this material and node count.
inline ShellOptions kl_options(double E, double nu, double thickness, int nodes, bool nonlinear = false) {
  ShellOptions o;
  o.material.E = E;
  o.material.nu = nu;
  o.material.thickness = thickness;
  o.nonlinear = nonlinear;
  o.discretization.target_nodes = nodes;
  return o;
}

inline ShellOptions kl_options(double E, double nu, double thickness, int nodes, Basis basis, int quadrature,
                               bool nonlinear = false) {
  ShellOptions o = kl_options(E, nu, thickness, nodes, nonlinear);
  o.discretization.basis = basis;
  o.discretization.quadrature_order = quadrature;
  return o;
}

}  // namespace ps::shell::testing
