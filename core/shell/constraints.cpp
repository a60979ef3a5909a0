#include "core/shell/constraints.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

std::array<bool, 3> parse_components(const std::string& components) {
  std::array<bool, 3> m{false, false, false};
  require(!components.empty(), "components must name at least one of x, y, z");
  for (char ch : components) {
    const int c = ch == 'x' ? 0 : ch == 'y' ? 1 : ch == 'z' ? 2 : -1;
    require(c >= 0, std::string("invalid component '") + ch + "' in \"" + components + "\", expected x, y or z");
    require(!m[std::size_t(c)], std::string("component '") + ch + "' repeated in \"" + components + "\"");
    m[std::size_t(c)] = true;
  }
  return m;
}

void Constraints::add(ConstraintRow row) {
  double n2 = 0;
  for (auto& e : row.entries) n2 += e.second * e.second;
  if (n2 <= 0) return;  // a point where the condition is vacuous (e.g. tangent derivative of nothing)
  const double s = 1 / std::sqrt(n2);
  for (auto& e : row.entries) e.second *= s;
  rows_.push_back(std::move(row));
}

namespace {

void require_points(const std::vector<ShapeValues>& at, const char* what) {
  require(!at.empty(), std::string(what) + ": the selection is empty");
}

// Row for (Σ_k coeff_k u_{nodes_k}) · dir.
ConstraintRow directional(const ShapeValues& s, const Eigen::VectorXd& coeff, const Vec3& dir) {
  ConstraintRow r;
  for (int k = 0; k < s.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (coeff[k] * dir[c] != 0) r.entries.emplace_back(3 * s.nodes[std::size_t(k)] + c, coeff[k] * dir[c]);
  return r;
}

Vec3 reference_normal(const ShapeValues& s, const std::vector<Vec3>& reference) {
  const Vec3 n = s.combine(s.N1, reference).cross(s.combine(s.N2, reference));
  require(n.norm() > 0, "degenerate reference surface at a constrained point");
  return n.normalized();
}

}  // namespace

void Constraints::fix(const std::vector<ShapeValues>& at, const std::string& components) {
  require_points(at, "fix");
  const auto mask = parse_components(components);
  for (const auto& s : at)
    for (int c = 0; c < 3; ++c)
      if (mask[std::size_t(c)]) add(directional(s, s.N, Vec3::Unit(c)));
}

void Constraints::clamp(const std::vector<ShapeValues>& at, const std::vector<Vec3>& reference,
                        const std::vector<Vec2>& across) {
  require_points(at, "clamp");
  require(across.size() == at.size(), "clamp: one edge direction per point expected");
  for (std::size_t i = 0; i < at.size(); ++i) {
    const ShapeValues& s = at[i];
    for (int c = 0; c < 3; ++c) add(directional(s, s.N, Vec3::Unit(c)));
    const Vec3 a3 = reference_normal(s, reference);
    const Vec2 n = across[i];
    if (n.norm() > 0) {
      const Vec2 d = n.normalized();
      add(directional(s, d[0] * s.N1 + d[1] * s.N2, a3));
    } else {
      add(directional(s, s.N1, a3));
      add(directional(s, s.N2, a3));
    }
  }
}

void Constraints::symmetry(const std::vector<ShapeValues>& at, const std::vector<Vec3>& reference, const Vec3& normal) {
  require_points(at, "symmetry");
  require(normal.norm() > 0 && std::isfinite(normal.norm()), "symmetry: the plane normal must be a nonzero vector");
  const Vec3 N = normal.normalized();
  for (const auto& s : at) {
    add(directional(s, s.N, N));
    // Surface direction along N: ā1 d1 + ā2 d2 = tangential part of N (least squares on the metric).
    const Vec3 a1 = s.combine(s.N1, reference), a2 = s.combine(s.N2, reference);
    const Vec3 a3 = a1.cross(a2).normalized();
    Eigen::Matrix2d A;
    A << a1.dot(a1), a1.dot(a2), a1.dot(a2), a2.dot(a2);
    const Eigen::Vector2d d = A.ldlt().solve(Eigen::Vector2d(a1.dot(N), a2.dot(N)));
    add(directional(s, d[0] * s.N1 + d[1] * s.N2, a3));
  }
}

Constraints::Reduced Constraints::reduce(int dofs, double tolerance) const {
  const double t0 = log::now();
  Reduced out;
  // Group rows that share dofs (union–find over dofs), then pick independent rows per group.
  std::vector<int> parent(static_cast<std::size_t>(dofs));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
    return a;
  };
  for (const auto& r : rows_) {
    for (const auto& e : r.entries) require(e.first >= 0 && e.first < dofs, "constraint refers to a missing dof");
    for (std::size_t k = 1; k < r.entries.size(); ++k) {
      const int a = find(r.entries[0].first), b = find(r.entries[k].first);
      if (a != b) parent[std::size_t(a)] = b;
    }
  }
  std::map<int, std::vector<int>> groups;
  for (std::size_t i = 0; i < rows_.size(); ++i) groups[find(rows_[i].entries[0].first)].push_back(int(i));

  std::vector<Eigen::Triplet<double>> trips;
  int kept = 0;
  for (const auto& [root, members] : groups) {
    std::map<int, int> local;  // dof → column in the dense block
    for (int i : members)
      for (const auto& e : rows_[std::size_t(i)].entries) local.emplace(e.first, 0);
    int k = 0;
    for (auto& kv : local) kv.second = k++;
    // Columns of Gᵀ are the rows; column pivoting orders them by remaining norm: the first `rank` pivots are
    // an independent subset.
    Eigen::MatrixXd Gt = Eigen::MatrixXd::Zero(Eigen::Index(local.size()), Eigen::Index(members.size()));
    for (std::size_t j = 0; j < members.size(); ++j)
      for (const auto& e : rows_[std::size_t(members[j])].entries) Gt(local[e.first], Eigen::Index(j)) += e.second;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Gt);
    qr.setThreshold(tolerance);
    const int rank = int(qr.rank());
    for (int j = 0; j < rank; ++j) {
      const int row = members[std::size_t(qr.colsPermutation().indices()[j])];
      for (const auto& e : rows_[std::size_t(row)].entries) trips.emplace_back(kept, e.first, e.second);
      ++kept;
    }
    out.dropped += int(members.size()) - rank;
  }
  out.G.resize(kept, dofs);
  out.G.setFromTriplets(trips.begin(), trips.end());
  out.seconds = log::now() - t0;
  log::detail("shell: constraints " + std::to_string(rows_.size()) + " rows, " + std::to_string(kept) +
              " independent (" + std::to_string(out.dropped) + " dependent dropped)");
  return out;
}

}  // namespace ps::shell
