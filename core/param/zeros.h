#pragma once
// Zero points of a holomorphic 1-form ω = (ω1, ω2 = *ω1) on the cloud (paper §3.2, "Locate their zero
// points"; docs/param.md). A zero of multiplicity m is a saddle of the local integral θ1 with 2(m + 1)
// sign changes of θ1(q) − θ1(p) around it, and ω1 winds −m times around it; on a closed genus-g surface
// the multiplicities sum to 2g − 2 (Poincaré–Hopf), with b boundaries on which the harmonic functions are
// constant to 2g − 2 + b. Found by index (core/param/critical_points.h), not by a small magnitude alone:
// θ1(q) − θ1(p) is the midpoint-rule integral ½(ω1(p) + ω1(q)) · (q − p), candidates are its sign-change
// anomalies and the local minima of |ω1|, and the ring winding of ω1 decides. Zeros closer to a boundary
// than a ring cannot be counted this way and are reported as unresolved.
#include <vector>

#include "core/common/types.h"
#include "core/param/critical_points.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

struct ZeroPoint {
  int point = -1;         // the cloud point at the zero
  int multiplicity = 1;   // −(winding number of ω1 around it)
  bool reliable = true;   // the ring was well sampled and its winding close to an integer
};

struct ZeroPoints {
  std::vector<ZeroPoint> zeros;
  int count = 0;          // interior zeros, with multiplicity
  int unresolved = 0;     // candidate clusters next to the boundary, not counted
  // Zeros on the boundary loops: where a form whose function is constant on each boundary is normal to it,
  // ω1 = (∂f/∂ν) ν, so its zeros there are the sign changes of ω1 · ν along the loop. On the doubled surface
  // (genus 2g + b − 1) an interior zero counts twice and a boundary zero once, so
  //   count + on_boundary / 2 = 2g − 2 + b.
  // Measured: each handle form of a torus with one hole has no interior zero and 2 on the rim.
  int on_boundary = 0;
  // The loop point at each of those sign changes (one per boundary zero, in loop order; same count).
  std::vector<int> boundary_points;
};

// omega1: one tangent vector per point. expected >= 0: throw ps::Error when count + on_boundary / 2 differs
// (naming what was found: positions, multiplicities, the expected 2g − 2 + b, and what to try). Default stencil k = 16:
// with 12 a basis form of the 6,000-point double torus showed a third, spurious zero at the curved neck.
ZeroPoints find_zeros(const pointcloud::Cloud& cloud, const Points& omega1, int expected = -1,
                      const IndexOptions& options = IndexOptions{16});

}  // namespace ps::param
