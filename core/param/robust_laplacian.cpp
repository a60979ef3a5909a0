// The robust point-cloud Laplacian (Sharp & Crane 2020), see laplacian.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/progress.h"
#include "core/param/laplacian.h"
#include "core/param/operators.h"

namespace ps::param {
namespace {

// The Delaunay fan of the origin among 2-D neighbour offsets d[0..k): the Voronoi cell of the origin is
// clipped by the bisector half-plane of every neighbour (nearest first, so the cell shrinks fast); two
// consecutive cell edges lying on bisectors of neighbours a, b give the Delaunay triangle (origin, a, b).
// The clipping starts from a box of half-size B; a cell vertex that still touches the box is not a Delaunay
// vertex with respect to the known neighbours (a hull point: the fan stays open there).
struct Fan {
  struct V {
    Eigen::Vector2d p;
    int label;  // neighbour whose bisector carries the edge starting at p; -1 for the box
  };
  std::vector<V> poly, next;

  template <class Emit>
  void build(const std::vector<Eigen::Vector2d>& d, double B, Emit&& emit) {
    poly = {{{-B, -B}, -1}, {{B, -B}, -1}, {{B, B}, -1}, {{-B, B}, -1}};
    const double tiny = 1e-20 * B * B;
    for (std::size_t a = 0; a < d.size(); ++a) {
      const double c = 0.5 * d[a].squaredNorm();  // half-plane x · d <= c
      if (c < tiny) continue;                     // coincident in projection: no bisector
      bool any_out = false;
      for (const V& v : poly) any_out |= v.p.dot(d[a]) > c;
      if (!any_out) continue;
      next.clear();
      const std::size_t m = poly.size();
      for (std::size_t s = 0; s < m; ++s) {
        const V& P = poly[s];
        const V& Q = poly[(s + 1) % m];
        const double sp = P.p.dot(d[a]) - c, sq = Q.p.dot(d[a]) - c;
        const bool pin = sp <= 0, qin = sq <= 0;
        if (pin) next.push_back(P);
        if (pin != qin) {
          const double t = sp / (sp - sq);
          const Eigen::Vector2d I = P.p + t * (Q.p - P.p);
          next.push_back({I, pin ? int(a) : P.label});
        }
      }
      poly.swap(next);
      if (poly.size() < 3) return;
    }
    const std::size_t m = poly.size();
    for (std::size_t s = 0; s < m; ++s) {
      const int a = poly[(s + m - 1) % m].label, b = poly[s].label;
      if (a >= 0 && b >= 0 && a != b) emit(a, b);
    }
  }
};

}  // namespace

Laplacian robust_laplacian(const pointcloud::Cloud& cloud, const RobustLaplacianOptions& options) {
  log::ScopedTimer timer("robust laplacian");
  const int k = options.k;
  const std::size_t n = cloud.size();
  require(k >= 6, "robust laplacian: k must be at least 6 (30 recommended; got " + std::to_string(k) + ")");
  require(n > std::size_t(k), "robust laplacian: the cloud has " + std::to_string(n) +
                                  " points, fewer than k + 1 = " + std::to_string(k + 1));
  const pointcloud::Neighbours& nb = cloud.neighbours(k);
  const auto& frames = cloud.frames();
  const Points& x = cloud.positions();

  // 1. Local Delaunay fans in each tangent plane; their union is a nonmanifold triangle soup.
  std::vector<std::array<int, 3>> tri;
  tri.reserve(n * 7);
  {
    Progress progress("local Delaunay fans", n);
    Fan fan;
    std::vector<Eigen::Vector2d> d;
    std::vector<int> slot;
    // Neighbours on another sheet (a facing strand, the far wall of a thin tube) would project into the
    // tangent plane as close neighbours and take part in the fan (operators.h same_sheet_neighbours).
    const std::vector<char> keep = same_sheet_neighbours(cloud, k);
    for (std::size_t i = 0; i < n; ++i) {
      const int* ni = nb.of(i);
      const auto& f = frames[i];
      d.clear();
      slot.clear();
      for (int a = 0; a < k; ++a) {
        if (!keep[i * std::size_t(k) + std::size_t(a)]) continue;
        const Vec3 e = x[std::size_t(ni[a])] - x[i];
        d.emplace_back(e.dot(f.t1), e.dot(f.t2));
        slot.push_back(a);
      }
      const double B = nb.dist_of(i)[k - 1];
      const std::size_t before = tri.size();
      fan.build(d, B, [&](int a, int b) { tri.push_back({int(i), ni[slot[std::size_t(a)]], ni[slot[std::size_t(b)]]}); });
      if (tri.size() == before)
        throw Error("robust laplacian: point " + std::to_string(i) + " gets no triangle from its " +
                    std::to_string(k) + " neighbours (isolated or duplicated points); resample the cloud or raise k");
      if ((i & 4095) == 0) progress.update(i);
    }
  }

  // 2. Edge lengths and intrinsic mollification: lengthen every edge by δ so each triangle satisfies the
  // triangle inequality with margin ε (Sharp & Crane §4.5), which bounds the cotangents of slivers.
  std::vector<std::array<double, 3>> len(tri.size());  // len[t][c]: edge opposite corner c
  double mean = 0;
  for (std::size_t t = 0; t < tri.size(); ++t) {
    for (int c = 0; c < 3; ++c)
      len[t][std::size_t(c)] = (x[std::size_t(tri[t][std::size_t((c + 1) % 3)])] - x[std::size_t(tri[t][std::size_t((c + 2) % 3)])]).norm();
    mean += len[t][0] + len[t][1] + len[t][2];
  }
  mean /= 3.0 * double(tri.size());
  const double eps = options.mollify * mean;
  double delta = 0;
  for (const auto& l : len)
    for (int c = 0; c < 3; ++c)
      delta = std::max(delta, eps - (l[std::size_t((c + 1) % 3)] + l[std::size_t((c + 2) % 3)] - l[std::size_t(c)]));

  // 3. Cotan weights and lumped mass; each fan triangle counts 1/3 (it appears in up to three fans).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(tri.size() * 3);
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(Eigen::Index(n));
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(Eigen::Index(n));
  for (std::size_t t = 0; t < tri.size(); ++t) {
    const double a = len[t][0] + delta, b = len[t][1] + delta, c = len[t][2] + delta;
    const double s = 0.5 * (a + b + c);
    const double area = std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
    if (!(area > 0)) continue;
    const std::array<double, 3> l2{a * a, b * b, c * c};
    for (int corner = 0; corner < 3; ++corner) {
      // cot of the angle at `corner`, opposite edge (p, q)
      const double cot = (l2[std::size_t((corner + 1) % 3)] + l2[std::size_t((corner + 2) % 3)] - l2[std::size_t(corner)]) / (4 * area);
      const double w = cot / 2.0 / 3.0;
      const int p = tri[t][std::size_t((corner + 1) % 3)], q = tri[t][std::size_t((corner + 2) % 3)];
      trip.emplace_back(std::min(p, q), std::max(p, q), -w);
      diag[p] += w;
      diag[q] += w;
      mass[tri[t][std::size_t(corner)]] += area / 3.0 / 3.0;
    }
  }
  const Eigen::Index N = Eigen::Index(n);
  Eigen::SparseMatrix<double> U(N, N);
  U.setFromTriplets(trip.begin(), trip.end());
  trip.clear();
  trip.shrink_to_fit();
  Laplacian lap;
  Eigen::SparseMatrix<double> Ut = U.transpose();
  Eigen::SparseMatrix<double> D(N, N);
  {
    std::vector<Eigen::Triplet<double>> dt;
    dt.reserve(n);
    for (std::size_t i = 0; i < n; ++i) dt.emplace_back(int(i), int(i), diag[Eigen::Index(i)]);
    D.setFromTriplets(dt.begin(), dt.end());
  }
  lap.L = U + Ut + D;
  lap.L.makeCompressed();
  lap.mass = mass;
  lap.kind = "robust";
  lap.k = k;
  timer.set_extra(std::to_string(tri.size()) + " fan triangles");
  return lap;
}

}  // namespace ps::param
