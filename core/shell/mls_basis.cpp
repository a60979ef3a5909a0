#include "core/shell/mls_basis.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/common/error.h"

namespace ps::shell {

int basis_size(Basis basis) {
  switch (basis) {
    case Basis::linear: return 3;
    case Basis::quadratic: return 6;
    case Basis::cubic: return 10;
  }
  return 6;
}

int basis_order(Basis basis) { return int(basis); }

double default_eta(Basis basis) {
  // Measured in tests/shell/test_mls_basis.cpp (Covering.*) on uniform and graded 2:1 trees: the
  // smallest η at which every point keeps rcond(A) ≥ 1e-4 is 3 (linear, the paper's value), 4
  // (quadratic) and 5 (cubic): along each axis a point must see order + 1 nodes with weight clearly
  // above zero, and with nodes at cell centres that needs a support side of order + 2 cells.
  // Half a cell more keeps the weakest node off the support edge (docs/shell.md).
  switch (basis) {
    case Basis::linear: return 3.0;
    case Basis::quadratic: return 4.5;
    case Basis::cubic: return 5.5;
  }
  return 4.5;
}

int default_quadrature(Basis basis) { return basis == Basis::cubic ? 4 : 3; }

Basis parse_basis(const std::string& name) {
  if (name == "linear") return Basis::linear;
  if (name == "quadratic") return Basis::quadratic;
  if (name == "cubic") return Basis::cubic;
  throw Error("invalid basis '" + name + "', expected one of: linear, quadratic, cubic");
}

Weight parse_weight(const std::string& name) {
  if (name == "quartic_spline" || name == "quartic") return Weight::quartic_spline;
  if (name == "cubic_spline" || name == "cubic") return Weight::cubic_spline;
  throw Error("invalid weight '" + name + "', expected one of: quartic_spline, cubic_spline");
}

std::string to_string(Basis basis) {
  switch (basis) {
    case Basis::linear: return "linear";
    case Basis::quadratic: return "quadratic";
    case Basis::cubic: return "cubic";
  }
  return "?";
}

std::string to_string(Weight weight) {
  return weight == Weight::quartic_spline ? "quartic_spline" : "cubic_spline";
}

WeightValue spline_weight(Weight weight, double r) {
  WeightValue v;
  if (r >= 1) return v;
  if (weight == Weight::quartic_spline) {
    // 1 − 6r² + 8r³ − 3r⁴: value, slope and curvature vanish at r = 1 (C²).
    const double r2 = r * r;
    v.w = 1 - 6 * r2 + 8 * r2 * r - 3 * r2 * r2;
    v.dw = -12 * r + 24 * r2 - 12 * r2 * r;
    v.ddw = -12 + 48 * r - 36 * r2;
  } else if (r <= 0.5) {
    v.w = 2.0 / 3.0 - 4 * r * r + 4 * r * r * r;
    v.dw = -8 * r + 12 * r * r;
    v.ddw = -8 + 24 * r;
  } else {
    v.w = 4.0 / 3.0 - 4 * r + 4 * r * r - (4.0 / 3.0) * r * r * r;
    v.dw = -4 + 8 * r - 4 * r * r;
    v.ddw = 8 - 8 * r;
  }
  return v;
}

namespace {


// Monomials of the scaled, shifted coordinates (ξ, η), in the order 1, ξ, η, ξ², ξη, η², ξ³, ξ²η, ξη², η³.
inline void monomials(int m, double x, double y, double* p) {
  p[0] = 1;
  p[1] = x;
  p[2] = y;
  if (m > 3) {
    p[3] = x * x;
    p[4] = x * y;
    p[5] = y * y;
  }
  if (m > 6) {
    p[6] = x * x * x;
    p[7] = x * x * y;
    p[8] = x * y * y;
    p[9] = y * y * y;
  }
}

template <int M>
struct Scratch {
  Eigen::Matrix<double, M, Eigen::Dynamic> P;   // basis at the nodes, one column per active node
  Eigen::VectorXd w, w1, w2, w11, w12, w22;
  std::vector<int> index;
};

// The kernel for a basis of M monomials: fixed-size moment matrix and factorization (M = 3, 6, 10).
template <int M>
MlsStatus mls_shape_fixed(const MlsOptions& options, const Vec2& theta, const std::vector<SupportNode>& candidates,
                          ShapeValues& out, int derivatives) {
  using MatM = Eigen::Matrix<double, M, M>;
  using VecM = Eigen::Matrix<double, M, 1>;
  constexpr int m = M;
  thread_local Scratch<M> s;
  const int nc = int(candidates.size());
  s.index.clear();
  s.w.resize(nc);
  s.w1.resize(nc);
  s.w2.resize(nc);
  s.w11.resize(nc);
  s.w12.resize(nc);
  s.w22.resize(nc);

  // Tensor-product weights and their θ-derivatives (chain rule through the node's frame).
  double scale = 0;
  int n = 0;
  for (int k = 0; k < nc; ++k) {
    const SupportNode& c = candidates[std::size_t(k)];
    Vec2 d = theta - c.theta;
    if (c.mapped) d = c.to_node * d;
    const double r1 = std::abs(d.x()) / c.half_width.x();
    const double r2 = std::abs(d.y()) / c.half_width.y();
    if (r1 >= 1 || r2 >= 1) continue;
    const WeightValue a = spline_weight(options.weight, r1);
    const WeightValue b = spline_weight(options.weight, r2);
    if (a.w * b.w <= 0) continue;
    const double s1 = (d.x() < 0 ? -1.0 : 1.0) / c.half_width.x();
    const double s2 = (d.y() < 0 ? -1.0 : 1.0) / c.half_width.y();
    if (c.occluded) {
      // r_i = |d_i|/h_i + t(θ): ∇r_i = Qᵀ(s_i e_i) + ∇t, ∇∇r_i = ∇∇t (|d_i| is linear off the axes).
      const double t = c.occlusion;
      if (r1 + t >= 1 || r2 + t >= 1) continue;
      const WeightValue ao = spline_weight(options.weight, r1 + t);
      const WeightValue bo = spline_weight(options.weight, r2 + t);
      if (ao.w * bo.w <= 0) continue;
      const Vec2 q1 = c.to_node.transpose() * Vec2(s1, 0) + c.occlusion_grad;
      const Vec2 q2 = c.to_node.transpose() * Vec2(0, s2) + c.occlusion_grad;
      const Vec2 g = ao.dw * bo.w * q1 + ao.w * bo.dw * q2;
      const Eigen::Matrix2d H = ao.ddw * bo.w * q1 * q1.transpose() + ao.dw * bo.dw * (q1 * q2.transpose() + q2 * q1.transpose()) +
                                ao.w * bo.ddw * q2 * q2.transpose() + (ao.dw * bo.w + ao.w * bo.dw) * c.occlusion_hess;
      s.w[n] = ao.w * bo.w;
      s.w1[n] = g.x();
      s.w2[n] = g.y();
      s.w11[n] = H(0, 0);
      s.w12[n] = 0.5 * (H(0, 1) + H(1, 0));
      s.w22[n] = H(1, 1);
      s.index.push_back(k);
      scale += std::max(c.half_width.x(), c.half_width.y());
      ++n;
      continue;
    }
    double g1 = a.dw * s1 * b.w, g2 = a.w * b.dw * s2;
    double h11 = a.ddw * s1 * s1 * b.w, h22 = a.w * b.ddw * s2 * s2, h12 = a.dw * s1 * b.dw * s2;
    if (c.mapped) {
      // g_θ = Qᵀ g_d, H_θ = Qᵀ H_d Q with Q = to_node.
      const Eigen::Matrix2d& Q = c.to_node;
      const Vec2 g = Q.transpose() * Vec2(g1, g2);
      Eigen::Matrix2d H;
      H << h11, h12, h12, h22;
      const Eigen::Matrix2d Ht = Q.transpose() * H * Q;
      g1 = g.x();
      g2 = g.y();
      h11 = Ht(0, 0);
      h12 = Ht(0, 1);
      h22 = Ht(1, 1);
    }
    s.w[n] = a.w * b.w;
    s.w1[n] = g1;
    s.w2[n] = g2;
    s.w11[n] = h11;
    s.w12[n] = h12;
    s.w22[n] = h22;
    s.index.push_back(k);
    scale += std::max(c.half_width.x(), c.half_width.y());
    ++n;
  }
  MlsStatus status;
  status.active = n;
  if (n < m) {
    status.ok = false;
    status.rcond = 0;
    return status;
  }
  scale /= n;
  const double inv = 1.0 / scale;

  // Basis shifted to θ and scaled by the mean support half width (conditioning, docs/shell.md).
  s.P.resize(m, n);
  for (int k = 0; k < n; ++k) {
    const Vec2 d = (candidates[std::size_t(s.index[std::size_t(k)])].theta - theta) * inv;
    monomials(m, d.x(), d.y(), s.P.col(k).data());
  }
  const auto w = s.w.head(n);
  const MatM A = s.P * w.asDiagonal() * s.P.transpose();
  Eigen::LLT<MatM> llt(A);
  status.rcond = llt.info() == Eigen::Success ? llt.rcond() : 0.0;
  if (!(status.rcond >= options.min_rcond)) {
    status.ok = false;
    return status;
  }

  // p and its derivatives at θ itself (ξ = η = 0) for the scaled basis.
  VecM p = VecM::Zero();
  p[0] = 1;
  VecM gamma = llt.solve(p);
  Eigen::VectorXd c = s.P.transpose() * gamma;   // pᵀA⁻¹p_I

  out.nodes.resize(std::size_t(n));
  for (int k = 0; k < n; ++k) out.nodes[std::size_t(k)] = candidates[std::size_t(s.index[std::size_t(k)])].node;
  out.N = c.cwiseProduct(w);
  if (derivatives < 1) {
    out.N1.resize(0);
    out.N2.resize(0);
    out.N11.resize(0);
    out.N12.resize(0);
    out.N22.resize(0);
    return status;
  }
  const auto w1 = s.w1.head(n), w2 = s.w2.head(n);
  VecM p1 = VecM::Zero(), p2 = VecM::Zero();
  p1[1] = inv;
  p2[2] = inv;
  // A γ,i = p,i − A,i γ with A,i γ = P (w,i ∘ c).
  VecM g1 = llt.solve(p1 - s.P * w1.cwiseProduct(c));
  VecM g2 = llt.solve(p2 - s.P * w2.cwiseProduct(c));
  Eigen::VectorXd c1 = s.P.transpose() * g1, c2 = s.P.transpose() * g2;
  out.N1 = c1.cwiseProduct(w) + c.cwiseProduct(w1);
  out.N2 = c2.cwiseProduct(w) + c.cwiseProduct(w2);
  if (derivatives < 2) {
    out.N11.resize(0);
    out.N12.resize(0);
    out.N22.resize(0);
    return status;
  }
  const auto w11 = s.w11.head(n), w12 = s.w12.head(n), w22 = s.w22.head(n);
  VecM p11 = VecM::Zero(), p12 = VecM::Zero(), p22 = VecM::Zero();
  if (m > 3) {
    p11[3] = 2 * inv * inv;
    p12[4] = inv * inv;
    p22[5] = 2 * inv * inv;
  }
  // A γ,ij = p,ij − A,i γ,j − A,j γ,i − A,ij γ.
  VecM g11 = llt.solve(p11 - s.P * (2 * w1.cwiseProduct(c1) + w11.cwiseProduct(c)));
  VecM g22 = llt.solve(p22 - s.P * (2 * w2.cwiseProduct(c2) + w22.cwiseProduct(c)));
  VecM g12 = llt.solve(p12 - s.P * (w1.cwiseProduct(c2) + w2.cwiseProduct(c1) + w12.cwiseProduct(c)));
  const Eigen::VectorXd c11 = s.P.transpose() * g11, c12 = s.P.transpose() * g12, c22 = s.P.transpose() * g22;
  out.N11 = c11.cwiseProduct(w) + 2 * c1.cwiseProduct(w1) + c.cwiseProduct(w11);
  out.N22 = c22.cwiseProduct(w) + 2 * c2.cwiseProduct(w2) + c.cwiseProduct(w22);
  out.N12 = c12.cwiseProduct(w) + c1.cwiseProduct(w2) + c2.cwiseProduct(w1) + c.cwiseProduct(w12);
  return status;
}

}  // namespace

MlsStatus mls_shape(const MlsOptions& options, const Vec2& theta, const std::vector<SupportNode>& candidates,
                    ShapeValues& out, int derivatives) {
  switch (options.basis) {
    case Basis::linear: return mls_shape_fixed<3>(options, theta, candidates, out, derivatives);
    case Basis::cubic: return mls_shape_fixed<10>(options, theta, candidates, out, derivatives);
    default: return mls_shape_fixed<6>(options, theta, candidates, out, derivatives);
  }
}

}  // namespace ps::shell
