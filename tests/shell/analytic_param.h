#pragma once
// Analytic parameterizations of generated shapes, for testing the shell stage without the real
// parameterization (core/param): the exact conformal maps of a plate, a cylindrical panel, an open
// cylinder (one patch, a periodic seam), an annular sector under the exponential map (λ varies), and a
// plate split into two patches glued by a seam (translation or point reflection).
#include <functional>
#include <memory>
#include <vector>

#include "core/common/types.h"
#include "core/param/parameterization.h"
#include "core/pointcloud/cloud.h"

namespace ps::shell::testing {

struct AnalyticShape {
  std::unique_ptr<pointcloud::Cloud> cloud;
  param::Parameterization param;
  // The exact surface point at (patch, θ).
  std::function<Vec3(int, const Vec2&)> surface;
};

// z = 0, x ∈ [−w/2, w/2], y ∈ [−h/2, h/2]; θ = (x, y), λ = 1.
AnalyticShape plate(double width, double height, int n, unsigned seed = 1);
// The points of such a plate on its edge |x| = w/2 or |y| = h/2 (the generator samples the edge exactly).
std::vector<int> plate_edge(const pointcloud::Cloud& plate, double width, double height);
// Points (x, R sin φ, R cos φ), |φ| ≤ angle/2, x ∈ [−L/2, L/2]; θ = (x, Rφ), λ = 1.
AnalyticShape cylindrical_panel(double radius, double length, double angle_deg, int n, unsigned seed = 1);
// Axis z, z ∈ [−L/2, L/2]; θ = (Rφ, z), φ ∈ [0, 2π); seam: side θ1 max glued to side θ1 min.
AnalyticShape open_cylinder(double radius, double length, int n, unsigned seed = 1);
// The same map for given points on that cylinder (e.g. a cloud densified near point loads).
AnalyticShape open_cylinder(double radius, double length, Points points, Points normals = {});
// x + iy = exp(θ1 + iθ2), θ ∈ [0, a] × [0, b]: an annular sector, λ = e^θ1 (conformal, not isometric).
AnalyticShape exp_sector(double a, double b, int n, unsigned seed = 1);
// The plate [0, 2] × [0, 1] as two unit patches: patch 0 = [0, 1] × [0, 1] (θ = (x, y)); patch 1 has
// θ = offset + x − 1, y (reflect = false) or θ = offset − (x − 1, y) (reflect = true: a point reflection,
// seam rotation −I). Seam: patch 0 side θ1 max ↔ patch 1 side θ1 min (or max when reflected).
AnalyticShape two_patch_plate(int n, bool reflect, unsigned seed = 1);
// Torus of revolution (docs/param.md): θ = (u, w(v)), λ = R + r cos v, fundamental rectangle
// [0, 2π) × [−W/2, W/2), W = 2πr/√(R² − r²); two seams (θ1 max → min, θ2 max → min), four corners glued.
AnalyticShape torus(double R, double r, int n, unsigned seed = 1);

}  // namespace ps::shell::testing
