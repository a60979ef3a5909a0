#pragma once
// The global conformal parameterization of a point cloud (paper §3): the entry point the Lua binding and
// the later stages call. Stages, each timed (ps::log::ScopedTimer; --verbose prints them, `seconds` and
// `stage_seconds` keep them):
//   1. Laplacian ("robust" | "umbrella") and the least-squares gradient stencils;
//   2. topology: boundary loops (point-cloud stage), genus from the fair Morse function;
//   3. the 2g + b - 1 basis forms (harmonic functions of eq. 1 on Dirichlet sets / across cuts);
//   4. their combination, the zeros, the integration to (θ1, θ2), the rectangle / fundamental domain;
//   5. conformal factor λ and distortion σ1/σ2 from per-point least-squares Jacobians.
// Supported here: disk (g = 0, b = 1) → rectangle; annulus / open cylinder (g = 0, b = 2) → rectangle with
// θ2 periodic (one seam); torus (g = 1, b = 0) → fundamental parallelogram (two seams); closed genus g >= 2
// → cylinders sliced into rectangles with a seam table (core/param/patches.h). Other topologies are an
// explicit error naming what was found.
#include <string>
#include <vector>

#include "core/param/cut.h"
#include "core/param/harmonic.h"
#include "core/param/parameterization.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

struct ParamOptions {
  std::string laplacian = "robust";   // | "umbrella" (the paper's operator, baseline)
  int k = 30;                         // neighbours of the Laplacian
  int gradient_k = 24;                // neighbours of the quadratic least-squares gradients and Jacobians
  std::vector<int> corners;           // disk: 4 boundary point indices (0-based); empty: automatic
  std::vector<double> combine;        // coefficients of ω1 in the basis forms; empty: automatic
  std::string integration = "least_squares";  // | "tree" (the paper's path sum along a spanning tree)
  HarmonicOptions solver;             // "cholmod" (default) | "bicgstab"
  // Homology cuts to use instead of computing them from the fair Morse function (a user who knows the
  // loops, or a test with analytic cuts). 2g of them, in pairs (a_k, b_k).
  std::vector<Cut> cuts;
  // The genus, when the user knows it and detection fails on a difficult scan (-1: find it, the default).
  // Only 0 can be given for a cloud with boundaries; a closed surface always goes through the homology basis.
  int genus = -1;
  // Where the genus and the homology loops are found: "landmarks" (default: on a blue-noise subsample,
  // carried over to every point; core/param/landmarks.h; when that fails, the Morse function on every point)
  // | "morse" (the fair Morse function on every point only).
  std::string topology = "landmarks";
  // "auto" (default): a cloud whose points lie off their MLS surface by more than 2 % of the spacing
  // (scanner noise) is parameterized on its points projected onto that surface, twice (core/param/denoise.h);
  // "mls": always; "none": never.
  std::string denoise = "auto";
};

// Throws ps::Error (never a silent wrong map) for: too few points for k, a cloud that falls apart into
// pieces, a topology not supported, a singular system (non-manifold sampling), bad corners/combine.
Parameterization parameterize(const pointcloud::Cloud& cloud, const ParamOptions& options);
// With the default options (an overload, not a default argument: the options' temporary at every call site
// tripped GCC 12's -Wmaybe-uninitialized on its strings).
Parameterization parameterize(const pointcloud::Cloud& cloud);

// Modulus of a genus-1 parameterization from its periods: τ = (short period)/(long period), Im τ > 0.
std::array<double, 2> torus_modulus(const Parameterization& p);

}  // namespace ps::param
