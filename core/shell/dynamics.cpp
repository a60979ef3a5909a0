#include "core/shell/dynamics.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

Integrator parse_integrator(const std::string& name) {
  if (name == "backward_euler") return Integrator::backward_euler;
  if (name == "newmark") return Integrator::newmark;
  throw Error("invalid integrator '" + name + "', expected one of: backward_euler, newmark");
}

Dynamics::Dynamics(const Assembler& as, const Eigen::SparseMatrix<double>& G, ConstraintMethod method, double penalty,
                   const DynamicsOptions& o)
    : as_(as), o_(o) {
  require(o.damping_mass >= 0 && o.damping_stiffness >= 0, "damping coefficients must be non-negative");
  M_ = as.mass(o.lumped_mass);
  K0_ = as.assemble(Eigen::VectorXd::Zero(as.dofs()), 2).stiffness;
  C_ = o.damping_mass * M_ + o.damping_stiffness * K0_;
  solver_.set_method(method, penalty);
  solver_.set_constraints(G);
  mass_solver_.set_method(method, penalty);
  mass_solver_.set_constraints(G);
}

Eigen::SparseMatrix<double> Dynamics::effective(double c0, double c1, const Eigen::SparseMatrix<double>& K) const {
  Eigen::SparseMatrix<double> A = K;
  A += c0 * M_;
  if (c1 != 0 && C_.nonZeros() > 0) A += c1 * C_;
  return A;
}

void Dynamics::initial_acceleration(DynamicState& s, Loads& loads) {
  const LoadEvaluation f = loads.evaluate(as_, s.u, s.time, false);
  const Eigen::VectorXd fint = as_.kinematics() == Kinematics::linear ? Eigen::VectorXd(K0_ * s.u)
                                                                     : as_.assemble(s.u, 1).gradient;
  mass_solver_.factorize(M_, true, "step");
  s.a = mass_solver_.solve(f.force - fint - C_ * s.v);
  s.has_acceleration = true;
}

StepReport Dynamics::step(DynamicState& s, Loads& loads, double dt, Integrator integ) {
  require(dt > 0 && std::isfinite(dt), "step: dt must be positive");
  try {
    return step_impl(s, loads, dt, integ);
  } catch (const Error& e) {
    const std::string msg = e.what();
    if (msg.rfind("step ", 0) == 0) throw;  // already names the step
    throw Error("step " + std::to_string(s.step + 1) + " at t = " + std::to_string(s.time + dt) + ": " + msg +
                "; the state at t = " + std::to_string(s.time) + " is kept");
  }
}

StepReport Dynamics::step_impl(DynamicState& s, Loads& loads, double dt, Integrator integ) {
  const double t0 = log::now();
  StepReport rep;
  const int n = as_.dofs();
  if (s.u.size() != n) s.u = Eigen::VectorXd::Zero(n);
  if (s.v.size() != n) s.v = Eigen::VectorXd::Zero(n);
  if (integ == Integrator::newmark && !s.has_acceleration) initial_acceleration(s, loads);
  if (s.a.size() != n) s.a = Eigen::VectorXd::Zero(n);

  const double beta = 0.25, gamma = 0.5;
  double c0, c1;  // ∂a/∂u and ∂v/∂u
  if (integ == Integrator::newmark) {
    c0 = 1 / (beta * dt * dt);
    c1 = gamma / (beta * dt);
  } else {
    c0 = 1 / (dt * dt);
    c1 = 1 / dt;
  }
  const Eigen::VectorXd un = s.u, vn = s.v, an = s.a;
  auto kin = [&](const Eigen::VectorXd& u, Eigen::VectorXd& a, Eigen::VectorXd& v) {
    if (integ == Integrator::newmark) {
      a = (u - un - dt * vn) * c0 - (1 / (2 * beta) - 1) * an;
      v = vn + dt * ((1 - gamma) * an + gamma * a);
    } else {
      v = (u - un) / dt;
      a = (v - vn) / dt;
    }
  };
  const double t1 = s.time + dt;
  const bool linear = as_.kinematics() == Kinematics::linear;
  Eigen::VectorXd u = un, a, v;
  auto fail = [&](const std::string& why, double residual) {
    return Error("step " + std::to_string(s.step + 1) + " at t = " + std::to_string(t1) + ": " + why +
                 " (residual " + std::to_string(residual) + "); the state at t = " + std::to_string(s.time) +
                 " is kept: try a smaller dt or more damping");
  };

  if (linear) {
    if (!cached_ || cached_dt_ != dt || cached_integrator_ != integ) {
      const double tf = log::now();
      solver_.factorize(effective(c0, c1, K0_), true, "step");
      rep.factor_seconds = log::now() - tf;
      rep.refactored = true;
      ++factorizations_;
      cached_ = true;
      cached_dt_ = dt;
      cached_integrator_ = integ;
    }
    const LoadEvaluation f = loads.evaluate(as_, u, t1, false);
    kin(u, a, v);
    const Eigen::VectorXd r = f.force - M_ * a - C_ * v - K0_ * u;
    const double ts = log::now();
    u += solver_.solve(r);
    rep.solve_seconds = log::now() - ts;
    rep.iterations = 1;
    if (!u.allFinite()) throw fail("the displacement is not finite", NAN);
  } else {
    AssemblyResult ar;
    bool converged = false;
    double rel = 0;
    // Reactions Gᵀλ are whatever the constraints need: the residual is measured with them removed.
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(solver_.G().rows());
    for (int it = 0; it < o_.max_iterations; ++it) {
      const LoadEvaluation f = loads.evaluate(as_, u, t1, true);
      as_.assemble_into(u, 2, ar);
      rep.assembly_seconds += ar.seconds;
      kin(u, a, v);
      const Eigen::VectorXd inertia = M_ * a;
      Eigen::VectorXd r = f.force - inertia - C_ * v - ar.gradient;
      Eigen::VectorXd req = r;
      if (lambda.size() > 0) req -= solver_.G().transpose() * lambda;
      const double scale = std::max({f.force.norm(), inertia.norm(), ar.gradient.norm(), 1e-300});
      rel = req.norm() / scale;
      if (!std::isfinite(rel)) throw fail("the residual is not finite (the model has diverged)", rel);
      if (it > 0 && rel <= o_.tolerance) {
        converged = true;
        break;
      }
      Eigen::SparseMatrix<double> T = effective(c0, c1, ar.stiffness);
      if (f.has_tangent) T -= f.tangent;
      const double tf = log::now();
      solver_.factorize(T, f.symmetric, "step");
      rep.factor_seconds += log::now() - tf;
      ++factorizations_;
      const double ts = log::now();
      const Eigen::VectorXd du = solver_.solve(r);
      rep.solve_seconds += log::now() - ts;
      if (lambda.size() > 0) lambda = solver_.multipliers();  // r = T du + Gᵀλ: λ is the total reaction
      u += du;
      ++rep.iterations;
      if (!u.allFinite()) throw fail("the displacement is not finite", rel);
    }
    if (!converged) throw fail("Newton did not converge in " + std::to_string(o_.max_iterations) + " iterations", rel);
    rep.residual = rel;
  }
  kin(u, a, v);
  s.u = u;
  s.v = v;
  s.a = a;
  s.time = t1;
  ++s.step;
  loads.accept(as_, s.u);
  rep.seconds = log::now() - t0;
  return rep;
}

}  // namespace ps::shell
