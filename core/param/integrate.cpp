#include "core/param/integrate.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include <Eigen/Dense>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::param {

using SpMat = Eigen::SparseMatrix<double>;

namespace {
// A matrix with exactly L's pattern (values aligned with L.valuePtr()), all zero.
SpMat pattern_of(const Laplacian& lap) {
  SpMat J = lap.L;
  J.makeCompressed();
  std::fill(J.valuePtr(), J.valuePtr() + J.nonZeros(), 0.0);
  return J;
}
SpMat aligned(const Laplacian& lap, const SpMat& J) {
  SpMat L = lap.L;
  L.makeCompressed();
  if (J.isCompressed() && J.nonZeros() == L.nonZeros() &&
      std::equal(J.innerIndexPtr(), J.innerIndexPtr() + J.nonZeros(), L.innerIndexPtr()))
    return J;
  SpMat A = pattern_of(lap);
  for (int c = 0; c < A.outerSize(); ++c)
    for (SpMat::InnerIterator it(A, c); it; ++it) it.valueRef() = J.coeff(it.row(), it.col());
  return A;
}
}  // namespace

EdgeJumps jumps_from_cut(const Laplacian& lap, const Cut& cut) {
  require(cut.side.size() == std::size_t(lap.L.rows()), "cut: labels " + std::to_string(cut.side.size()) +
                                                            " points, the cloud has " + std::to_string(lap.L.rows()));
  SpMat J = pattern_of(lap);
  for (int c = 0; c < J.outerSize(); ++c)
    for (SpMat::InnerIterator it(J, c); it; ++it) it.valueRef() = cut.jump(int(it.row()), int(it.col()));
  return J;
}

Eigen::VectorXd integrate_tree(const Laplacian& lap, const Points& x, const Points& omega, int root,
                               std::vector<int>* parent_out) {
  const SpMat& L = lap.L;
  const int n = int(L.rows());
  require(root >= 0 && root < n, "integrate: base point out of range");
  require(x.size() == std::size_t(n) && omega.size() == std::size_t(n), "integrate: sizes differ");
  std::vector<double> dist(std::size_t(n), std::numeric_limits<double>::infinity());
  std::vector<int> parent(std::size_t(n), -1);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(n);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[std::size_t(root)] = 0;
  q.push({0.0, root});
  std::vector<char> done(std::size_t(n), 0);
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (done[std::size_t(i)]) continue;
    done[std::size_t(i)] = 1;
    if (parent[std::size_t(i)] >= 0) {
      const int p = parent[std::size_t(i)];
      // Paper §3.3: θ(p_i) = θ(p_{i-1}) + ω(p_{i-1}) · (p_i - p_{i-1}).
      theta[i] = theta[p] + omega[std::size_t(p)].dot(x[std::size_t(i)] - x[std::size_t(p)]);
    }
    for (SpMat::InnerIterator it(L, i); it; ++it) {
      const int j = int(it.row());
      if (j == i || done[std::size_t(j)]) continue;
      const double nd = d + (x[std::size_t(j)] - x[std::size_t(i)]).norm();
      if (nd < dist[std::size_t(j)]) {
        dist[std::size_t(j)] = nd;
        parent[std::size_t(j)] = i;
        q.push({nd, j});
      }
    }
  }
  if (parent_out) *parent_out = parent;
  return theta;
}

std::vector<EdgeJumps> jumps_from_tree(const Laplacian& lap, const Points& x, const Points& omega,
                                       const Eigen::VectorXd& theta_tree, const std::vector<double>& periods) {
  const std::size_t m = periods.size();
  std::vector<EdgeJumps> J(m, pattern_of(lap));
  if (m == 0) return J;
  // Candidate combinations Σ c_k p_k with c_k ∈ {-1, 0, 1}.
  std::vector<std::vector<int>> combos;
  std::vector<double> value;
  std::size_t total = 1;
  for (std::size_t k = 0; k < m; ++k) total *= 3;
  for (std::size_t code = 0; code < total; ++code) {
    std::vector<int> c(m);
    std::size_t r = code;
    double v = 0;
    for (std::size_t k = 0; k < m; ++k) {
      c[k] = int(r % 3) - 1;
      r /= 3;
      v += c[k] * periods[k];
    }
    combos.push_back(c);
    value.push_back(v);
  }
  const SpMat L = [&] { SpMat A = lap.L; A.makeCompressed(); return A; }();
  for (int col = 0; col < L.outerSize(); ++col)
    for (Eigen::Index p = L.outerIndexPtr()[col]; p < L.outerIndexPtr()[col + 1]; ++p) {
      const int i = L.innerIndexPtr()[p], j = col;  // entry (i, j)
      if (i == j) continue;
      const double eta = 0.5 * (omega[std::size_t(i)] + omega[std::size_t(j)]).dot(x[std::size_t(j)] - x[std::size_t(i)]);
      const double delta = theta_tree[j] - theta_tree[i] - eta;
      std::size_t best = 0;
      for (std::size_t c = 1; c < combos.size(); ++c)
        if (std::abs(delta - value[c]) < std::abs(delta - value[best])) best = c;
      for (std::size_t k = 0; k < m; ++k) J[k].valuePtr()[p] = combos[best][k];
    }
  return J;
}

Integral integrate_least_squares(const HarmonicSolver& solver, const Points& x, const Points& omega,
                                 const std::vector<EdgeJumps>& jumps_in,
                                 const std::vector<std::optional<double>>& known_in) {
  log::ScopedTimer timer("least-squares integration");
  const Laplacian& lap = solver.laplacian();
  require(solver.fixed().empty(), "integrate: the solver must have no fixed points (one pin per component)");
  SpMat L = lap.L;
  L.makeCompressed();
  const int n = int(L.rows());
  require(x.size() == std::size_t(n) && omega.size() == std::size_t(n), "integrate: sizes differ");
  const std::size_t m = jumps_in.size();
  std::vector<std::optional<double>> known = known_in;
  known.resize(m);
  std::vector<SpMat> J;
  for (const auto& j : jumps_in) J.push_back(aligned(lap, j));
  const Eigen::Index nnz = L.nonZeros();
  const double* Lv = L.valuePtr();
  const int* inner = L.innerIndexPtr();
  const auto* outer = L.outerIndexPtr();

  // Right-hand sides: div of the midpoint increments, and one per cut (jump_rhs with period 1).
  std::vector<double> eta(std::size_t(nnz), 0.0);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, Eigen::Index(m + 1));
  for (int col = 0; col < n; ++col)
    for (auto p = outer[col]; p < outer[col + 1]; ++p) {
      const int i = inner[p];
      if (i == col) continue;
      eta[std::size_t(p)] = 0.5 * (omega[std::size_t(i)] + omega[std::size_t(col)]).dot(x[std::size_t(col)] - x[std::size_t(i)]);
      rhs(i, 0) += Lv[p] * eta[std::size_t(p)];
      for (std::size_t c = 0; c < m; ++c) rhs(i, Eigen::Index(c + 1)) += Lv[p] * J[c].valuePtr()[p];
    }
  const Eigen::MatrixXd sol = solver.solve_many(Eigen::MatrixXd(), rhs);
  Eigen::VectorXd theta = sol.col(0);
  for (std::size_t c = 0; c < m; ++c)
    if (known[c]) theta += *known[c] * sol.col(Eigen::Index(c + 1));
  // Unknown periods: the m_u × m_u normal equations of the same least-squares problem.
  std::vector<std::size_t> unk;
  for (std::size_t c = 0; c < m; ++c)
    if (!known[c]) unk.push_back(c);
  std::vector<double> periods(m, 0.0);
  for (std::size_t c = 0; c < m; ++c)
    if (known[c]) periods[c] = *known[c];
  auto known_shift = [&](Eigen::Index p) {
    double s = 0;
    for (std::size_t c = 0; c < m; ++c)
      if (known[c]) s += J[c].valuePtr()[p] * *known[c];
    return s;
  };
  if (!unk.empty()) {
    const std::size_t mu = unk.size();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(Eigen::Index(mu), Eigen::Index(mu));
    Eigen::VectorXd b = Eigen::VectorXd::Zero(Eigen::Index(mu));
    for (int col = 0; col < n; ++col)
      for (auto p = outer[col]; p < outer[col + 1]; ++p) {
        const int i = inner[p];
        if (i >= col) continue;  // each edge once
        const double w = -Lv[p];
        const double r0 = theta[col] - theta[i] - eta[std::size_t(p)] - known_shift(p);
        for (std::size_t a = 0; a < mu; ++a) {
          const double Ja = J[unk[a]].valuePtr()[p];
          if (Ja == 0) continue;
          b[Eigen::Index(a)] -= w * Ja * r0;
          for (std::size_t d = 0; d < mu; ++d) {
            const Eigen::Index cd = Eigen::Index(unk[d] + 1);
            A(Eigen::Index(a), Eigen::Index(d)) += w * Ja * (sol(col, cd) - sol(i, cd) - J[unk[d]].valuePtr()[p]);
          }
        }
      }
    const Eigen::VectorXd pu = A.fullPivLu().solve(b);
    require(pu.allFinite() && A.fullPivLu().rank() == Eigen::Index(mu),
            "integrate: the periods are not determined (a cut does not separate the surface); check the cuts");
    for (std::size_t a = 0; a < mu; ++a) {
      periods[unk[a]] = pu[Eigen::Index(a)];
      theta += pu[Eigen::Index(a)] * sol.col(Eigen::Index(unk[a] + 1));
    }
  }
  double sum = 0;
  std::size_t count = 0;
  for (int col = 0; col < n; ++col)
    for (auto p = outer[col]; p < outer[col + 1]; ++p) {
      const int i = inner[p];
      if (i >= col) continue;
      double r = theta[col] - theta[i] - eta[std::size_t(p)];
      for (std::size_t c = 0; c < m; ++c) r -= J[c].valuePtr()[p] * periods[c];
      sum += r * r;
      ++count;
    }
  Integral out;
  out.theta = theta;
  out.periods = periods;
  out.rms_residual = count ? std::sqrt(sum / double(count)) : 0;
  return out;
}

double dirichlet_energy(const Laplacian& lap, const Eigen::VectorXd& f, const EdgeJumps* jumps, double period) {
  SpMat L = lap.L;
  L.makeCompressed();
  SpMat J;
  if (jumps) J = aligned(lap, *jumps);
  double e = 0;
  for (int col = 0; col < L.outerSize(); ++col)
    for (auto p = L.outerIndexPtr()[col]; p < L.outerIndexPtr()[col + 1]; ++p) {
      const int i = L.innerIndexPtr()[p];
      if (i >= col) continue;
      double d = f[col] - f[i];
      if (jumps) d -= J.valuePtr()[p] * period;
      e += -L.valuePtr()[p] * d * d;
    }
  return e;
}

Integral integrate_harmonic(const HarmonicSolver& solver, const GradientOperator& grad, const Points& omega,
                            const std::vector<Cut>& cuts, const Eigen::VectorXd& weights,
                            const std::vector<double>& magnitudes) {
  log::ScopedTimer timer("harmonic conjugate");
  const Eigen::Index n = solver.laplacian().L.rows(), m = Eigen::Index(cuts.size());
  require(m > 0, "integrate: no cuts");
  Eigen::MatrixXd rhs(n, m);
  for (Eigen::Index c = 0; c < m; ++c) rhs.col(c) = solver.jump_rhs(cuts[std::size_t(c)]);
  const Eigen::MatrixXd g = solver.solve_many(Eigen::MatrixXd(), rhs);
  std::vector<Points> dg;
  for (Eigen::Index c = 0; c < m; ++c) dg.push_back(grad.gradient(g.col(c), &cuts[std::size_t(c)]));
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = weights.size() ? weights[i] : 1.0;
    for (Eigen::Index c = 0; c < m; ++c) {
      b[c] += w * dg[std::size_t(c)][std::size_t(i)].dot(omega[std::size_t(i)]);
      for (Eigen::Index d = 0; d < m; ++d) A(c, d) += w * dg[std::size_t(c)][std::size_t(i)].dot(dg[std::size_t(d)][std::size_t(i)]);
    }
  }
  Eigen::VectorXd p = A.ldlt().solve(b);
  require(p.allFinite(), "integrate: the periods are not determined (a cut does not separate its loop)");
  auto residual = [&](const Eigen::VectorXd& q) {
    double r = 0, wsum = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      Vec3 v = -omega[std::size_t(i)];
      for (Eigen::Index c = 0; c < m; ++c) v += q[c] * dg[std::size_t(c)][std::size_t(i)];
      const double w = weights.size() ? weights[i] : 1.0;
      r += w * v.squaredNorm();
      wsum += w;
    }
    return std::sqrt(r / wsum);
  };
  if (!magnitudes.empty()) {
    require(magnitudes.size() == cuts.size(), "integrate: one period magnitude per cut");
    // The signs: those of the fit, or those of the given values, whichever fits ω better. The fit's can be
    // wrong where ω is poor: on the bunny opened by holes of 5 spacings the fitted periods were 0.005 and
    // 0.14 against fluxes of -1.53 and 1.68, and their signs left an rms residual of 3.4 against 1.0 for
    // the fluxes' own.
    Eigen::VectorXd fitted(m), given(m);
    for (Eigen::Index c = 0; c < m; ++c) {
      fitted[c] = (p[c] >= 0 ? 1 : -1) * std::abs(magnitudes[std::size_t(c)]);
      given[c] = magnitudes[std::size_t(c)];
    }
    p = residual(given) < residual(fitted) ? given : fitted;
  }
  Integral out;
  out.theta = g * p;
  out.periods.assign(p.data(), p.data() + m);
  out.rms_residual = residual(p);
  return out;
}

double discrete_flux(const Laplacian& lap, const Eigen::VectorXd& f, const std::vector<int>& loop) {
  double s = 0;
  for (int i : loop)
    for (SpMat::InnerIterator it(lap.L, i); it; ++it) s += it.value() * f[it.row()];  // L symmetric: column i = row i
  return s;
}

double loop_integral(const std::vector<int>& loop, const Points& x, const Points& omega) {
  double s = 0;
  for (std::size_t a = 0; a < loop.size(); ++a) {
    const std::size_t i = std::size_t(loop[a]), j = std::size_t(loop[(a + 1) % loop.size()]);
    s += 0.5 * (omega[i] + omega[j]).dot(x[j] - x[i]);
  }
  return s;
}

}  // namespace ps::param
