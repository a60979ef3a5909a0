#pragma once
// Critical points of a function on the cloud, and zeros of a tangent vector field, found by their index
// rather than by a small magnitude alone (docs/param.md):
//  - candidates: points where the sign of a local difference d(p, q) (f(q) - f(p) for a function, the
//    local integral of a 1-form) changes other than twice around the angularly sorted, tangent-projected
//    neighbours (0 changes: extremum; 4: simple saddle; 2(1 - index) in general), and points where the
//    field's magnitude is a local minimum;
//  - candidates that touch are clustered; clusters closer than a ring diameter are merged, so that no ring
//    encloses the centre of another cluster;
//  - the index of a cluster is the winding number of the field along a ring of cloud points around it,
//    far enough out that the field is strong there compared with the sampling noise (Poincaré–Hopf: the
//    indices sum to the Euler characteristic). Clusters of index 0 are noise and are dropped.
#include <functional>
#include <vector>

#include "core/common/types.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

// Number of sign changes of difference(p, q) around each point p, over its k nearest neighbours sorted
// by angle in the tangent plane of p.
std::vector<int> sign_changes(const pointcloud::Cloud& cloud, int k,
                              const std::function<double(int p, int q)>& difference);

struct Winding {
  int index = 0;         // rounded winding number of the field along the ring
  double turns = 0;      // unrounded
  int ring_points = 0;
  double max_gap = 0;    // largest angular gap between consecutive ring points (radians)
  bool reliable = false; // enough ring points, no gap above π/2, turns close to an integer
};

// Winding number of `field` along the ring of cloud points at distance [r_in, r_out] from `center`
// (ordered by angle in the tangent plane of `center`; each field vector measured against the radial
// direction in its own point's tangent plane, so curved rings are measured intrinsically).
Winding ring_winding(const pointcloud::Cloud& cloud, const std::vector<Vec3>& field, int center, double r_in,
                     double r_out);

struct IndexOptions {
  int k = 12;               // neighbours for sign changes, magnitude minima and cluster links
  double ring_inner = 3.0;  // ring radii beyond the cluster's extent, in units of the cloud spacing
  double ring_width = 2.5;
  double max_extent = 0;    // model units; merged clusters larger than this are an error (0: no limit)
};

struct IndexedPoint {
  int point = -1;            // the cloud point at the cluster's centre (smallest field magnitude)
  int index = 0;             // winding number: +1 extremum / source / sink, -1 simple saddle, ...
  int sign_changes = 0;      // at the centre point
  std::vector<int> members;  // the clustered candidates
  double extent = 0;         // largest distance from the centre to a member
  double ring_inner = 0, ring_outer = 0;
  bool reliable = false;
  bool touches_singular = false;  // too close to a singular point for a ring: index undecided
};

// Finds the points of nonzero index of `field`. `changes` are the sign changes per point (from
// sign_changes()). Points flagged in `excluded` are never candidates. Points flagged in `singular`
// (Dirichlet sets, boundary points) carry an index of their own (a Dirichlet point is an extremum) or cut
// the ring (a boundary): rings are shrunk to stay clear of them, and a cluster too close for any ring is
// flagged touches_singular (its index is then meaningless).
std::vector<IndexedPoint> find_indexed_points(const pointcloud::Cloud& cloud, const std::vector<Vec3>& field,
                                              const std::vector<int>& changes, const std::vector<char>& excluded,
                                              const std::vector<char>& singular, const IndexOptions& options);

}  // namespace ps::param
