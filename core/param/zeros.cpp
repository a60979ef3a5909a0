#include "core/param/zeros.h"

#include <sstream>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

ZeroPoints find_zeros(const pointcloud::Cloud& cloud, const Points& omega1, int expected, const IndexOptions& options) {
  log::ScopedTimer timer("zero points");
  const std::size_t n = cloud.size();
  require(omega1.size() == n, "zeros: the 1-form has " + std::to_string(omega1.size()) + " vectors for " +
                                  std::to_string(n) + " points");
  const Points& x = cloud.positions();
  auto changes = sign_changes(cloud, options.k, [&](int p, int q) {
    return 0.5 * (omega1[std::size_t(p)] + omega1[std::size_t(q)]).dot(x[std::size_t(q)] - x[std::size_t(p)]);
  });
  // The boundary cuts the stencils and the rings.
  const auto& is_boundary = cloud.boundaries().is_boundary;
  std::vector<char> excluded(n, 0), singular(n, 0);
  const double reach = (options.ring_inner + options.ring_width + 1) * cloud.spacing();
  for (std::size_t i = 0; i < n; ++i)
    if (is_boundary[i]) {
      singular[i] = 1;
      for (int q : cloud.tree().radius(x[i], reach)) excluded[std::size_t(q)] = 1;
    }
  auto found = find_indexed_points(cloud, omega1, changes, excluded, singular, options);

  ZeroPoints z;
  std::ostringstream list;
  list.precision(4);
  for (const auto& c : found) {
    if (c.touches_singular) {
      ++z.unresolved;
      continue;
    }
    const Vec3& p = x[std::size_t(c.point)];
    if (c.index > 0)
      throw Error("zeros: the 1-form has a source or sink (index +" + std::to_string(c.index) + ") at (" +
                  std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                  "): it is not harmonic there (a holomorphic 1-form has only zeros of negative index); "
                  "the cloud is too noisy or sparse for the operator: try more neighbours or resample");
    z.zeros.push_back({c.point, -c.index, c.reliable});
    z.count += -c.index;
    list << " (" << p.x() << ", " << p.y() << ", " << p.z() << ") ×" << -c.index;
  }
  // Sign changes of ω1 · ν along each boundary loop (ν the outward conormal from the loop's order), on the
  // values averaged over 5 consecutive loop points (the one-sided boundary stencils are noisy).
  const Points& nrm = cloud.normals();
  for (const auto& loop : cloud.boundaries().loops) {
    const std::size_t m = loop.size();
    if (m < 8) continue;
    std::vector<double> v(m), smooth(m, 0.0);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = std::size_t(loop[k]);
      const Vec3 t = x[std::size_t(loop[(k + 1) % m])] - x[std::size_t(loop[(k + m - 1) % m])];
      const Vec3 nu = t.cross(nrm[i]);
      v[k] = nu.norm() > 0 ? omega1[i].dot(nu.normalized()) : 0.0;
    }
    for (std::size_t k = 0; k < m; ++k)
      for (int d = -2; d <= 2; ++d) smooth[k] += v[(k + m + std::size_t(d + int(m))) % m];
    for (std::size_t k = 0; k < m; ++k)
      if ((smooth[k] > 0) != (smooth[(k + 1) % m] > 0)) {
        ++z.on_boundary;
        // The loop point nearer the zero crossing of the smoothed normal component.
        z.boundary_points.push_back(std::abs(smooth[k]) <= std::abs(smooth[(k + 1) % m]) ? loop[k] : loop[(k + 1) % m]);
      }
  }
  timer.set_extra(std::to_string(z.count) + " zeros, " + std::to_string(z.on_boundary) + " on the boundary");
  if (expected >= 0 && 2 * z.count + z.on_boundary != 2 * expected) {
    std::ostringstream s;
    s << "zeros: found " << z.count << " zero points of the holomorphic 1-form (with multiplicity)";
    if (z.count) s << " at" << list.str();
    if (z.on_boundary) s << " and " << z.on_boundary << " on the boundary (each counts one half)";
    if (z.unresolved) s << ", " << z.unresolved << " more candidates next to the boundary not resolved";
    s << "; the topology requires 2g - 2 + b = " << expected
      << ". The 1-form is inaccurate (try the robust Laplacian, more neighbours, or resample), or the topology "
         "found is wrong";
    throw Error(s.str());
  }
  return z;
}

}  // namespace ps::param
