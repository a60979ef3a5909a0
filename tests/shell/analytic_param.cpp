#include "tests/shell/analytic_param.h"

#include <cmath>

#include "core/pointcloud/shapes.h"

namespace ps::shell::testing {

namespace {

constexpr double kPi = 3.14159265358979323846;

param::Patch patch_with(const Vec2& lo, const Vec2& hi, const char* kind) {
  param::Patch p;
  p.domain = Eigen::AlignedBox2d(lo, hi);
  p.kind = kind;
  return p;
}

void finish(param::Parameterization& param, std::size_t n) {
  param.lambda.resize(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) param.patches[std::size_t(param.patch[i])].points.push_back(int(i));
}

}  // namespace

AnalyticShape plate(double width, double height, int n, unsigned seed) {
  AnalyticShape s;
  pointcloud::Cloud c = pointcloud::shapes::plate(width, height, {n, seed});
  s.param.boundaries = 1;
  s.param.patches.push_back(patch_with(Vec2(-width / 2, -height / 2), Vec2(width / 2, height / 2), "disk"));
  for (const Vec3& x : c.positions()) {
    s.param.theta.emplace_back(x.x(), x.y());
    s.param.patch.push_back(0);
  }
  finish(s.param, c.size());
  s.cloud = std::make_unique<pointcloud::Cloud>(std::move(c));
  s.surface = [](int, const Vec2& t) { return Vec3(t.x(), t.y(), 0); };
  return s;
}

std::vector<int> plate_edge(const pointcloud::Cloud& plate, double width, double height) {
  std::vector<int> edge;
  for (std::size_t i = 0; i < plate.size(); ++i) {
    const Vec3& x = plate.position(i);
    if (std::abs(std::abs(x.x()) - width / 2) < 1e-9 || std::abs(std::abs(x.y()) - height / 2) < 1e-9)
      edge.push_back(int(i));
  }
  return edge;
}

AnalyticShape cylindrical_panel(double radius, double length, double angle_deg, int n, unsigned seed) {
  AnalyticShape s;
  pointcloud::Cloud c = pointcloud::shapes::cylindrical_panel(radius, length, angle_deg, {n, seed});
  const double half = 0.5 * angle_deg * kPi / 180;
  s.param.boundaries = 1;
  s.param.patches.push_back(
      patch_with(Vec2(-length / 2, -radius * half), Vec2(length / 2, radius * half), "disk"));
  for (const Vec3& x : c.positions()) {
    s.param.theta.emplace_back(x.x(), radius * std::atan2(x.y(), x.z()));
    s.param.patch.push_back(0);
  }
  finish(s.param, c.size());
  s.cloud = std::make_unique<pointcloud::Cloud>(std::move(c));
  s.surface = [radius](int, const Vec2& t) {
    const double phi = t.y() / radius;
    return Vec3(t.x(), radius * std::sin(phi), radius * std::cos(phi));
  };
  return s;
}

AnalyticShape open_cylinder(double radius, double length, int n, unsigned seed) {
  pointcloud::Cloud c = pointcloud::shapes::cylinder(radius, length, {n, seed});
  return open_cylinder(radius, length, c.positions(), c.normals());
}

AnalyticShape open_cylinder(double radius, double length, Points points, Points normals) {
  AnalyticShape s;
  const double period = 2 * kPi * radius;
  s.param.boundaries = 2;
  s.param.forms = 1;
  s.param.patches.push_back(patch_with(Vec2(0, -length / 2), Vec2(period, length / 2), "cylinder"));
  param::Seam seam;
  seam.patch_a = 0;
  seam.side_a = 1;   // θ1 max ...
  seam.patch_b = 0;
  seam.side_b = 0;   // ... glued to θ1 min
  seam.translation = Vec2(-period, 0);
  seam.from = -length / 2;
  seam.to = length / 2;
  s.param.seams.push_back(seam);
  for (const Vec3& x : points) {
    double phi = std::atan2(x.y(), x.x());
    if (phi < 0) phi += 2 * kPi;
    s.param.theta.emplace_back(radius * phi, x.z());
    s.param.patch.push_back(0);
  }
  finish(s.param, points.size());
  s.cloud = std::make_unique<pointcloud::Cloud>(std::move(points), std::move(normals));
  s.surface = [radius](int, const Vec2& t) {
    const double phi = t.x() / radius;
    return Vec3(radius * std::cos(phi), radius * std::sin(phi), t.y());
  };
  return s;
}

AnalyticShape exp_sector(double a, double b, int n, unsigned seed) {
  AnalyticShape s;
  // Sample uniformly in θ (a plate of the parameter rectangle), then map.
  pointcloud::Cloud base = pointcloud::shapes::plate(a, b, {n, seed});
  Points x, normals;
  s.param.boundaries = 1;
  s.param.patches.push_back(patch_with(Vec2(0, 0), Vec2(a, b), "disk"));
  for (const Vec3& q : base.positions()) {
    const Vec2 t(std::clamp(q.x() + a / 2, 0.0, a), std::clamp(q.y() + b / 2, 0.0, b));
    s.param.theta.push_back(t);
    s.param.patch.push_back(0);
    s.param.lambda.push_back(std::exp(t.x()));
    x.emplace_back(std::exp(t.x()) * std::cos(t.y()), std::exp(t.x()) * std::sin(t.y()), 0);
    normals.emplace_back(0, 0, 1);
  }
  for (std::size_t i = 0; i < x.size(); ++i) s.param.patches[0].points.push_back(int(i));
  s.cloud = std::make_unique<pointcloud::Cloud>(std::move(x), std::move(normals));
  s.surface = [](int, const Vec2& t) {
    return Vec3(std::exp(t.x()) * std::cos(t.y()), std::exp(t.x()) * std::sin(t.y()), 0);
  };
  return s;
}

AnalyticShape two_patch_plate(int n, bool reflect, unsigned seed) {
  AnalyticShape s;
  pointcloud::Cloud base = pointcloud::shapes::plate(2, 1, {n, seed});
  Points x, normals;
  s.param.boundaries = 1;
  s.param.patches.push_back(patch_with(Vec2(0, 0), Vec2(1, 1), "disk"));
  param::Seam seam;
  seam.patch_a = 0;
  seam.side_a = 1;
  seam.patch_b = 1;
  seam.from = 0;
  seam.to = 1;
  if (reflect) {
    s.param.patches.push_back(patch_with(Vec2(4, 0), Vec2(5, 1), "disk"));
    seam.side_b = 1;
    seam.rotation = -Eigen::Matrix2d::Identity();
    seam.translation = Vec2(6, 1);
  } else {
    s.param.patches.push_back(patch_with(Vec2(5, 0), Vec2(6, 1), "disk"));
    seam.side_b = 0;
    seam.translation = Vec2(4, 0);
  }
  s.param.seams.push_back(seam);
  for (const Vec3& q : base.positions()) {
    const Vec2 p(std::clamp(q.x() + 1, 0.0, 2.0), std::clamp(q.y() + 0.5, 0.0, 1.0));
    if (p.x() <= 1) {
      s.param.theta.push_back(p);
      s.param.patch.push_back(0);
    } else {
      s.param.theta.push_back(seam.rotation * p + seam.translation);
      s.param.patch.push_back(1);
    }
    x.emplace_back(p.x(), p.y(), 0);
    normals.emplace_back(0, 0, 1);
  }
  finish(s.param, x.size());
  s.cloud = std::make_unique<pointcloud::Cloud>(std::move(x), std::move(normals));
  const param::Seam sm = seam;
  s.surface = [sm](int patch, const Vec2& t) {
    const Vec2 p = patch == 0 ? t : Vec2(sm.rotation.transpose() * (t - sm.translation));
    return Vec3(p.x(), p.y(), 0);
  };
  return s;
}

AnalyticShape torus(double R, double r, int n, unsigned seed) {
  AnalyticShape s;
  pointcloud::Cloud c = pointcloud::shapes::torus(R, r, {n, seed});
  const double q = std::sqrt(R * R - r * r);
  const double W = 2 * kPi * r / q;
  const double k = std::sqrt((R - r) / (R + r));
  s.param.genus = 1;
  s.param.forms = 2;
  s.param.patches.push_back(patch_with(Vec2(0, -W / 2), Vec2(2 * kPi, W / 2), "torus"));
  param::Seam a;
  a.side_a = 1;
  a.side_b = 0;
  a.translation = Vec2(-2 * kPi, 0);
  a.from = -W / 2;
  a.to = W / 2;
  param::Seam b;
  b.side_a = 3;
  b.side_b = 2;
  b.translation = Vec2(0, -W);
  b.from = 0;
  b.to = 2 * kPi;
  s.param.seams = {a, b};
  for (const Vec3& x : c.positions()) {
    double u = std::atan2(x.y(), x.x());
    if (u < 0) u += 2 * kPi;
    const double v = std::atan2(x.z(), std::hypot(x.x(), x.y()) - R);
    const double w = 2 * r / q * std::atan(k * std::tan(v / 2));
    s.param.theta.emplace_back(u, std::clamp(w, -W / 2, W / 2));
    s.param.patch.push_back(0);
    s.param.lambda.push_back(R + r * std::cos(v));
  }
  for (std::size_t i = 0; i < c.size(); ++i) s.param.patches[0].points.push_back(int(i));
  s.cloud = std::make_unique<pointcloud::Cloud>(std::move(c));
  s.surface = [R, r, q, k](int, const Vec2& t) {
    const double v = 2 * std::atan(std::tan(t.y() * q / (2 * r)) / k);
    return Vec3((R + r * std::cos(v)) * std::cos(t.x()), (R + r * std::cos(v)) * std::sin(t.x()), r * std::sin(v));
  };
  return s;
}

}  // namespace ps::shell::testing
