#include "core/shell/quadrature.h"

#include <cmath>
#include <string>

#include "core/common/error.h"

namespace ps::shell {

namespace {
// P_n(x) by the three-term recurrence and P_n'(x) = n (x P_n − P_{n−1}) / (x² − 1) (|x| < 1).
struct Legendre {
  double p, dp;
};
Legendre legendre(int n, double x) {
  double p0 = 1, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return {p1, n * (x * p1 - p0) / (x * x - 1)};
}
}  // namespace

GaussRule gauss_legendre(int n) {
  require(n >= 1 && n <= 64, "shell: quadrature order must be in 1..64 (got " + std::to_string(n) + ")");
  GaussRule rule;
  rule.x.resize(std::size_t(n));
  rule.w.resize(std::size_t(n));
  // Roots of P_n by Newton's method from the Chebyshev-like guesses; weights 2 / ((1 − x²) P_n'(x)²).
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    for (int it = 0; it < 100; ++it) {
      const Legendre l = legendre(n, x);
      const double dx = l.p / l.dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double dp = legendre(n, x).dp;
    const double w = 2 / ((1 - x * x) * dp * dp);
    rule.x[std::size_t(i)] = -x;
    rule.x[std::size_t(n - 1 - i)] = x;
    rule.w[std::size_t(i)] = w;
    rule.w[std::size_t(n - 1 - i)] = w;
  }
  if (n % 2 == 1) rule.x[std::size_t(n / 2)] = 0;
  return rule;
}

std::vector<CellPoint> cell_quadrature(const Cell& cell, int cell_index, const GaussRule& rule) {
  std::vector<CellPoint> out;
  const std::size_t n = rule.x.size();
  out.reserve(n * n);
  const Vec2 half = 0.5 * cell.size;
  const Vec2 mid = cell.center();
  const double jac = half.x() * half.y();
  for (std::size_t b = 0; b < n; ++b)
    for (std::size_t a = 0; a < n; ++a) {
      CellPoint p;
      p.cell = cell_index;
      p.theta = mid + Vec2(half.x() * rule.x[a], half.y() * rule.x[b]);
      p.weight = rule.w[a] * rule.w[b] * jac;
      out.push_back(p);
    }
  return out;
}

std::vector<CellPoint> leaf_quadrature(const Quadtree& tree, int order) {
  const GaussRule rule = gauss_legendre(order);
  std::vector<CellPoint> out;
  for (int c : tree.leaves()) {
    const std::vector<CellPoint> q = cell_quadrature(tree.cell(c), c, rule);
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

}  // namespace ps::shell
