#pragma once
// Essential boundary conditions on a meshless shell (paper §4.1: "positional constraints ... as Lagrange
// multipliers [38]"; docs/shell.md). MLS is not interpolating (φ_J(x_I) ≠ δ_IJ), so conditions are imposed
// on the *interpolated* field at material points: each condition is one linear row g·u = 0 over the nodal
// dofs of the nodes active there.
//
// - fix:      u(θ_p)·e_c = 0 for the listed components.
// - clamp:    u(θ_p) = 0 and ∂u/∂n · ā3 = 0 with n the parameter direction across the edge (no rotation
//             about the edge). The slope along the edge is not constrained: u = 0 along the edge already
//             implies it, and collocating it too doubles the conditions on w and locks (docs/shell.md).
// - symmetry: u(θ_p)·N = 0 and ∂u/∂s · ā3 = 0 with s the surface direction along N (docs/shell.md: a
//             rotation-free code needs both).
//
// Many points per node spacing make the rows (nearly) dependent, which would make the KKT matrix singular.
// `reduce()` keeps a maximal independent subset of the rows (pivoted QR per connected group of dofs) and
// reports how many were dropped.
#include <Eigen/Sparse>
#include <array>
#include <string>
#include <vector>

#include "core/shell/mls_basis.h"

namespace ps::shell {

struct ConstraintRow {
  std::vector<std::pair<int, double>> entries;  // (dof, coefficient), dof = 3·node + component
};

class Constraints {
 public:
  // `at` are the shape values at the constrained points; `reference` the nodal reference positions X̄_I.
  void fix(const std::vector<ShapeValues>& at, const std::string& components);
  // `across[i]`: the parameter direction crossing the edge at point i (the rotation about the edge is
  // fixed: ∂u/∂n · ā3 = 0); a zero vector fixes both slopes (a corner, or an isolated point).
  void clamp(const std::vector<ShapeValues>& at, const std::vector<Vec3>& reference, const std::vector<Vec2>& across);
  void symmetry(const std::vector<ShapeValues>& at, const std::vector<Vec3>& reference, const Vec3& normal);

  int raw_rows() const { return int(rows_.size()); }
  bool empty() const { return rows_.empty(); }
  // Independent rows, each scaled to unit norm, as a sparse matrix (rows × dofs).
  struct Reduced {
    Eigen::SparseMatrix<double> G;
    int dropped = 0;   // dependent rows removed
    double seconds = 0;
  };
  Reduced reduce(int dofs, double tolerance = 1e-8) const;

 private:
  void add(ConstraintRow row);
  std::vector<ConstraintRow> rows_;
};

// Validates a component string: non-empty, only x, y, z, no repeats; returns a mask.
std::array<bool, 3> parse_components(const std::string& components);

}  // namespace ps::shell
