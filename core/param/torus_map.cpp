#include "core/param/torus_map.h"

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/integrate.h"

namespace ps::param {

std::pair<std::complex<double>, std::complex<double>> reduce_lattice(std::complex<double> a, std::complex<double> b) {
  if (std::abs(b) < std::abs(a)) std::swap(a, b);
  for (int it = 0; it < 64; ++it) {
    const double m = std::round((b * std::conj(a)).real() / std::norm(a));
    b -= m * a;
    if (std::abs(b) >= std::abs(a)) break;
    std::swap(a, b);
  }
  return {a, b};
}

TorusChart torus_to_parallelogram(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                                  const Cut& cut_a, const Cut& cut_b, const std::vector<double>& combine,
                                  const HarmonicOptions& options) {
  log::ScopedTimer timer("torus map");
  require(combine.empty() || combine.size() == 2,
          "parameterization: combine needs 2 coefficients on a genus-1 cloud (got " + std::to_string(combine.size()) + ")");
  const std::vector<double> c = combine.empty() ? std::vector<double>{1.0, 0.0} : combine;
  require(std::abs(c[0]) + std::abs(c[1]) > 0, "parameterization: combine coefficients are all zero");
  HarmonicSolver solver(lap, {}, options);  // one pin; one factorization for both loops and the integration
  Eigen::MatrixXd rhs(lap.L.rows(), 2);
  rhs.col(0) = solver.jump_rhs(cut_a);
  rhs.col(1) = solver.jump_rhs(cut_b);
  const Eigen::MatrixXd f = solver.solve_many(Eigen::MatrixXd(), rhs);
  TorusChart out;
  out.basis = {grad.gradient(f.col(0), &cut_a), grad.gradient(f.col(1), &cut_b)};
  out.combination = c;
  const std::size_t n = cloud.size();
  Points w1(n);
  for (std::size_t i = 0; i < n; ++i) w1[i] = c[0] * out.basis[0][i] + c[1] * out.basis[1][i];
  const Points w2 = hodge_star(cloud.normals(), w1);
  const std::vector<EdgeJumps> J = {jumps_from_cut(lap, cut_a), jumps_from_cut(lap, cut_b)};
  const Points& x = cloud.positions();
  const Integral I1 = integrate_least_squares(solver, x, w1, J);
  const Integral I2 = integrate_least_squares(solver, x, w2, J);
  // Crossing cut a is travelling along loop b, and vice versa.
  const std::complex<double> Pb(I1.periods[0], I2.periods[0]), Pa(I1.periods[1], I2.periods[1]);
  require(std::abs(Pa) > 0 && std::abs(Pb) > 0,
          "parameterization: a homology loop has zero period; the cuts do not cut the torus open");
  auto [Pshort, Plong] = reduce_lattice(Pa, Pb);
  std::complex<double> tau = Pshort / Plong;
  // Rotate ω by the phase of the long period (a complex multiple of a holomorphic form is holomorphic).
  const std::complex<double> rot = std::conj(Plong) / std::abs(Plong);
  if (tau.imag() < 0) {
    // Orientation: keep Im τ > 0 by taking -Pshort as the second generator (same lattice).
    Pshort = -Pshort;
    tau = -tau;
  }
  out.tau = tau;
  Chart& ch = out.chart;
  ch.kind = "torus";
  ch.theta.resize(n);
  ch.omega1.resize(n);
  ch.omega2.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::complex<double> t = rot * std::complex<double>(I1.theta[Eigen::Index(i)], I2.theta[Eigen::Index(i)]);
    ch.theta[i] = Vec2(t.real(), t.imag());
    // ω' = rot·ω: ω1' = Re(rot) ω1 - Im(rot) ω2, ω2' = Im(rot) ω1 + Re(rot) ω2.
    ch.omega1[i] = rot.real() * w1[i] - rot.imag() * w2[i];
    ch.omega2[i] = rot.imag() * w1[i] + rot.real() * w2[i];
  }
  const std::complex<double> L1 = rot * Plong, L2 = rot * Pshort;
  ch.lattice = {Vec2(L1.real(), L1.imag()), Vec2(L2.real(), L2.imag())};
  const std::complex<double> ra = rot * Pa, rb = rot * Pb;
  ch.periods = {{ra.real(), ra.imag()}, {rb.real(), rb.imag()}};
  log::detail("torus: periods a = " + std::to_string(ra.real()) + " + " + std::to_string(ra.imag()) + "i, b = " +
              std::to_string(rb.real()) + " + " + std::to_string(rb.imag()) + "i, tau = " + std::to_string(tau.real()) +
              " + " + std::to_string(tau.imag()) + "i, residuals " + std::to_string(I1.rms_residual) + ", " +
              std::to_string(I2.rms_residual));
  return out;
}

}  // namespace ps::param
