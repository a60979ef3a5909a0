// Benchmark: pointshell's point-cloud
// parameterization against the mesh methods a user would pick instead, CGAL's Surface_mesh_parameterization
// LSCM (free border) and discrete conformal map (border fixed on a circle by arc length), on the same
// disk-topology model: a triangle mesh for CGAL, its vertices (no faces) for pointshell.
//
//   param_vs_cgal [mesh.off] [hole_radius]
//
// A closed mesh is opened first like the bottom hole of the paper's Fig. 4 bunny (scripts/lib/fig4.lua):
// every vertex within hole_radius × diagonal (default 0.08) of the lowest point (y up) is removed with its
// faces; the cloud is the remaining vertices, so both methods see exactly the same points. A mesh that
// already has one border is used as it is.
//
// Distortion σ1/σ2 (1 = conformal), two estimators applied to every method's UVs:
//   points: the per-point least-squares Jacobian of the UVs over the 24 nearest neighbours in the tangent
//           plane (ps::param::map_quality, what Param:distortion() reports), mean and 95th percentile;
//   faces:  the Jacobian of each triangle's affine map to its UVs, area-weighted mean and 95th percentile,
//           and the number of triangles whose UV orientation is flipped.
// Times are process CPU seconds (std::clock) and wall seconds of each method's call; pointshell's includes
// everything from the bare points (normals, kNN, boundary loop, Laplacian, gradients, genus, solves).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "core/common/error.h"
#include "core/param/chart.h"
#include "core/param/operators.h"
#include "core/param/parameterize.h"
#include "core/pointcloud/cloud.h"
#include "core/pointcloud/knn.h"

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point3 = Kernel::Point_3;
using Point2 = Kernel::Point_2;
using Mesh = CGAL::Surface_mesh<Point3>;
using VertexIndex = Mesh::Vertex_index;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Clock {
  double cpu0 = double(std::clock()) / CLOCKS_PER_SEC;
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu() const { return double(std::clock()) / CLOCKS_PER_SEC - cpu0; }
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); }
};

struct Stats {
  double mean = 0, p95 = 0;
};

// Weighted mean and weighted 95th percentile.
Stats weighted_stats(std::vector<std::pair<double, double>> v) {
  Stats s;
  if (v.empty()) return s;
  double sw = 0;
  for (const auto& [x, w] : v) s.mean += w * x, sw += w;
  s.mean /= sw;
  std::sort(v.begin(), v.end());
  double acc = 0;
  for (const auto& [x, w] : v) {
    acc += w;
    if (acc >= 0.95 * sw) {
      s.p95 = x;
      break;
    }
  }
  return s;
}

struct FaceQuality {
  Stats distortion;
  std::size_t flipped = 0;     // triangles whose UV orientation disagrees with the majority
  std::size_t degenerate = 0;  // triangles mapped to (numerically) zero area: left out of the statistics
};

// σ1/σ2 of each triangle's affine map (the 3-D triangle in its own plane → its UV triangle), weighted
// by the 3-D area. Vertex indices of `mesh` are 0..n-1, the index into uv.
FaceQuality face_quality(const Mesh& mesh, const std::vector<ps::Vec2>& uv) {
  std::vector<std::pair<double, double>> v;
  std::size_t positive = 0, negative = 0, degenerate = 0;
  for (auto f : mesh.faces()) {
    std::vector<std::size_t> c;
    for (auto vd : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) c.push_back(std::size_t(vd));
    if (c.size() != 3) continue;
    auto at = [&](std::size_t i) {
      const Point3& p = mesh.point(VertexIndex(typename Mesh::size_type(i)));
      return ps::Vec3(p.x(), p.y(), p.z());
    };
    const ps::Vec3 e1 = at(c[1]) - at(c[0]), e2 = at(c[2]) - at(c[0]);
    const ps::Vec3 n = e1.cross(e2);
    const double area = 0.5 * n.norm();
    if (!(area > 0)) continue;
    const ps::Vec3 u = e1.normalized(), w = n.normalized().cross(u);
    Eigen::Matrix2d X, D;
    X << e1.norm(), e2.dot(u), 0, e2.dot(w);
    D.col(0) = uv[c[1]] - uv[c[0]];
    D.col(1) = uv[c[2]] - uv[c[0]];
    const Eigen::Matrix2d J = D * X.inverse();
    const double det = J.determinant();
    (det >= 0 ? positive : negative) += 1;
    const double fro = J.squaredNorm(), ad = std::abs(det);
    const double disc = std::sqrt(std::max(0.0, fro * fro - 4 * ad * ad));
    const double s1 = std::sqrt(0.5 * (fro + disc)), s2 = s1 > 0 ? ad / s1 : 0;
    if (!(s2 > 1e-12 * s1)) {
      ++degenerate;
      continue;
    }
    v.emplace_back(s1 / s2, area);
  }
  FaceQuality q;
  q.degenerate = degenerate;
  q.distortion = weighted_stats(std::move(v));
  q.flipped = std::min(positive, negative);
  return q;
}

// The mesh opened like the bottom hole of scripts/lib/fig4.lua (a closed mesh), as a fresh Surface_mesh
// whose vertices are 0..n-1, keeping the largest connected component. Throws unless the result is a disk.
Mesh open_to_disk(const Mesh& in, double hole_fraction) {
  std::vector<Point3> pts;
  for (auto v : in.vertices()) pts.push_back(in.point(v));
  std::vector<std::vector<std::size_t>> faces;
  for (auto f : in.faces()) {
    std::vector<std::size_t> c;
    for (auto v : CGAL::vertices_around_face(in.halfedge(f), in)) c.push_back(std::size_t(v));
    faces.push_back(c);
  }
  const auto box = CGAL::bbox_3(pts.begin(), pts.end());
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  if (CGAL::is_closed(in)) {
    const Point3 target((box.xmin() + box.xmax()) / 2, box.ymin(), (box.zmin() + box.zmax()) / 2);
    std::size_t bottom = 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (CGAL::squared_distance(pts[i], target) < CGAL::squared_distance(pts[bottom], target)) bottom = i;
    const double r2 = CGAL::square(hole_fraction * diag);
    std::vector<std::vector<std::size_t>> kept;
    for (const auto& f : faces) {
      bool outside = true;
      for (std::size_t i : f) outside &= CGAL::squared_distance(pts[i], pts[bottom]) > r2;
      if (outside) kept.push_back(f);
    }
    faces.swap(kept);
  }
  // Drop unreferenced vertices, renumber.
  std::vector<long> renumber(pts.size(), -1);
  std::vector<Point3> used;
  for (auto& f : faces)
    for (auto& i : f) {
      if (renumber[i] < 0) renumber[i] = long(used.size()), used.push_back(pts[i]);
      i = std::size_t(renumber[i]);
    }
  ps::require(PMP::is_polygon_soup_a_polygon_mesh(faces),
              "param_vs_cgal: the opened mesh is not a manifold polygon mesh (choose another hole radius)");
  Mesh out;
  PMP::polygon_soup_to_polygon_mesh(used, faces, out);
  PMP::keep_largest_connected_components(out, 1);
  out.collect_garbage();
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(out, std::back_inserter(cycles));
  const long euler = long(out.number_of_vertices()) - long(out.number_of_edges()) + long(out.number_of_faces());
  ps::require(cycles.size() == 1 && euler == 1,
              "param_vs_cgal: the mesh is not a topological disk (" + std::to_string(cycles.size()) +
                  " border cycles, Euler characteristic " + std::to_string(euler) + ")");
  return out;
}

struct Row {
  std::string method;
  double cpu = 0, wall = 0;
  ps::param::MapQuality points;
  FaceQuality faces;
  std::vector<double> band_mean;  // point estimator's mean by distance to the border (bands below)
  std::string note;
};

// Distance bands to the mesh border, in mean vertex spacings: where the distortion sits.
const std::vector<double> kBands = {0, 2, 5, 10, 20, 1e300};

template <class Parameterizer>
std::vector<ps::Vec2> run_cgal(Mesh& mesh, Parameterizer parameterizer, const std::string& name, Row& row) {
  auto uv = mesh.add_property_map<VertexIndex, Point2>("v:uv_" + name, Point2(0, 0)).first;
  std::vector<Mesh::Halfedge_index> cycles;  // one: open_to_disk checked it
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  const auto border = cycles.front();
  Clock clock;
  const SMP::Error_code err = SMP::parameterize(mesh, parameterizer, border, uv);
  row.cpu = clock.cpu();
  row.wall = clock.wall();
  ps::require(err == SMP::OK, "param_vs_cgal: CGAL " + name + " failed: " + SMP::get_error_message(err));
  std::vector<ps::Vec2> out(mesh.number_of_vertices());
  for (auto v : mesh.vertices()) out[std::size_t(v)] = ps::Vec2(uv[v].x(), uv[v].y());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string path = argc > 1 ? argv[1] : std::string(POINTSHELL_TEST_DATA) + "/data/meshes/bunny00.off";
    const double hole = argc > 2 ? std::stod(argv[2]) : 0.08;
    Mesh input;
    ps::require(CGAL::IO::read_polygon_mesh(path, input) && !input.is_empty(), "param_vs_cgal: cannot read " + path);
    Mesh mesh = open_to_disk(input, hole);
    const std::size_t n = mesh.number_of_vertices();
    ps::Points x(n);
    for (auto v : mesh.vertices()) {
      const Point3& p = mesh.point(v);
      x[std::size_t(v)] = ps::Vec3(p.x(), p.y(), p.z());
    }
    std::printf("%s: %zu vertices, %zu faces after opening (one border cycle, Euler characteristic 1)\n", path.c_str(), n,
                std::size_t(mesh.number_of_faces()));

    std::vector<Row> rows;
    // pointshell on the bare vertices: the default call (genus detected), else genus = 0 given.
    Row ps_row;
    ps_row.method = "pointshell (points, robust L)";
    ps::pointcloud::Cloud cloud(x);
    std::vector<ps::Vec2> theta;
    {
      Clock clock;
      ps::param::Parameterization p;
      try {
        p = ps::param::parameterize(cloud);
      } catch (const ps::Error& e) {
        std::printf("pointshell default call (genus detected) failed after %.2f s cpu: %s\n"
                    "again with genus = 0 given (the normals and kNN are cached by then: both runs are timed together)\n",
                    clock.cpu(), e.what());
        ps_row.note = "detection failed, genus = 0 given";
        ps::param::ParamOptions o;
        o.genus = 0;
        p = ps::param::parameterize(cloud, o);
      }
      ps_row.cpu = clock.cpu();
      ps_row.wall = clock.wall();
      ps::require(p.boundaries == 1 && p.genus == 0, "param_vs_cgal: pointshell did not see a disk (" +
                                                         std::to_string(p.boundaries) + " boundary loops, genus " +
                                                         std::to_string(p.genus) + ")");
      theta = p.theta;
      std::printf("pointshell stages (wall s):");
      for (const auto& [name, t] : p.stage_seconds) std::printf(" %s %.3f;", name.c_str(), t);
      std::printf("\n");
    }
    const ps::param::GradientOperator grad(cloud, 24);
    // Distance of every vertex to the border, in spacings.
    ps::Points rim;
    for (auto v : mesh.vertices())
      if (mesh.is_border(v)) rim.push_back(x[std::size_t(v)]);
    const ps::pointcloud::KdTree rim_tree(rim);
    std::vector<int> band(n, 0);
    std::vector<std::size_t> band_count(kBands.size() - 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> d2;
      rim_tree.knn(x[i], 1, &d2);
      const double d = std::sqrt(d2[0]) / cloud.spacing();
      while (d >= kBands[std::size_t(band[i]) + 1]) ++band[i];
      ++band_count[std::size_t(band[i])];
    }
    auto measure = [&](Row& row, const std::vector<ps::Vec2>& uv) {
      row.points = ps::param::map_quality(cloud, grad, uv, {}, {}, 0);
      row.faces = face_quality(mesh, uv);
      row.band_mean.assign(kBands.size() - 1, 0);
      for (std::size_t i = 0; i < n; ++i) row.band_mean[std::size_t(band[i])] += row.points.distortion[i];
      for (std::size_t b = 0; b < row.band_mean.size(); ++b)
        row.band_mean[b] /= double(std::max<std::size_t>(1, band_count[b]));
      rows.push_back(row);
    };
    measure(ps_row, theta);
    {
      Row row;
      row.method = "CGAL LSCM (mesh, free border)";
      const auto uv = run_cgal(mesh, SMP::LSCM_parameterizer_3<Mesh>(), "lscm", row);
      measure(row, uv);
    }
    {
      Row row;
      row.method = "CGAL DCM (mesh, circle border)";
      const auto uv = run_cgal(mesh, SMP::Discrete_conformal_map_parameterizer_3<Mesh>(), "dcm", row);
      measure(row, uv);
    }
    std::printf("\n%-32s %8s %8s | %-19s | %-19s %8s %8s\n", "method", "cpu s", "wall s", "points: mean  p95",
                "faces: mean  p95", "flipped", "degen.");
    for (const Row& r : rows)
      std::printf("%-32s %8.2f %8.2f | %9.4f %9.4f | %9.4f %9.4f %8zu %8zu %s\n", r.method.c_str(), r.cpu, r.wall,
                  r.points.mean, r.points.p95, r.faces.distortion.mean, r.faces.distortion.p95, r.faces.flipped,
                  r.faces.degenerate, r.note.c_str());
    std::printf("\npoint estimator's mean by distance to the border (spacings; points in band):\n%-32s", "method");
    for (std::size_t b = 0; b + 1 < kBands.size(); ++b) {
      const std::string label = b + 2 < kBands.size() ? "[" + std::to_string(int(kBands[b])) + ", " +
                                                            std::to_string(int(kBands[b + 1])) + ")"
                                                      : ">= " + std::to_string(int(kBands[b]));
      std::printf(" %14s", (label + " " + std::to_string(band_count[b])).c_str());
    }
    std::printf("\n");
    for (const Row& r : rows) {
      std::printf("%-32s", r.method.c_str());
      for (double m : r.band_mean) std::printf(" %14.4f", m);
      std::printf("\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "param_vs_cgal: %s\n", e.what());
    return 1;
  }
}
