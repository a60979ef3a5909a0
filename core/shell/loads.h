#pragma once
// External loads on the shell (paper §4 eq. 4: F_ext from "users' applied forces, or external body forces,
// such as gravity"), each constant or a function of time (the Lua layer wraps Lua functions as schedules).
//
//   force:        a total force spread evenly over the points of a selection: f_I += φ_I(θ_p) F/m.
//   pressure:     p per deformed area along the normal a3 (follower; on the reference when linear):
//                 f_I = ∫ p φ_I a1 × a2 dθ, with its load stiffness in the nonlinear case.
//   surface_load: q per reference area (dead): f_I = ∫ q φ_I dĀ.
//   gravity:      g per mass: f_I = ∫ ρh φ_I g dĀ.
//   moment:       a total couple M on an edge selection. Work = Σ_p (M/m)·k φ_p with k = M/|M| and φ_p the
//                 rotation about k of the material tangent crossing the edge (the surface direction ⟂ k),
//                 unwrapped continuously, so a cantilever can roll up through 2π (Sze et al. 2004 §3.2).
#include <Eigen/Sparse>
#include <functional>
#include <string>
#include <vector>

#include "core/shell/assembly.h"

namespace ps::shell {

using VecSchedule = std::function<Vec3(double)>;
using ScalarSchedule = std::function<double(double)>;

struct LoadEvaluation {
  Eigen::VectorXd force;              // f_ext(u, t)
  Eigen::SparseMatrix<double> tangent;  // ∂f_ext/∂u (empty unless configuration-dependent loads exist)
  bool has_tangent = false;
  bool symmetric = true;              // false when a follower pressure contributes
};

class Loads {
 public:
  void force(const std::vector<ShapeValues>& at, VecSchedule total);
  void pressure(ScalarSchedule p);
  void surface_load(VecSchedule q);
  void gravity(VecSchedule g);
  void moment(const std::vector<ShapeValues>& at, const std::vector<Vec3>& reference, VecSchedule total);

  bool empty() const;
  // All loads derive from a potential −work(u) (no follower pressure): Newton can line-search on energy.
  bool conservative() const { return pressures_.empty(); }
  // f_ext at displacement u and time t; `tangent` adds ∂f/∂u (nonlinear follower loads only).
  // `scale` multiplies every load (the load factor of static load steps).
  LoadEvaluation evaluate(const Assembler& a, const Eigen::VectorXd& u, double t, bool tangent, double scale = 1) const;
  // Work of the current loads on u (exact for dead loads and moments; follower pressure: f(u)·u).
  double work(const Assembler& a, const Eigen::VectorXd& u, double t, double scale = 1) const;
  // Commit the current edge rotations as the branch for unwrapping (call after an accepted step).
  void accept(const Assembler& a, const Eigen::VectorXd& u);

  // Rotation of every moment point (radians), for tests and reports.
  std::vector<double> moment_rotations(const Assembler& a, const Eigen::VectorXd& u) const;
  // The accepted rotation of each point of moment k (k in call order), the branch the next angle is
  // unwrapped from: a checkpoint stores it so a resumed roll-up keeps counting turns.
  std::size_t moment_count() const { return moments_.size(); }
  std::vector<double> moment_branches(std::size_t k) const;
  void set_moment_branches(std::size_t k, const std::vector<double>& branches);

 private:
  struct PointForce {
    std::vector<ShapeValues> at;
    VecSchedule total;
  };
  struct MomentPoint {
    std::vector<int> nodes;
    Eigen::VectorXd dn;   // coefficients of the crossing tangent: a_n = Σ dn_k x_k
    Vec3 e1, e2;          // reference frame of the plane ⟂ k (k = e1 × e2)
    mutable double branch = 0;  // last accepted angle
  };
  struct Moment {
    std::vector<MomentPoint> points;
    Vec3 axis;            // k (fixed from the first evaluation of the schedule direction)
    VecSchedule total;
  };
  double angle(const MomentPoint& p, const Eigen::VectorXd& u, const std::vector<Vec3>& X, Vec3* a_out) const;

  std::vector<PointForce> forces_;
  std::vector<ScalarSchedule> pressures_;
  std::vector<VecSchedule> surface_, gravity_;
  std::vector<Moment> moments_;
};

}  // namespace ps::shell
