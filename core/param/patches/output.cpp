// The decomposition written into the Parameterization, θ scaled by σ (mean λ = 1).
#include <algorithm>
#include <string>
#include <utility>

#include "core/common/log.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

void write_patches(const CutInput& in, const Pieces& pc, const Rectangles& r, const std::vector<double>& period,
                   const std::vector<Vec2>& offset, const MapQuality& q, double sigma, std::vector<Seam> seams,
                   Parameterization& out) {
  const std::size_t n = in.cloud.size(), np_ = std::size_t(pc.count);
  const Points& x = in.cloud.positions();
  const double h = in.cloud.spacing();
  const std::vector<int>& label = pc.label;
  std::vector<Vec2> theta = r.theta;
  for (std::size_t i = 0; i < n; ++i) theta[i] += offset[std::size_t(label[i])];
  for (Seam& s : seams) {
    const Vec2 oa = offset[std::size_t(s.patch_a)], ob = offset[std::size_t(s.patch_b)];
    s.translation += ob - oa;  // θ_b + o_b = (θ_a + o_a) + t + o_b − o_a
    const double along = s.side_a >= 2 ? oa.x() : oa.y();
    s.from += along;
    s.to += along;
  }
  // λ → ∞ at a zero (ds = λ|dθ|, |dθ| = |ω| ds); the least-squares Jacobian within a few spacings of it
  // measures the stencil, not the map (the same points are left out of the distortion). Capped there at
  // the largest λ on the ring just outside: the shell's quadtree refines by the largest λ of a bin, and the
  // zero's own estimate (25 × the typical λ on the 10,000-point double torus) refined its cell below the
  // points' spacing in θ: at 1,600 nodes a node there had one cloud point in its support, with weight zero
  // ("node 195 influences no cloud point").
  std::vector<double> lambda = q.lambda;
  for (int z : in.zero_points) {
    const Vec3& at = x[std::size_t(z)];
    double cap = 0;
    for (int i : in.cloud.tree().radius(at, 4.5 * h))
      if ((x[std::size_t(i)] - at).norm() >= 3 * h) cap = std::max(cap, q.lambda[std::size_t(i)]);
    if (cap > 0)
      for (int i : in.cloud.tree().radius(at, 3 * h)) lambda[std::size_t(i)] = std::min(lambda[std::size_t(i)], cap);
  }
  out.theta.resize(n);
  out.patch = label;
  out.lambda.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.theta[i] = sigma * theta[i];
    out.lambda[i] = lambda[i] / sigma;
  }
  out.distortion = q.distortion;
  out.distortion_mean = q.mean;
  out.distortion_p95 = q.p95;
  out.distortion_max = q.max;
  out.patches.assign(np_, Patch{});
  for (int k = 0; k < pc.count; ++k) {
    Patch& p = out.patches[std::size_t(k)];
    p.kind = "cylinder";
    const Vec2 o = offset[std::size_t(k)];
    p.domain = Eigen::AlignedBox2d(sigma * (o + Vec2(r.start[std::size_t(k)], r.bottom[std::size_t(k)])),
                                   sigma * (o + Vec2(r.start[std::size_t(k)] + period[std::size_t(k)], r.top[std::size_t(k)])));
  }
  for (std::size_t i = 0; i < n; ++i) out.patches[std::size_t(label[i])].points.push_back(int(i));
  for (Seam& s : seams) {
    s.translation *= sigma;
    s.from *= sigma;
    s.to *= sigma;
  }
  out.seams = std::move(seams);
  out.zeros = in.zero_points;
  out.omega1.resize(n);
  out.omega2.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.omega1[i] = sigma * in.form.w1[i], out.omega2[i] = sigma * in.form.w2[i];
}

}  // namespace ps::param::patches
