#pragma once
// A fair Morse function on the point cloud and the topology it reveals (paper §3.3, "Computing homology
// basis using fair Morse function"; Ni, Garland, Hart 2004).
//
// The function is harmonic between a minimum set (f = 0) and a maximum set (f = 1): harmonic functions
// have the fewest critical points, so on a closed genus-g surface there is one minimum, one maximum and
// 2g saddles. Boundaries are handled by treating every boundary loop as a Dirichlet set: the first loop
// is the minimum, the others the maxima (with one loop, the maximum is the point farthest from it along
// the neighbour graph); then, on the surface with its b holes capped, the caps are the extrema and
//   χ(capped) = 2 − 2g = #extrema − #saddles,   extrema = max(b, 2),
// so an annulus has no saddle, a pair of pants (the opened bunny) one, a closed torus two. With
// MorseOptions::interior_minimum the minimum is an interior point and the b boundaries are the maximum:
// extrema = 1 + b and 2g + b − 1 saddles.
// Saddles are found by index (core/param/critical_points.h); the genus is computed from the counts and
// an inconsistent count is an error saying what was found.
#include <vector>

#include "core/common/types.h"
#include "core/param/critical_points.h"

namespace ps::pointcloud {
class Cloud;
struct BoundaryLoops;
}

namespace ps::param {

struct MorseOptions {
  int k = 12;            // neighbours of the Laplacian graph (symmetrized) and of the sign-change stencils
  // With boundaries: false (default) — the first loop is the minimum, the others the maximum (the genus
  // count above); true — the minimum is the interior point farthest (through the graph) from every
  // boundary and all loops together are the maximum. Then every one of the 2g + b − 1 saddles adds a
  // 1-handle to the sublevel disk around that point, and its two descending separatrices close into a loop
  // through it that never touches a boundary: a basis of H1 of the surface with boundary (homology.h).
  bool interior_minimum = false;
  int gradient_k = 16;   // neighbours of the least-squares tangent-plane gradient (GradientOperator)
  IndexOptions index;    // candidate clustering and the rings that decide the index
  // tips: single-point Dirichlet sets grow into graph balls and the farthest points join the maximum as
  // balls of their own (morse.cpp, add_tips), so no protrusion holds f flat; the genus count stays exact.
  // tip_retry: fair_morse_function tries that after the plain function failed (the genus only: homology.h).
  bool tips = false;
  bool tip_retry = true;
  // The boundary loops to use instead of the cloud's own detection (the landmarks carry the full cloud's
  // loops: landmarks.h); nullptr: cloud.boundaries().
  const pointcloud::BoundaryLoops* boundaries = nullptr;
};

struct MorseFunction {
  std::vector<double> f;                 // per point, in [0, 1]
  std::vector<Vec3> gradient;            // tangent-plane least-squares gradient of f
  std::vector<int> minimum, maximum;     // the Dirichlet sets (f = 0, f = 1)
  int minimum_point = -1, maximum_point = -1;  // a representative point of each
  std::vector<IndexedPoint> saddles;     // found by index, index < 0 (multiplicity -index)
  int extrema = 0;                       // counting each Dirichlet set (cap) once
  int saddle_count = 0;                  // with multiplicity
  int euler = 0;                         // χ of the surface with its holes capped
  int boundaries = 0;
  int genus = 0;
  int tips = 0;                          // maximum sets added by MorseOptions::tips
};

// Computes the function, its critical points and the genus. Throws ps::Error when the cloud is too small
// for k, when the function has extra extrema (not fair: the sampling is too irregular for k), or when
// the counts do not give an orientable surface's Euler characteristic.
MorseFunction fair_morse_function(const pointcloud::Cloud& cloud, const MorseOptions& options = {});

// Hop-weighted (Euclidean edge length) shortest-path distances over the symmetrized k-neighbour graph
// from a set of sources.
std::vector<double> graph_distances(const pointcloud::Cloud& cloud, int k, const std::vector<int>& sources);

}  // namespace ps::param
