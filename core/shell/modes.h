#pragma once
// Natural frequencies: K x = ω² M x on the constrained space G x = 0 (docs/shell.md "Dynamics").
// Spectra's shift-invert generalized solver; the shifted inverse (K − σM)⁻¹ is applied through the same
// KKT factorization as the static solve, which restricts the operator to the constrained space (the
// directions the constraints remove map to ν = 0 and are never among the wanted ones).
#include <Eigen/Core>
#include <vector>

#include "core/shell/assembly.h"
#include "core/shell/constrained_solver.h"

namespace ps::shell {

struct ModesResult {
  std::vector<double> omega;          // angular frequencies ω (rad per time unit), ascending
  std::vector<double> frequency;      // ω / 2π
  Eigen::MatrixXd shapes;             // M-normalized mode shapes, one column per mode
  double seconds = 0;
};

ModesResult natural_modes(const Assembler& assembler, const Eigen::SparseMatrix<double>& G, ConstraintMethod method,
                          double penalty, int count, bool lumped_mass, double shift = 0);

}  // namespace ps::shell
