#pragma once
// Implicit time integration of M ü + C u̇ + f_int(u) = f_ext(t) under G u = 0 (paper eq. 4–6; docs/shell.md).
//
// - backward_euler: v⁺ = (u⁺ − u)/Δt, a⁺ = (v⁺ − v)/Δt: first order, numerically dissipative (monotone
//   energy decay: "very stable", as the paper wants for interaction).
// - newmark: average acceleration (β = ¼, γ = ½): second order, conserves energy for linear elasticity.
//
// Both solve for u⁺ by Newton on the KKT system with the effective matrix c₀M + c₁C + K_T. Damping is
// Rayleigh C = α_M M + β_K K₀ with K₀ the reference stiffness. A linear model keeps the factorization of
// the effective matrix for as long as Δt and the integrator stay the same: each frame is then a few sparse
// products and one back-substitution. A NaN or a Newton failure is a ps::Error naming the step, the time and
// the residual.
#include <Eigen/Core>
#include <string>

#include "core/shell/assembly.h"
#include "core/shell/constrained_solver.h"
#include "core/shell/loads.h"

namespace ps::shell {

enum class Integrator { backward_euler, newmark };
Integrator parse_integrator(const std::string& name);  // "backward_euler" | "newmark"

struct DynamicsOptions {
  double damping_mass = 0;       // α_M
  double damping_stiffness = 0;  // β_K
  bool lumped_mass = false;
  double tolerance = 1e-8;       // Newton: residual / max(|f_ext|, |M a|, |f_int|), or correction / increment
  int max_iterations = 25;
  KktSolver kkt = KktSolver::elimination;
  // Nonlinear: keep the factored tangent across Newton iterations and frames while it contracts the
  // residual by ≥ 4× per iteration (modified Newton; the residual is reassembled every iteration), and
  // refactor the exact tangent when it does not. false: full Newton (a new tangent every iteration).
  bool reuse_tangent = false;
};

struct DynamicState {
  Eigen::VectorXd u, v, a;
  double time = 0;
  long step = 0;
  bool has_acceleration = false;  // a consistent with (u, v, t): set by every step; Newmark's start and the
                                  // nonlinear predictor use it
};

struct StepReport {
  int iterations = 0;
  double residual = 0;
  bool refactored = false;
  double assembly_seconds = 0, factor_seconds = 0, solve_seconds = 0, seconds = 0;  // wall
  double assembly_cpu = 0, factor_cpu = 0, solve_cpu = 0;  // process CPU time of the same phases
};

class Dynamics {
 public:
  // K0 is the reference stiffness (assembled once). The solver's constraints are copied.
  Dynamics(const Assembler& assembler, const Eigen::SparseMatrix<double>& G, ConstraintMethod method, double penalty,
           const DynamicsOptions& options);

  StepReport step(DynamicState& s, Loads& loads, double dt, Integrator integrator);
  const Eigen::SparseMatrix<double>& mass() const { return M_; }
  double kinetic_energy(const DynamicState& s) const { return 0.5 * s.v.dot(M_ * s.v); }
  int factorizations() const { return factorizations_; }

 private:
  Eigen::SparseMatrix<double> effective(double c0, double c1, const Eigen::SparseMatrix<double>& K) const;
  // A += c0 M + c1 C in place (value by value when the patterns agree).
  void add_inertia(Eigen::SparseMatrix<double>& A, double c0, double c1) const;
  void initial_acceleration(DynamicState& s, Loads& loads);
  StepReport step_impl(DynamicState& s, Loads& loads, double dt, Integrator integrator);

  const Assembler& as_;
  DynamicsOptions o_;
  Eigen::SparseMatrix<double> M_, K0_, C_;
  ConstrainedSolver solver_, mass_solver_;
  bool cached_ = false;
  double cached_dt_ = 0;
  Integrator cached_integrator_ = Integrator::newmark;
  int factorizations_ = 0;
  bool tangent_valid_ = false;  // solver_ holds a factored tangent for the current dt (nonlinear)
  // Per-step work vectors and the assembly storage, kept to avoid per-frame allocation.
  Eigen::VectorXd at_, vt_, rhs_;
  AssemblyResult assembly_;
};

}  // namespace ps::shell
