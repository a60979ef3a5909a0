#pragma once
// Generated point-sampled surfaces with analytic normals: near-uniform (blue-noise) sampling with exactly
// n points and a seed. Open shapes carry their boundary curves sampled at the same spacing, so that
// boundary conditions of shells sit on real edge points. Scan-like variants (i.i.d. random points, graded
// density, Gaussian noise) test the pipeline on samplings it was not tuned on.
#include <cstdint>

#include "core/pointcloud/cloud.h"

namespace ps::pointcloud::shapes {

struct Sampling {
  enum class Distribution { blue_noise, random };
  int n = 5000;
  std::uint64_t seed = 1;
  // blue_noise: sample elimination (near-uniform); random: i.i.d. points, uniform by area (or by `grading`).
  Distribution distribution = Distribution::blue_noise;
  // Density ratio from the low-x end to the high-x end of the shape, linear in x (random sampling only).
  double grading = 1;
  // Standard deviation of the Gaussian noise added to every coordinate, in mean nearest-neighbour spacings
  // of the clean sample. With noise the cloud carries no normals (they are estimated, as for a scan).
  double noise = 0;
};

// Centred at the origin.
Cloud sphere(double radius, const Sampling& s);
// Axis z: ((R + r cos v) cos u, (R + r cos v) sin u, r sin v).
Cloud torus(double R, double r, const Sampling& s);
// Axis z, z in [-length/2, length/2], open ends (2 boundary loops).
Cloud cylinder(double radius, double length, const Sampling& s);
// In the plane z = 0, x in [-width/2, width/2], y in [-height/2, height/2] (1 boundary loop).
Cloud plate(double width, double height, const Sampling& s);
// Upper hemisphere z >= 0; hole_deg > 0 removes a cap of that half-angle around the +z pole (2 loops).
Cloud hemisphere(double radius, double hole_deg, const Sampling& s);
// Axis x, x in [-length/2, length/2]; points (x, R sin φ, R cos φ) for |φ| <= angle_deg / 2 (the
// Scordelis–Lo roof is radius 25, length 50, angle 80).
Cloud cylindrical_panel(double radius, double length, double angle_deg, const Sampling& s);
// Closed genus-2 surface: the smooth union of two tori (major R, minor r) side by side along x, their
// centres 2R + r apart so the tubes fuse in a neck at x = 0.
Cloud double_torus(double R, double r, const Sampling& s);

}  // namespace ps::pointcloud::shapes
