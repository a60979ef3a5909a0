#include "core/param/trace.h"

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

const char* to_string(TraceEnd end) {
  switch (end) {
    case TraceEnd::target: return "target";
    case TraceEnd::boundary: return "boundary";
    case TraceEnd::returned: return "returned";
    case TraceEnd::vanished: return "vanished";
    case TraceEnd::max_steps: return "max_steps";
  }
  return "?";
}

FieldTracer::FieldTracer(const pointcloud::Cloud& cloud, const std::vector<Vec3>& field, TraceOptions options)
    : cloud_(cloud), field_(field), options_(options), mls_(cloud, options.mls) {
  require(field_.size() == cloud_.size(), "trace: the field has " + std::to_string(field_.size()) +
                                              " vectors for " + std::to_string(cloud_.size()) + " points");
  require(options_.step > 0, "trace: step must be positive");
  require(options_.k >= 1, "trace: k must be at least 1");
  spacing_ = cloud_.spacing();
  h_ = options_.step * spacing_;
}

Vec3 interpolate_field(const pointcloud::Cloud& cloud, const std::vector<Vec3>& field, const Vec3& x,
                       const Vec3& n, int k) {
  std::vector<double> d2;
  std::vector<int> nb = cloud.tree().knn(x, k, &d2);
  const double h = cloud.spacing();
  const double inv = 1.0 / (h * h);
  Vec3 v = Vec3::Zero();
  double wsum = 0;
  for (std::size_t j = 0; j < nb.size(); ++j) {
    double w = std::exp(-(d2[j] - d2[0]) * inv);
    const Vec3& f = field[std::size_t(nb[j])];
    v += w * (f - f.dot(n) * n);
    wsum += w;
  }
  return v / wsum;
}

Vec3 FieldTracer::field_at(const Vec3& x, const Vec3& n) const { return interpolate_field(cloud_, field_, x, n, options_.k); }

Curve FieldTracer::trace(const Vec3& start, double sign, const std::vector<char>* target) const {
  require(!target || target->size() == cloud_.size(), "trace: the target flags do not match the cloud");
  const auto& boundary = cloud_.boundaries().is_boundary;
  Curve c;
  pointcloud::MlsPoint p = mls_.project(start);
  c.points.push_back(p.position);
  c.nearest.push_back(p.nearest);
  const Vec3 x0 = p.position;
  const double return_r = options_.return_radius * spacing_;
  const double min_return = options_.min_return_length * spacing_;
  Vec3 prev_dir = Vec3::Zero();

  auto direction = [&](const pointcloud::MlsPoint& q) -> Vec3 {
    Vec3 v = sign * field_at(q.position, q.normal);
    double len = v.norm();
    return len > 0 ? Vec3(v / len) : Vec3::Zero();
  };

  for (int s = 0; s < options_.max_steps; ++s) {
    int here = p.nearest;
    if (target && (*target)[std::size_t(here)]) {
      c.end = TraceEnd::target;
      c.end_point = here;
      return c;
    }
    if (options_.stop_at_boundary && boundary[std::size_t(here)]) {
      c.end = TraceEnd::boundary;
      c.end_point = here;
      return c;
    }
    if (c.length > min_return && (p.position - x0).norm() < return_r) {
      c.end = TraceEnd::returned;
      c.end_point = here;
      return c;
    }
    if (options_.max_length > 0 && c.length >= options_.max_length) break;
    Vec3 d1 = direction(p);
    // A sink of the field (or a point where it vanishes): the direction reverses or is undefined.
    if (d1.isZero() || (s > 0 && d1.dot(prev_dir) < -0.5)) {
      c.end = TraceEnd::vanished;
      c.end_point = here;
      return c;
    }
    pointcloud::MlsPoint mid = mls_.project(p.position + 0.5 * h_ * d1);
    Vec3 d2 = direction(mid);
    if (d2.isZero() || d2.dot(d1) < 0) d2 = d1;
    pointcloud::MlsPoint next = mls_.project(p.position + h_ * d2);
    c.length += (next.position - p.position).norm();
    prev_dir = d2;
    p = next;
    c.points.push_back(p.position);
    c.nearest.push_back(p.nearest);
  }
  c.end = TraceEnd::max_steps;
  c.end_point = p.nearest;
  return c;
}

}  // namespace ps::param
