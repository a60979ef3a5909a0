#include "core/shell/dynamics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::shell {

namespace {

// Kept tangent (modified Newton): a new tangent's cost in residual-only iterations (stiffness assembly +
// numeric factorization ≈ 12× force assembly + back-substitution at 500 nodes, quadratic and cubic; BENCHMARKS.md
// "Frame timing"), and the most corrections one factor may make in a step before it is renewed.
constexpr double kTangentCost = 12;
constexpr int kMaxKept = 15;

// Process CPU time (s): the split of a frame on a shared, loaded machine (wall time counts other jobs).
double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

}  // namespace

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
  solver_.set_kkt_solver(o.kkt);
  mass_solver_.set_method(method, penalty);
  mass_solver_.set_kkt_solver(o.kkt);
  mass_solver_.set_constraints(G);
}

Eigen::SparseMatrix<double> Dynamics::effective(double c0, double c1, const Eigen::SparseMatrix<double>& K) const {
  Eigen::SparseMatrix<double> A = K;
  add_inertia(A, c0, c1);
  return A;
}

namespace {

bool same_pattern(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

void Dynamics::add_inertia(Eigen::SparseMatrix<double>& A, double c0, double c1) const {
  // The consistent mass and the damping share the stiffness pattern (assembly.h): add value by value, no
  // allocation, and the pattern the factorization analysed stays the same across Newton iterations.
  const bool damped = c1 != 0 && (o_.damping_mass != 0 || o_.damping_stiffness != 0);
  if (same_pattern(A, M_) && (!damped || same_pattern(A, C_))) {
    double* a = A.valuePtr();
    const double* m = M_.valuePtr();
    const double* c = damped ? C_.valuePtr() : nullptr;
    for (Eigen::Index k = 0; k < A.nonZeros(); ++k) a[k] += c0 * m[k] + (c ? c1 * c[k] : 0.0);
    return;
  }
  A += c0 * M_;
  if (damped) A += c1 * C_;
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
                "; the state of step " + std::to_string(s.step) + " at t = " + std::to_string(s.time) +
                " is kept (a later run resumes from it)");
  }
}

StepReport Dynamics::step_impl(DynamicState& s, Loads& loads, double dt, Integrator integ) {
  const double t0 = log::now();
  StepReport rep;
  const int n = as_.dofs();
  if (s.u.size() != n) s.u = Eigen::VectorXd::Zero(n);
  if (s.v.size() != n) s.v = Eigen::VectorXd::Zero(n);
  if (s.a.size() != n) {
    s.a = Eigen::VectorXd::Zero(n);
    s.has_acceleration = false;
  }
  if (integ == Integrator::newmark && !s.has_acceleration) initial_acceleration(s, loads);

  // Both integrators make a⁺ and v⁺ affine in u⁺:  a⁺ = c0 u⁺ − ã,  v⁺ = c1 u⁺ − ṽ, with ã, ṽ from the
  // previous state. Newmark (β, γ): a⁺ = (u⁺ − u − Δt v)/(βΔt²) − (1/2β − 1) a,  v⁺ = v + Δt((1−γ)a + γa⁺).
  // Backward Euler: v⁺ = (u⁺ − u)/Δt, a⁺ = (v⁺ − v)/Δt.
  const double beta = 0.25, gamma = 0.5;
  double c0, c1;
  if (integ == Integrator::newmark) {
    c0 = 1 / (beta * dt * dt);
    c1 = gamma / (beta * dt);
    at_ = c0 * (s.u + dt * s.v) + (1 / (2 * beta) - 1) * s.a;
    vt_ = -s.v - dt * (1 - gamma) * s.a + dt * gamma * at_;
  } else {
    c0 = 1 / (dt * dt);
    c1 = 1 / dt;
    at_ = c0 * s.u + s.v / dt;
    vt_ = s.u / dt;
  }
  const double t1 = s.time + dt;
  const bool linear = as_.kinematics() == Kinematics::linear;
  if (!linear && (cached_dt_ != dt || cached_integrator_ != integ)) {
    tangent_valid_ = false;  // c0, c1 changed: a kept tangent is the wrong matrix
    cached_dt_ = dt;
    cached_integrator_ = integ;
  }
  // %.3g: a residual of 3e-7 (Newton stalled at the roundoff of f_int) printed "0.000000" with to_string.
  auto g3 = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  auto fail = [&](const std::string& why, double residual) {
    return Error("step " + std::to_string(s.step + 1) + " at t = " + std::to_string(t1) + ": " + why +
                 " (relative residual " + g3(residual) + "); the state of step " + std::to_string(s.step) +
                 " at t = " + std::to_string(s.time) + " is kept (a later run resumes from it): try a smaller dt" +
                 " or more damping");
  };

  if (linear) {
    if (!cached_ || cached_dt_ != dt || cached_integrator_ != integ) {
      const double tf = log::now(), c = cpu_now();
      solver_.factorize(effective(c0, c1, K0_), true, "step");
      rep.factor_seconds = log::now() - tf;
      rep.factor_cpu = cpu_now() - c;
      rep.refactored = true;
      ++factorizations_;
      cached_ = true;
      cached_dt_ = dt;
      cached_integrator_ = integ;
    }
    // M a⁺ + C v⁺ + K₀ u⁺ = f(t⁺)  ⇔  (c0 M + c1 C + K₀) u⁺ = f + M ã + C ṽ, and C = α_M M + β_K K₀:
    // one product with M (and one with K₀ under stiffness damping) per frame; loads on the reference
    // configuration; no assembly, no factorization.
    const LoadEvaluation f = loads.evaluate(as_, s.u, t1, false);
    rhs_ = f.force;
    if (o_.damping_mass != 0) at_ += o_.damping_mass * vt_;
    rhs_.noalias() += M_ * at_;
    if (o_.damping_stiffness != 0) rhs_.noalias() += o_.damping_stiffness * (K0_ * vt_);
    if (o_.damping_mass != 0) at_ -= o_.damping_mass * vt_;
    const double ts = log::now(), c = cpu_now();
    Eigen::VectorXd u = solver_.solve(rhs_);
    rep.solve_seconds = log::now() - ts;
    rep.solve_cpu = cpu_now() - c;
    rep.iterations = 1;
    if (!u.allFinite()) throw fail("the displacement is not finite", NAN);
    s.u = std::move(u);
  } else {
    AssemblyResult& ar = assembly_;
    bool converged = false;
    double rel = 0, correction = 0, previous_rel = HUGE_VAL;
    // Start from the constant-acceleration predictor: u + Δt v + Δt² a (backward Euler: u⁺ = u + Δt v + Δt² a⁺)
    // or u + Δt v + ½Δt² a (Newmark), a being the state's acceleration when it has one (every step leaves one; a
    // static solve does not), so a restored checkpoint continues exactly. On the default-scenario plate the residual left
    // by the first correction comes from the membrane strain ½ δw,α δw,β of the bending correction δw, so a
    // closer start pays quadratically: 34 → 23 of 40 frames refactor with a kept tangent, full Newton 3 → 2.6
    // corrections per frame (BENCHMARKS.md "Frame timing").
    Eigen::VectorXd u = s.u + dt * s.v;
    if (s.has_acceleration) u += (integ == Integrator::newmark ? 0.5 : 1.0) * dt * dt * s.a;
    const Eigen::VectorXd un = s.u;
    // Reactions Gᵀλ are whatever the constraints need: the residual is measured with them removed.
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(solver_.G().rows());
    // Contraction of the corrections (|du_k| / |du_k−1|): how fast a kept tangent converges, and the factor that
    // turns the last correction into an estimate of the remaining error, ρ/(1 − ρ) |du| (a modified Newton
    // iteration converges linearly, so a small correction alone does not mean a small error).
    double previous_correction = 0, rate = 0;
    int since_factor = 0;  // corrections made with the current factor in this step
    for (int it = 0;; ++it) {
      const LoadEvaluation f = loads.evaluate(as_, u, t1, true);
      // The residual first (forces only, order 1); the stiffness only when a new tangent is factored (at once
      // in the first iteration of full Newton, which always needs it).
      const bool tangent_now = it == 0 && (!o_.reuse_tangent || !tangent_valid_);
      double c = cpu_now();
      as_.assemble_into(u, tangent_now ? 2 : 1, ar);
      rep.assembly_seconds += ar.seconds;
      rep.assembly_cpu += cpu_now() - c;
      // Inertia and damping M a⁺ + C v⁺; with mass-proportional damping only (C = α_M M) one product with M.
      Eigen::VectorXd inertia;
      if (o_.damping_stiffness == 0) {
        inertia.noalias() = M_ * ((c0 + o_.damping_mass * c1) * u - at_ - o_.damping_mass * vt_);
      } else {
        inertia.noalias() = M_ * (c0 * u - at_);
        inertia.noalias() += C_ * (c1 * u - vt_);
      }
      Eigen::VectorXd r = f.force - inertia - ar.gradient;
      Eigen::VectorXd req = r;
      if (lambda.size() > 0) req -= solver_.G().transpose() * lambda;
      // Scale-aware test (SI models: E·t ~ 1e8 N/m against forces of a few N): the residual relative to the
      // largest of the applied, inertial and internal forces; or, once the residual is small (√tol), a Newton
      // correction below 100·tol of the step's displacement increment: the residual has reached the roundoff of
      // f_int (ε · E·t · |x| per point, 1e-6 of 2 N in the default scenario) and cannot fall further.
      const double scale = std::max({f.force.norm(), inertia.norm(), ar.gradient.norm(), 1e-300});
      rel = req.norm() / scale;
      if (!std::isfinite(rel)) throw fail("the residual is not finite (the model has diverged)", rel);
      const double increment = (u - un).norm();
      log::detail("shell: step " + std::to_string(s.step + 1) + " Newton " + std::to_string(it) + " residual " +
                  g3(rel) + " correction " + g3(correction / std::max(increment, 1e-300)) + " of the increment");
      // The error estimate: the correction itself for a quadratically converging (fresh) Newton, ρ/(1 − ρ) times
      // it when a kept tangent converges linearly at ρ ≥ ½ (never looser than the plain correction test).
      const double error = rate >= 1 ? HUGE_VAL : correction * std::max(1.0, rate / (1 - rate));
      // At the roundoff floor itself: a step that starts at the static equilibrium under the same load
      // (sphere966.off with a hole, after solve_static) has a roundoff increment too, so the test above never
      // passes (relative residual 1.5e-7 … 9e-8, corrections 3e-10 against |u| 0.77, 25 iterations). Accepted
      // when the residual has stopped falling (a converging Newton at least halves it) and the correction is
      // below √ε of the displacement: nothing further can be gained.
      const bool stalled = it > 1 && rel <= std::sqrt(o_.tolerance) && rel > 0.5 * previous_rel &&
                           correction <= 1.5e-8 * u.norm();
      if (it > 0 && (rel <= o_.tolerance || (rel <= std::sqrt(o_.tolerance) && error <= 100 * o_.tolerance * increment) ||
                     stalled)) {
        converged = true;
        break;
      }
      previous_rel = rel;
      if (it >= o_.max_iterations) break;
      // A kept tangent (reuse_tangent, modified Newton) serves while finishing the step with it is predicted to
      // cost less than a new tangent: at rate ρ the correction reaches the stopping size in
      // k = log(goal / error) / log ρ more iterations; a new tangent costs `kTangentCost` residual iterations
      // (stiffness assembly + factorization against force assembly + back-substitution, measured ≈ 12, see
      // BENCHMARKS.md) plus the ~2 iterations a fresh Newton needs. The rate is measured from the second correction
      // made with the factor on (the first correction of a bending step leaves the membrane strain ½w,α w,β of the
      // linear deflection whatever the tangent). With reuse off, every iteration factors the exact tangent.
      bool fresh = !o_.reuse_tangent || !tangent_valid_ || f.has_tangent;
      if (!fresh && since_factor >= 2) {
        const double goal = 100 * o_.tolerance * std::max(increment, 1e-300);
        const double k = rate >= 1 ? HUGE_VAL : std::log(goal / std::max(error, goal)) / std::log(std::max(rate, 1e-300));
        fresh = k > kTangentCost + 2 || since_factor >= kMaxKept;
      }
      if (fresh) {
        if (!tangent_now) {
          c = cpu_now();
          as_.assemble_into(u, 2, ar);
          rep.assembly_seconds += ar.seconds;
          rep.assembly_cpu += cpu_now() - c;
        }
        // T = c0 M + c1 C + K_T − ∂f_ext/∂u, formed in the stiffness storage (same pattern every iteration).
        add_inertia(ar.stiffness, c0, c1);
        if (f.has_tangent) ar.stiffness -= f.tangent;
        const double tf = log::now();
        c = cpu_now();
        solver_.factorize(ar.stiffness, f.symmetric, "step");
        rep.factor_seconds += log::now() - tf;
        rep.factor_cpu += cpu_now() - c;
        ++factorizations_;
        rep.refactored = true;
        tangent_valid_ = !f.has_tangent;
        since_factor = 0;
        previous_correction = 0;
        rate = 0;
      }
      const double ts = log::now();
      c = cpu_now();
      const Eigen::VectorXd du = solver_.solve(r);
      rep.solve_seconds += log::now() - ts;
      rep.solve_cpu += cpu_now() - c;
      if (lambda.size() > 0) lambda = solver_.multipliers();  // r = T du + Gᵀλ: λ is the total reaction
      u += du;
      correction = du.norm();
      if (since_factor >= 1 && previous_correction > 0) rate = correction / previous_correction;
      previous_correction = correction;
      ++since_factor;
      ++rep.iterations;
      if (!u.allFinite()) throw fail("the displacement is not finite", rel);
    }
    if (!converged) throw fail("Newton did not converge in " + std::to_string(o_.max_iterations) + " iterations", rel);
    rep.residual = rel;
    s.u = std::move(u);
  }
  // a⁺, v⁺ from u⁺ (the affine maps above).
  s.a = c0 * s.u - at_;
  s.v = c1 * s.u - vt_;
  s.time = t1;
  ++s.step;
  s.has_acceleration = true;  // both integrators satisfy M a⁺ + C v⁺ + f_int(u⁺) = f(t⁺)
  loads.accept(as_, s.u);
  rep.seconds = log::now() - t0;
  return rep;
}

}  // namespace ps::shell
