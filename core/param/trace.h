#pragma once
// Integral curves of a tangent vector field on the point cloud (paper §3.3, "Tracing integral curves"):
// from the current point step a fixed distance along the field in the tangent plane, then project the
// new point back onto the point-sampled surface with the MLS projection operator. The field is known at
// the cloud points; between them it is the Gaussian-weighted mean of the neighbours' vectors, projected
// onto the tangent plane of the MLS surface. Steps use the midpoint rule on the unit field direction, so
// the curve is parameterized by arc length and does not stall where the field is weak.
#include <vector>

#include "core/common/types.h"
#include "core/pointcloud/mls_projection.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

// The field at a surface point x with normal n: Gaussian-weighted (width: the cloud spacing) mean of the k
// nearest cloud points' vectors, projected onto the tangent plane of n.
Vec3 interpolate_field(const pointcloud::Cloud& cloud, const std::vector<Vec3>& field, const Vec3& x,
                       const Vec3& n, int k);

struct TraceOptions {
  double step = 0.5;               // step length, in units of the cloud spacing
  int max_steps = 100000;
  double max_length = 0;           // model units; 0 = no limit besides max_steps
  double return_radius = 1.0;      // spacing units: the curve closes when it comes back this near its start
  double min_return_length = 10;   // spacing units travelled before a return counts
  bool stop_at_boundary = true;    // stop when the nearest cloud point is a boundary point
  int k = 8;                       // neighbours for interpolating the field
  pointcloud::MlsOptions mls;
};

enum class TraceEnd { target, boundary, returned, vanished, max_steps };
const char* to_string(TraceEnd end);

struct Curve {
  Points points;                 // on the MLS surface, the start first
  std::vector<int> nearest;      // nearest cloud point of each curve point
  TraceEnd end = TraceEnd::max_steps;
  int end_point = -1;            // the cloud point where it stopped (a target, boundary or sink point)
  double length = 0;
};

class FieldTracer {
 public:
  // field: one tangent vector per cloud point. Keeps references to the cloud and the field.
  FieldTracer(const pointcloud::Cloud& cloud, const std::vector<Vec3>& field, TraceOptions options = {});

  // The interpolated field at a surface point (tangent to `normal`), not normalized.
  Vec3 field_at(const Vec3& position, const Vec3& normal) const;
  // Traces from `start` (projected first) along sign · field. Stops at a cloud point flagged in
  // `target` (if given), at the boundary, on returning to the start, where the field vanishes or turns
  // back on itself (a sink), or after the step/length limit.
  Curve trace(const Vec3& start, double sign, const std::vector<char>* target = nullptr) const;

  const pointcloud::MlsProjector& projector() const { return mls_; }
  double step_length() const { return h_; }

 private:
  const pointcloud::Cloud& cloud_;
  const std::vector<Vec3>& field_;
  TraceOptions options_;
  pointcloud::MlsProjector mls_;
  double spacing_ = 0, h_ = 0;
};

}  // namespace ps::param
