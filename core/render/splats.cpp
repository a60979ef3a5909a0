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

namespace {

// The part of the convex polygon `poly` where (v − m)·d ≤ 0 (Sutherland–Hodgman against one plane).
void clip_polygon(std::vector<Vec3>& poly, const Vec3& m, const Vec3& d, std::vector<Vec3>& scratch) {
  scratch.clear();
  const std::size_t c = poly.size();
  for (std::size_t a = 0; a < c; ++a) {
    const Vec3& p = poly[a];
    const Vec3& q = poly[(a + 1) % c];
    const double sp = (p - m).dot(d), sq = (q - m).dot(d);
    if (sp <= 0) scratch.push_back(p);
    if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) scratch.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  poly.swap(scratch);
}

}  // namespace

vtkSmartPointer<vtkPolyData> make_splats(const Points& points, const Points& normals, const std::vector<double>& radii,
                                         const std::vector<Rgb>& colors, const Vec3& fallback_normal, int sides,
                                         const SeamSides* seams) {
  const std::size_t n = points.size();
  require(normals.empty() || normals.size() == n, "render: normals and positions differ in number");
  require(radii.size() == n && colors.size() == n, "render: splat radii/colours differ in number from the points");
  require(sides >= 3 && sides <= 32, "render: splat polygons need 3 to 32 sides");
  require(!seams || seams->empty() || seams->begin.size() == n + 1, "render: seam pairs differ in number from the points");
  const bool clip = seams && !seams->empty();
  const int kSides = sides;
  std::vector<double> cs(static_cast<std::size_t>(kSides)), sn(static_cast<std::size_t>(kSides));
  for (int s = 0; s < kSides; ++s) cs[std::size_t(s)] = std::cos(2 * M_PI * s / kSides), sn[std::size_t(s)] = std::sin(2 * M_PI * s / kSides);
  // Written straight into VTK's arrays (a copy through buffers cost fresh pages: 10-40 us each on these VMs),
  // sized for the most vertices there can be: clipping a convex polygon at one plane adds at most one.
  const vtkIdType bound = vtkIdType(n) * kSides + vtkIdType(clip ? seams->across.size() : 0);
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(bound);
  auto nrm = vtkSmartPointer<vtkFloatArray>::New();
  nrm->SetName("Normals");
  nrm->SetNumberOfComponents(3);
  nrm->SetNumberOfTuples(bound);
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetName("Colors");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(bound);
  float* xyz = static_cast<float*>(pts->GetVoidPointer(0));
  float* nxyz = nrm->GetPointer(0);
  unsigned char* colour = rgb->GetPointer(0);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(vtkIdType(n + 1));
  vtkIdType m = 0;  // vertices written
  std::vector<Vec3> poly, scratch;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 nn = normals.empty() ? fallback_normal : normals[i];
    double len = nn.norm();
    nn = len > 0 && std::isfinite(len) ? Vec3(nn / len) : fallback_normal;
    // Tangent frame completing the normal (any frame: the hexagon's rotation does not matter).
    Vec3 a = std::abs(nn.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    Vec3 t1 = nn.cross(a).normalized(), t2 = nn.cross(t1);
    unsigned char c[3];
    for (int k = 0; k < 3; ++k) c[k] = (unsigned char)std::lround(255 * std::clamp(colors[i][k], 0.0, 1.0));
    poly.clear();
    for (int s = 0; s < kSides; ++s) poly.push_back(points[i] + radii[i] * (cs[std::size_t(s)] * t1 + sn[std::size_t(s)] * t2));
    if (clip)
      for (std::size_t q = seams->begin[i]; q < seams->begin[i + 1] && poly.size() >= 3; ++q) {
        const int j = seams->across[q];
        const Vec3 d = points[std::size_t(j)] - points[i];
        if (!(d.norm() > 1e-9 * radii[i])) continue;  // a coincident point: no bisector
        const double reach = seams->reach.empty() ? std::nan("") : seams->reach[q];
        if (!std::isnan(reach)) {
          // A crack: the face ends where the crack was, however far the other face has moved.
          clip_polygon(poly, points[i] + reach * d.normalized(), d, scratch);
          continue;
        }
        // Each side reaches 4 % of the pair's distance past the bisector: two polygons ending on one line in
        // slightly different planes leave pixel-wide cracks that show the background.
        clip_polygon(poly, 0.54 * points[std::size_t(j)] + 0.46 * points[i], d, scratch);
      }
    // The point itself is strictly on its own side of every bisector, so a clipped splat keeps an area
    // around it; fewer than 3 corners only for a degenerate radius: draw nothing.
    if (poly.size() < 3) poly.clear();
    offsets->SetValue(vtkIdType(i), m);
    for (const Vec3& q : poly) {
      for (int k = 0; k < 3; ++k) {
        xyz[3 * m + k] = float(q[k]);
        nxyz[3 * m + k] = float(nn[k]);
        colour[3 * m + k] = c[k];
      }
      ++m;
    }
  }
  offsets->SetValue(vtkIdType(n), m);
  if (m < bound) {
    pts->SetNumberOfPoints(m);
    nrm->SetNumberOfTuples(m);
    rgb->SetNumberOfTuples(m);
  }
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  conn->SetNumberOfValues(m);
  for (vtkIdType id = 0; id < m; ++id) conn->SetValue(id, id);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, conn);
  auto poly_data = vtkSmartPointer<vtkPolyData>::New();
  poly_data->SetPoints(pts);
  poly_data->SetPolys(polys);
  poly_data->GetPointData()->SetNormals(nrm);
  poly_data->GetPointData()->SetScalars(rgb);
  return poly_data;
}

std::vector<vtkIdType> splat_offsets(vtkPolyData* splats) {
  vtkDataArray* off = splats->GetPolys()->GetOffsetsArray();
  std::vector<vtkIdType> out(std::size_t(off->GetNumberOfTuples()));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = vtkIdType(off->GetComponent(vtkIdType(i), 0));
  return out;
}

}  // namespace ps::render
