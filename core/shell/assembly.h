#pragma once
// Global assembly of the Kirchhoff–Love energy, internal forces and stiffness over the quadrature points
// of a discretization (paper §4 eq. 6), and of the consistent mass matrix M_IJ = ∫ ρh φ_I φ_J dA (eq. 5).
//
// Dofs are nodal displacements u, node-major (3I + c); positions x_I = X̄_I + u_I. The sparsity pattern
// (3×3 blocks for every pair of nodes sharing a quadrature point) and the scatter map from each point's
// dense block to the compressed storage are computed once; every later assembly only adds values.
#include <Eigen/Sparse>
#include <vector>

#include "core/shell/discretization.h"
#include "core/shell/kirchhoff_love.h"

namespace ps::shell {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major, int indices

// The 6×n derivative table the kernel takes, from the discretization's shape values.
ShapeDerivs shape_table(const ShapeValues& s);

// What the mechanics needs from a discretization: quadrature points and reference nodal positions.
struct MechanicsModel {
  int nodes = 0;
  std::vector<QuadraturePoint> quadrature;
  std::vector<Vec3> reference;
};
MechanicsModel mechanics_model(const Discretization& d);

struct AssemblyResult {
  double membrane = 0, bending = 0;   // strain energy parts
  Eigen::VectorXd gradient;           // internal force f_int = ∂E/∂u (order ≥ 1)
  SparseMatrix stiffness;             // K = ∂²E/∂u² (order 2)
  double seconds = 0;
};

class Assembler {
 public:
  Assembler(MechanicsModel model, const Material& material, Kinematics kinematics);

  int dofs() const { return 3 * model_.nodes; }
  const MechanicsModel& model() const { return model_; }
  const Material& material() const { return material_; }
  Kinematics kinematics() const { return kinematics_; }
  const std::vector<ReferencePoint>& reference_points() const { return reference_; }

  // order 0: energies; 1: + internal force; 2: + stiffness (pattern reused, values overwritten).
  AssemblyResult assemble(const Eigen::VectorXd& u, int order) const;
  // The same into an existing result (keeps the stiffness storage: no allocation after the first call).
  void assemble_into(const Eigen::VectorXd& u, int order, AssemblyResult& out) const;

  // Consistent mass ∫ρh φ_I φ_J dA (3 dofs per node, identity blocks), or row-sum-scaled diagonal
  // (HRZ lumping: diagonal ∫ρh φ_I² dA scaled to preserve the total mass; always positive for MLS).
  SparseMatrix mass(bool lumped) const;
  double total_mass() const;

  // An empty 3N×3N matrix with the stiffness pattern (for combinations like K + cM).
  const SparseMatrix& pattern() const { return pattern_; }

  // Measured cost of the last order-2 assembly per quadrature point (seconds) and mean active nodes.
  double seconds_per_point() const { return seconds_per_point_; }
  double mean_active_nodes() const;

 private:
  MechanicsModel model_;
  Material material_;
  Kinematics kinematics_;
  std::vector<ReferencePoint> reference_;
  std::vector<ShapeDerivs> tables_;
  SparseMatrix pattern_;
  // Per quadrature point, per (a, b) pair of local nodes: the offset of block (nodes[a], nodes[b]) inside
  // column 3·nodes[b] + c, i.e. value index = outer[3 nodes[b] + c] + scatter + r.
  std::vector<std::vector<int>> scatter_;
  mutable double seconds_per_point_ = 0;
};

}  // namespace ps::shell
