#pragma once
// First-order differential operators on point clouds (paper §3.3 "Approximating the gradient" and
// "Approximating the Hodge star operation").
//
// The gradient of f at p is the weighted least-squares fit in p's tangent plane,
//   min_g Σ_q w(|q - p|) (f(q) - f(p) - g · (q - p))²,  n · g = 0,
// with an MLS weight w (Wendland, support 1.1 × the distance to the k-th neighbour). The fit is linear
// in f, so it is precomputed once per cloud as a stencil: ∇f(p) = Σ_q c_pq (f(q) - f(p)).
// Multivalued functions (a harmonic function on the surface cut open along τ, eq. 1) are differentiated
// by unwrapping each neighbour value across the Cut first, so ∇f is a smooth 1-form on the uncut surface.
#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"
#include "core/param/cut.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

// Convention for Cut::jump used by every operator here: a function stored per point that is 1 on τ⁺ and
// 0 on τ⁻ (eq. 1) is smooth when, on a pair i → j with jump(i, j) = ±1, the neighbour's value is read as
// f(j) - jump(i, j) · period. (period = 1 for eq. 1.)
inline double unwrapped(const Eigen::VectorXd& f, int i, int j, const Cut* cut, double period) {
  double fj = f[j];
  if (cut) fj -= cut->jump(i, j) * period;
  return fj;
}

// Per point i and neighbour slot a of cloud.neighbours(k): whether neighbour a lies on the same sheet of
// the surface as i (1) or on another sheet that only passes close in space (0): the facing strand of a thin
// tube or knot (knot1.off: the tube is ~4 spacings across, so a 30-neighbour ball holds its far wall and
// the strand passing by), the other side of a thin wall. A neighbour is kept when it is reached from i
// through the 8-nearest-neighbour graph without leaving i's k-ball and without stepping between points
// whose normal lines are more than 60° apart (orientation is not trusted: MST orientation flips some
// normals of irregular scans). A neighbourhood whose normal lines all agree within 25° and whose offsets
// all lie within 30° of the tangent plane is one sheet: no search. A point reaching fewer than k/3 keeps all
// its neighbours (no surface at this scale there; the topology stages report it). Every operator here
// reads its neighbours through this mask, so a stencil does not straddle two sheets.
std::vector<char> same_sheet_neighbours(const pointcloud::Cloud& cloud, int k);

class GradientOperator {
 public:
  // k nearest neighbours per point; uses cloud.neighbours(k) and cloud.frames().
  // order 1: the paper's linear fit (k >= 3), gradient error O(h); order 2: the fit also carries the
  // quadratic terms u², uv, v² (k >= 8), so the gradient at p is exact for quadratics in the tangent plane
  // and its error O(h²): what the conformal factor and distortion measurements need (docs/param.md).
  // Throws ps::Error when a neighbourhood is degenerate (all neighbours on a line in the tangent plane).
  // A neighbourhood that spans the plane but cannot carry the quadratic terms (neighbours on two lines or
  // on a conic) gets the linear fit at that point; linear_points() counts them.
  GradientOperator(const pointcloud::Cloud& cloud, int k = 16, int order = 2);

  std::size_t size() const { return n_; }
  int k() const { return k_; }
  int order() const { return order_; }
  std::size_t linear_points() const { return linear_points_; }

  // ∇f at point i (a tangent vector in R³).
  Vec3 at(int i, const Eigen::VectorXd& f, const Cut* cut = nullptr, double period = 1) const;
  // ∇f at every point.
  Points gradient(const Eigen::VectorXd& f, const Cut* cut = nullptr, double period = 1) const;
  // Least-squares Jacobian of a map (θ1, θ2) at point i in the tangent frame (t1, t2) of cloud.frames():
  // rows are ∇θ1, ∇θ2. The differences θ(q) - θ(p) are given by `diff` (unwrapping seams / periods).
  template <class Diff>
  Eigen::Matrix2d jacobian(int i, Diff&& diff) const {
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
    const int* nb = neighbours_of(i);
    for (int a = 0; a < k_; ++a) {
      const Vec2 d = diff(i, nb[a]);  // θ(q) - θ(p)
      const Eigen::Vector2d& c = coef_[std::size_t(i) * k_ + a];
      J.col(0) += d * c[0];
      J.col(1) += d * c[1];
    }
    return J;
  }
  // The stencil: coefficient (in frame coordinates t1, t2) of neighbour a of point i.
  const Eigen::Vector2d& coefficient(int i, int a) const { return coef_[std::size_t(i) * k_ + a]; }
  const int* neighbours_of(int i) const { return index_.data() + std::size_t(i) * k_; }

 private:
  std::size_t n_ = 0;
  int k_ = 0;
  int order_ = 2;
  std::size_t linear_points_ = 0;  // order 2: points whose neighbours could only carry the linear fit
  std::vector<int> index_;             // n × k neighbour indices (a copy: the cloud's cache may move on)
  std::vector<pointcloud::Frame> frames_;
  std::vector<Eigen::Vector2d> coef_;  // n × k
};

// Hodge star on tangent vectors: *v = n × v (rotation by +90° about the normal, paper §3.3).
Points hodge_star(const Points& normals, const Points& v);

}  // namespace ps::param
