#include "core/shell/assembly.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

ShapeDerivs shape_table(const ShapeValues& s) {
  const int n = s.size();
  ShapeDerivs d(6, n);
  d.row(0) = s.N.transpose();
  d.row(1) = s.N1.transpose();
  d.row(2) = s.N2.transpose();
  d.row(3) = s.N11.transpose();
  d.row(4) = s.N12.transpose();
  d.row(5) = s.N22.transpose();
  return d;
}

MechanicsModel mechanics_model(const Discretization& d) {
  MechanicsModel m;
  m.nodes = d.node_count();
  m.quadrature = d.quadrature;
  m.reference = d.reference;
  return m;
}

namespace {

Eigen::Matrix3Xd local_positions(const MechanicsModel& m, const std::vector<int>& nodes, const Eigen::VectorXd& u) {
  Eigen::Matrix3Xd x(3, nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int I = nodes[k];
    x.col(Eigen::Index(k)) = m.reference[std::size_t(I)] + u.segment<3>(3 * I);
  }
  return x;
}

}  // namespace

Assembler::Assembler(MechanicsModel model, const Material& material, Kinematics kinematics)
    : model_(std::move(model)), material_(material), kinematics_(kinematics) {
  material_.check();
  log::ScopedTimer timer("shell: assembly setup");
  require(model_.nodes > 0, "shell: the discretization has no nodes");
  require(int(model_.reference.size()) == model_.nodes, "shell: reference positions do not match the node count");
  require(!model_.quadrature.empty(), "shell: the discretization has no quadrature points");
  const std::size_t nq = model_.quadrature.size();
  reference_.resize(nq);
  tables_.resize(nq);
  std::vector<std::vector<int>> columns(std::size_t(model_.nodes));  // node-level pattern, per column J
  for (std::size_t q = 0; q < nq; ++q) {
    const QuadraturePoint& qp = model_.quadrature[q];
    for (int I : qp.shape.nodes)
      require(I >= 0 && I < model_.nodes, "shell: quadrature point refers to a node that does not exist");
    tables_[q] = shape_table(qp.shape);
    Eigen::Matrix3Xd X = local_positions(model_, qp.shape.nodes, Eigen::VectorXd::Zero(dofs()));
    try {
      reference_[q] = make_reference(gather_local(tables_[q], X), material_.nu);
    } catch (const Error& e) {
      throw Error(std::string(e.what()) + " (quadrature point " + std::to_string(q) + ", patch " +
                  std::to_string(qp.patch) + ", theta " + std::to_string(qp.theta.x()) + ", " +
                  std::to_string(qp.theta.y()) + ")");
    }
    for (int J : qp.shape.nodes)
      for (int I : qp.shape.nodes) columns[std::size_t(J)].push_back(I);
  }
  for (auto& c : columns) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  // Expand to 3×3 blocks; each column 3J + c lists rows 3I + r for I in columns[J], sorted.
  const int n = dofs();
  pattern_.resize(n, n);
  std::vector<int> outer(std::size_t(n) + 1, 0);
  for (int J = 0; J < model_.nodes; ++J)
    for (int c = 0; c < 3; ++c) outer[std::size_t(3 * J + c + 1)] = 3 * int(columns[std::size_t(J)].size());
  for (int k = 0; k < n; ++k) outer[std::size_t(k + 1)] += outer[std::size_t(k)];
  pattern_.resizeNonZeros(outer.back());
  std::copy(outer.begin(), outer.end(), pattern_.outerIndexPtr());
  for (int J = 0; J < model_.nodes; ++J)
    for (int c = 0; c < 3; ++c) {
      int* inner = pattern_.innerIndexPtr() + outer[std::size_t(3 * J + c)];
      for (int I : columns[std::size_t(J)])
        for (int r = 0; r < 3; ++r) *inner++ = 3 * I + r;
    }
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + pattern_.nonZeros(), 0.0);
  scatter_.resize(nq);
  for (std::size_t q = 0; q < nq; ++q) {
    const auto& nodes = model_.quadrature[q].shape.nodes;
    const std::size_t m = nodes.size();
    scatter_[q].resize(m * m);
    for (std::size_t b = 0; b < m; ++b) {
      const auto& col = columns[std::size_t(nodes[b])];
      for (std::size_t a = 0; a < m; ++a) {
        const auto it = std::lower_bound(col.begin(), col.end(), nodes[a]);
        scatter_[q][b * m + a] = 3 * int(it - col.begin());
      }
    }
  }
  timer.set_extra(std::to_string(model_.nodes) + " nodes, " + std::to_string(nq) + " quadrature points, " +
                  std::to_string(pattern_.nonZeros()) + " stiffness entries");
}

double Assembler::mean_active_nodes() const {
  double s = 0;
  for (const auto& qp : model_.quadrature) s += qp.shape.size();
  return s / double(model_.quadrature.size());
}

AssemblyResult Assembler::assemble(const Eigen::VectorXd& u, int order) const {
  AssemblyResult r;
  assemble_into(u, order, r);
  return r;
}

void Assembler::assemble_into(const Eigen::VectorXd& u, int order, AssemblyResult& out) const {
  require(u.size() == dofs(), "shell: displacement vector has the wrong size");
  const double t0 = log::now();
  out.membrane = out.bending = 0;
  if (order >= 1) out.gradient.setZero(dofs());
  if (order >= 2) {
    if (out.stiffness.nonZeros() != pattern_.nonZeros() || out.stiffness.rows() != dofs()) out.stiffness = pattern_;
    std::fill(out.stiffness.valuePtr(), out.stiffness.valuePtr() + out.stiffness.nonZeros(), 0.0);
  }
  const int* outer = pattern_.outerIndexPtr();
  double* values = order >= 2 ? out.stiffness.valuePtr() : nullptr;
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q) {
    const QuadraturePoint& qp = model_.quadrature[q];
    const auto& nodes = qp.shape.nodes;
    const PointContribution c = point_contribution(material_, reference_[q], tables_[q],
                                                   local_positions(model_, nodes, u), qp.weight, kinematics_, order);
    out.membrane += c.membrane;
    out.bending += c.bending;
    if (!std::isfinite(c.membrane + c.bending))
      throw Error("shell: the strain energy is not finite at quadrature point " + std::to_string(q) +
                  " (the deformation has diverged)");
    if (order < 1) continue;
    const std::size_t m = nodes.size();
    for (std::size_t a = 0; a < m; ++a) out.gradient.segment<3>(3 * nodes[a]) += c.gradient.segment<3>(3 * Eigen::Index(a));
    if (order < 2) continue;
    const int* sc = scatter_[q].data();
    for (std::size_t b = 0; b < m; ++b)
      for (int cc = 0; cc < 3; ++cc) {
        double* col = values + outer[3 * nodes[b] + cc];
        const double* src = c.hessian.data() + (3 * b + cc) * c.hessian.rows();
        for (std::size_t a = 0; a < m; ++a) {
          double* dst = col + sc[b * m + a];
          dst[0] += src[3 * a];
          dst[1] += src[3 * a + 1];
          dst[2] += src[3 * a + 2];
        }
      }
  }
  out.seconds = log::now() - t0;
  if (order >= 2) seconds_per_point_ = out.seconds / double(model_.quadrature.size());
}

SparseMatrix Assembler::mass(bool lumped) const {
  const double rho_h = material_.density * material_.thickness;
  SparseMatrix M = pattern_;
  std::fill(M.valuePtr(), M.valuePtr() + M.nonZeros(), 0.0);
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(model_.nodes);
  double total = 0;
  const int* outer = M.outerIndexPtr();
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q) {
    const QuadraturePoint& qp = model_.quadrature[q];
    const auto& nodes = qp.shape.nodes;
    const double w = rho_h * qp.weight * reference_[q].frame.jacobian;
    const std::size_t m = nodes.size();
    total += w;
    for (std::size_t b = 0; b < m; ++b) {
      const double pb = qp.shape.N[Eigen::Index(b)];
      diag[nodes[b]] += w * pb * pb;
      if (lumped) continue;
      for (int c = 0; c < 3; ++c) {
        double* col = M.valuePtr() + outer[3 * nodes[b] + c];
        for (std::size_t a = 0; a < m; ++a) col[scatter_[q][b * m + a] + c] += w * qp.shape.N[Eigen::Index(a)] * pb;
      }
    }
  }
  if (!lumped) return M;  // same pattern as the stiffness: K + cM combine value by value
  const double scale = total / diag.sum();
  require(diag.minCoeff() > 0, "shell: a node has no mass (its shape function vanishes at every quadrature point)");
  SparseMatrix L(dofs(), dofs());
  std::vector<Eigen::Triplet<double>> t;
  for (int I = 0; I < model_.nodes; ++I)
    for (int c = 0; c < 3; ++c) t.emplace_back(3 * I + c, 3 * I + c, scale * diag[I]);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

double Assembler::total_mass() const {
  double total = 0;
  for (std::size_t q = 0; q < model_.quadrature.size(); ++q)
    total += model_.quadrature[q].weight * reference_[q].frame.jacobian;
  return total * material_.density * material_.thickness;
}

}  // namespace ps::shell
