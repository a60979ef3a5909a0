#pragma once
// Conformal maps of the genus-0 clouds with one or two boundaries onto rectangles (paper §3.2 step 4:
// "Integrate (ω1, ω2) on each component and then map it to a rectangle").
//
// Disk (one boundary, plates and roof panels): the boundary is split into four arcs at `corners` (the
// first given corner is the origin; starting one corner later swaps the roles of the sides); θ1 is
// harmonic with θ1 = 0 on arc 3 and 1 on arc 1 (Neumann on arcs 0 and 2), θ2 likewise between arcs 0
// and 2. Their Dirichlet energies E1 = H/W and E2 = W/H give the conformal modulus without integrating
// (θ2 = √(E1/E2)·f2); the ratio cancels the umbrella operator's arbitrary energy scale, and E1·E2 = 1 is a
// free check reported with --verbose.
// Annulus / open cylinder (two boundaries): θ1 = f, harmonic from 0 on the first loop to 1 on the second
// (eq. 1, the single form of b - 1 = 1); θ2 = ∫ *∇f, multivalued with period P = ∮ *∇f around the tube,
// found by least-squares integration (integrate.h) with the cut placed where a spanning-tree integral
// disagrees by a period; θ2 is then sliced at an iso-θ2 line (an integral curve of ω1 from boundary to
// boundary), which is the seam.
#include <vector>

#include "core/param/chart.h"
#include "core/param/harmonic.h"
#include "core/param/laplacian.h"
#include "core/param/operators.h"

namespace ps::param {

// Four corners on the boundary loop: the four sharpest turns if they are clearly corners (each turning more
// than 30°, together most of a full turn), found at a look-ahead short enough for rectangles up to about
// 30:1; otherwise four points at equal arc length starting from the sharpest one. In loop order.
std::vector<int> automatic_corners(const pointcloud::Cloud& cloud, const std::vector<int>& loop);

Chart disk_to_rectangle(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                        const std::vector<int>& loop, std::vector<int> corners, const HarmonicOptions& solver);

Chart annulus_to_rectangle(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                           const std::vector<int>& loop0, const std::vector<int>& loop1, const HarmonicOptions& solver,
                           const std::string& integration = "least_squares");

}  // namespace ps::param
