#pragma once
// The result of the global conformal parameterization (paper §3), as the later stages see it.
// Written by core/param, read by core/shell (nodes, supports across seams), core/render and io.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/types.h"

namespace ps::param {

// One chart of the atlas: a set of cloud points with parameters in a rectangle of the (θ1, θ2) plane.
struct Patch {
  Eigen::AlignedBox2d domain;   // the rectangle the patch maps to
  std::vector<int> points;      // cloud indices of the points in this patch
  // Topology of the chart before slicing: "disk", "cylinder", "torus" (a fundamental domain).
  std::string kind = "disk";
};

// Where two patch sides meet (possibly the same patch: the periodic sides of a sliced cylinder or torus).
// A parameter point x near side_a of patch_a corresponds to `rotation * x + translation` in patch_b's
// coordinates. On one holomorphic 1-form the transition maps are translations (rotation = identity) or
// point reflections (rotation = -identity).
struct Seam {
  int patch_a = 0, patch_b = 0;
  // Sides of the rectangle: 0 = θ1 min, 1 = θ1 max, 2 = θ2 min, 3 = θ2 max.
  int side_a = 0, side_b = 0;
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Vec2 translation = Vec2::Zero();
  // The interval of the side that is glued, in patch_a's coordinate along that side.
  double from = 0, to = 0;
};

struct Parameterization {
  int genus = 0;
  int boundaries = 0;
  int forms = 0;                         // 2g + b - 1 holomorphic 1-forms in the basis
  std::vector<Vec2> theta;               // (θ1, θ2) of every cloud point, in its patch's coordinates
  std::vector<int> patch;                // patch of every cloud point
  std::vector<double> lambda;            // conformal factor: ds² = λ² (dθ1² + dθ2²)
  std::vector<Patch> patches;
  std::vector<Seam> seams;
  std::vector<int> zeros;                // cloud indices of the zero points of the chosen 1-form
  std::vector<Vec3> omega1, omega2;      // the chosen holomorphic 1-form (ω1, ω2 = *ω1) per point
  std::vector<std::array<double, 2>> periods;   // of the chosen form on the homology basis: {re, im}
  double seconds = 0;

  // === Measurements and provenance (the fields above are the contract)
  std::vector<double> distortion;        // σ1/σ2 of the least-squares Jacobian per point (0: excluded, near a zero)
  double distortion_mean = 0, distortion_p95 = 0, distortion_max = 0;
  std::vector<std::vector<Vec3>> basis;  // the 2g + b - 1 basis 1-forms (harmonic, per point)
  std::vector<double> combination;       // coefficients of the chosen ω1 in that basis
  std::string laplacian;                 // operator used: "robust" | "umbrella"
  int k = 0;                             // its neighbours
  std::uint64_t fingerprint = 0;         // Cloud::fingerprint() of the cloud it belongs to
  std::vector<std::pair<std::string, double>> stage_seconds;  // where the time went
};

}  // namespace ps::param
