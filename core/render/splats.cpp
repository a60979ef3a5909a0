#include "core/render/splats.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/common/error.h"
#include "core/pointcloud/knn.h"

namespace ps::render {

namespace {

// FNV-1a over the coordinates' bytes: identifies a point set for the cache below.
std::uint64_t fingerprint(const Points& points) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& p : points) {
    const auto* b = reinterpret_cast<const unsigned char*>(p.data());
    for (std::size_t i = 0; i < sizeof(double) * 3; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  return h;
}

struct CachedDistances {
  std::uint64_t hash = 0;
  std::size_t n = 0;
  int k = 0;
  std::vector<double> d;
};

}  // namespace

std::vector<double> kth_neighbour_distance(const Points& points, int k) {
  const std::size_t n = points.size();
  if (n < 2) return std::vector<double>(n, 0.0);
  k = std::max(1, std::min<int>(k, int(n) - 1));
  // The same points are often drawn several times (views, fields, frames of a static object): the last
  // result is kept. A deforming shell changes the positions and so the fingerprint.
  static std::mutex mutex;
  static CachedDistances cache;
  std::uint64_t hash = fingerprint(points);
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (cache.hash == hash && cache.n == n && cache.k == k) return cache.d;
  }
  // The k-th column of the cloud's neighbour table (core/pointcloud/knn: tree-ordered, threaded queries).
  pointcloud::Neighbours nb = pointcloud::compute_neighbours(pointcloud::KdTree(points), points, k);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = nb.dist_of(i)[k - 1];
  std::lock_guard<std::mutex> lock(mutex);
  cache = {hash, n, k, out};
  return out;
}

std::vector<int> nearest_neighbours(const Points& points, int k) {
  const std::size_t n = points.size();
  k = std::max(0, std::min<int>(k, int(n) - 1));
  if (k == 0) return std::vector<int>(n * std::size_t(k), -1);
  return pointcloud::compute_neighbours(pointcloud::KdTree(points), points, k).index;
}

vtkSmartPointer<vtkPolyData> make_splats(const Points& points, const Points& normals, const std::vector<double>& radii,
                                         const std::vector<Rgb>& colors, const Vec3& fallback_normal, int sides) {
  const std::size_t n = points.size();
  require(normals.empty() || normals.size() == n, "render: normals and positions differ in number");
  require(radii.size() == n && colors.size() == n, "render: splat radii/colours differ in number from the points");
  require(sides >= 3 && sides <= 32, "render: splat polygons need 3 to 32 sides");
  const int kSides = sides;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(vtkIdType(n * kSides));
  auto nrm = vtkSmartPointer<vtkFloatArray>::New();
  nrm->SetName("Normals");
  nrm->SetNumberOfComponents(3);
  nrm->SetNumberOfTuples(vtkIdType(n * kSides));
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetName("Colors");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(vtkIdType(n * kSides));
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(vtkIdType(n + 1));
  conn->SetNumberOfValues(vtkIdType(n * kSides));
  std::vector<double> cs(static_cast<std::size_t>(kSides)), sn(static_cast<std::size_t>(kSides));
  for (int s = 0; s < kSides; ++s) cs[std::size_t(s)] = std::cos(2 * M_PI * s / kSides), sn[std::size_t(s)] = std::sin(2 * M_PI * s / kSides);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 nn = normals.empty() ? fallback_normal : normals[i];
    double len = nn.norm();
    nn = len > 0 && std::isfinite(len) ? Vec3(nn / len) : fallback_normal;
    // Tangent frame completing the normal (any frame: the hexagon's rotation does not matter).
    Vec3 a = std::abs(nn.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    Vec3 t1 = nn.cross(a).normalized(), t2 = nn.cross(t1);
    unsigned char c[3];
    for (int k = 0; k < 3; ++k) c[k] = (unsigned char)std::lround(255 * std::clamp(colors[i][k], 0.0, 1.0));
    offsets->SetValue(vtkIdType(i), vtkIdType(i * kSides));
    for (int s = 0; s < kSides; ++s) {
      vtkIdType id = vtkIdType(i * kSides + s);
      Vec3 q = points[i] + radii[i] * (cs[std::size_t(s)] * t1 + sn[std::size_t(s)] * t2);
      pts->SetPoint(id, q.data());
      nrm->SetTuple3(id, nn.x(), nn.y(), nn.z());
      rgb->SetTypedTuple(id, c);
      conn->SetValue(id, id);
    }
  }
  offsets->SetValue(vtkIdType(n), vtkIdType(n * kSides));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, conn);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetPolys(polys);
  poly->GetPointData()->SetNormals(nrm);
  poly->GetPointData()->SetScalars(rgb);
  return poly;
}

}  // namespace ps::render
