#include "core/pointcloud/normals.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <tuple>

#include "core/common/error.h"
#include "core/common/log.h"

namespace ps::pointcloud {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Item = std::tuple<Point, Vector, int>;
}  // namespace

Points estimate_normals(const Points& points, const NormalOptions& options) {
  require(options.k >= 3, "normal estimation needs k >= 3 neighbours (got " + std::to_string(options.k) + ")");
  require(points.size() > std::size_t(options.k),
          "a cloud of " + std::to_string(points.size()) + " points is too small to estimate normals with k = " +
              std::to_string(options.k));
  require(options.method == "pca" || options.method == "jet",
          "invalid normal method '" + options.method + "', expected one of: pca, jet");

  std::vector<Item> items;
  items.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    items.emplace_back(Point(points[i].x(), points[i].y(), points[i].z()), Vector(0, 0, 0), int(i));

  auto params = CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Item>())
                    .normal_map(CGAL::Nth_of_tuple_property_map<1, Item>());
  if (options.method == "pca")
    CGAL::pca_estimate_normals<CGAL::Sequential_tag>(items, unsigned(options.k), params);
  else
    CGAL::jet_estimate_normals<CGAL::Sequential_tag>(items, unsigned(options.k), params);

  // Orientation by MST propagation; points it cannot reach are moved to the end of the range.
  auto unoriented = CGAL::mst_orient_normals(items, unsigned(options.k), params);
  std::size_t missing = std::size_t(std::distance(unoriented, items.end()));
  if (missing)
    log::warn(std::to_string(missing) + " of " + std::to_string(points.size()) +
              " normals could not be oriented consistently (the cloud has separate pieces at k = " +
              std::to_string(options.k) + "; try a larger k)");

  Points normals(points.size());
  for (const Item& it : items) {
    const Vector& v = std::get<1>(it);
    Vec3 n(v.x(), v.y(), v.z());
    double len = n.norm();
    require(len > 0 && std::isfinite(len), "normal estimation failed: degenerate neighbourhood (all neighbours "
                                           "collinear or coincident); try a larger k");
    normals[std::size_t(std::get<2>(it))] = n / len;
  }
  return normals;
}

}  // namespace ps::pointcloud
