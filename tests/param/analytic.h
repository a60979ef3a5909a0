#pragma once
// Analytic helpers for the parameterization tests: cuts whose position is known exactly.
#include <cmath>

#include "core/param/cut.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::analytic {

// The torus of revolution about z cut along the meridian half-plane {y = 0, x > 0}: side +1 for y >= 0,
// -1 for y < 0 inside a band |y| < band (x > 0). The unit-period harmonic function then goes once around
// the axis: f ≈ u/2π (u the angle about z, increasing from τ⁻ ... ) and its Dirichlet energy is τ.
inline Cut meridian_cut(const pointcloud::Cloud& c, double band) {
  Cut cut;
  cut.band = band;
  cut.side.assign(c.size(), 0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& p = c.position(i);
    if (p.x() > 0 && std::abs(p.y()) < band) cut.side[i] = p.y() >= 0 ? 1 : -1;
  }
  return cut;
}

// The longitude cut of the same torus: the half-space z = 0 outside (ρ > R), band |z| < band.
inline Cut longitude_cut(const pointcloud::Cloud& c, double R, double band) {
  Cut cut;
  cut.band = band;
  cut.side.assign(c.size(), 0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vec3& p = c.position(i);
    if (std::hypot(p.x(), p.y()) > R && std::abs(p.z()) < band) cut.side[i] = p.z() >= 0 ? 1 : -1;
  }
  return cut;
}

}  // namespace ps::param::analytic
