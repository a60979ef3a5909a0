// The topology a mesh's faces say, as the truth for scoring pointshell's answer from the vertices alone
// (bench/real_models.sh). Reads any polygon file CGAL reads (.off, .ply, .stl, .obj) as a polygon soup and
// prints one line of key=value fields:
//   vertices      distinct vertex positions (exactly coincident vertices are one point, as ps.load merges them)
//   coincident    vertices that share a position with another one. The faces are analysed with coincident
//                 vertices merged (a triangle soup, e.g. STL, becomes a surface) unless merging makes a
//                 manifold mesh non-manifold (two sheets that touch at one vertex stay apart).
//   isolated      vertices no face uses (they are points of the cloud but of no surface)
//   faces         faces with at least 3 distinct vertices (degenerate ones are counted apart: degenerate=)
//   manifold      1 when every edge has one or two faces, the faces round every vertex form one fan, and the
//                 surface is orientable; else 0 and reason= names the first defect
//   components    connected pieces of the faces
//   loops         boundary loops (cycles of edges with one face)
//   chi, genus    Euler characteristic V - E + F of the used vertices, and the genus (2C - chi - loops) / 2
//
//   real_models_truth <mesh file> [points.xyz]
// With a second argument the distinct vertex positions are also written there, one `x y z` a line (for
// mesh formats that ps.load does not read as points, e.g. STL).
#include <array>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Simple_cartesian.h>

namespace {

using Point = CGAL::Simple_cartesian<double>::Point_3;
using Face = std::vector<std::size_t>;

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

// Faces with every vertex id mapped by `to` and repeated vertices dropped.
std::vector<Face> renumbered(std::vector<Face> faces, const std::vector<std::size_t>& to) {
  for (Face& f : faces) {
    Face g;
    for (std::size_t v : f) {
      std::size_t w = to[v];
      if (g.empty() || (g.back() != w && g.front() != w)) g.push_back(w);
    }
    f = std::move(g);
  }
  return faces;
}

// The id of each vertex's position among the distinct positions (exactly coincident vertices share one).
std::vector<std::size_t> position_ids(const std::vector<Point>& points, std::size_t& distinct) {
  std::map<std::array<double, 3>, std::size_t> id;
  std::vector<std::size_t> to(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    to[i] = id.emplace(std::array<double, 3>{points[i].x(), points[i].y(), points[i].z()}, id.size()).first->second;
  distinct = id.size();
  return to;
}

struct Truth {
  std::size_t vertices = 0, isolated = 0, faces = 0, degenerate = 0, edges = 0, components = 0, loops = 0;
  long chi = 0;
  bool manifold = true;
  std::string reason;
  void defect(const std::string& why) {
    if (manifold) reason = why;
    manifold = false;
  }
};

// One face side of an edge: the face and whether it runs the edge from its smaller vertex to its larger.
struct Side {
  std::size_t face;
  bool forward;
};

Truth analyse(std::size_t n, const std::vector<Face>& all) {
  Truth t;
  t.vertices = n;
  std::vector<Face> faces;
  for (const Face& f : all) (f.size() >= 3 ? faces.push_back(f) : void(++t.degenerate));
  t.faces = faces.size();
  if (t.degenerate) t.defect(std::to_string(t.degenerate) + " degenerate faces");

  std::map<std::pair<std::size_t, std::size_t>, std::vector<Side>> edges;
  std::vector<char> used(n, 0);
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    const Face& f = faces[fi];
    for (std::size_t k = 0; k < f.size(); ++k) {
      std::size_t a = f[k], b = f[(k + 1) % f.size()];
      used[a] = 1;
      edges[{std::min(a, b), std::max(a, b)}].push_back({fi, a < b});
    }
  }
  t.edges = edges.size();
  for (char u : used) t.isolated += u ? 0 : 1;

  // Edges: at most two faces, and orientation by propagation (two faces on an edge running it the same
  // way have opposite orientations).
  UnionFind pieces(faces.size());
  std::vector<std::vector<std::pair<std::size_t, bool>>> adjacent(faces.size());  // (face, flips)
  std::vector<std::vector<std::size_t>> boundary_next(n);
  for (const auto& [e, sides] : edges) {
    if (sides.size() > 2) t.defect("an edge with " + std::to_string(sides.size()) + " faces");
    if (sides.size() == 1) {
      boundary_next[e.first].push_back(e.second);
      boundary_next[e.second].push_back(e.first);
    }
    for (std::size_t i = 1; i < sides.size(); ++i) {
      pieces.join(sides[0].face, sides[i].face);
      bool flips = sides[0].forward == sides[i].forward;
      adjacent[sides[0].face].push_back({sides[i].face, flips});
      adjacent[sides[i].face].push_back({sides[0].face, flips});
    }
  }
  std::vector<int> orientation(faces.size(), 0);
  for (std::size_t s = 0; s < faces.size() && t.manifold; ++s) {
    if (orientation[s]) continue;
    orientation[s] = 1;
    std::vector<std::size_t> stack{s};
    while (!stack.empty() && t.manifold) {
      std::size_t f = stack.back();
      stack.pop_back();
      for (auto [g, flips] : adjacent[f]) {
        int want = flips ? -orientation[f] : orientation[f];
        if (!orientation[g]) {
          orientation[g] = want;
          stack.push_back(g);
        } else if (orientation[g] != want) {
          t.defect("not orientable");
        }
      }
    }
  }

  // Vertices: the faces round each one form a single fan (joined across its interior edges).
  std::vector<std::vector<std::size_t>> vertex_faces(n);
  for (std::size_t fi = 0; fi < faces.size(); ++fi)
    for (std::size_t v : faces[fi]) vertex_faces[v].push_back(fi);
  for (std::size_t v = 0; v < n && t.manifold; ++v) {
    const auto& around = vertex_faces[v];
    if (around.size() < 2) continue;
    std::map<std::size_t, std::size_t> local;
    for (std::size_t f : around) local.emplace(f, local.size());
    UnionFind fan(around.size());
    for (std::size_t f : around)
      for (const auto& side : adjacent[f])
        if (std::size_t g = side.first; local.count(g)) fan.join(local[f], local[g]);
    std::size_t fans = 0;
    for (std::size_t i = 0; i < around.size(); ++i) fans += fan.find(i) == i ? 1 : 0;
    if (fans > 1) t.defect("a vertex where " + std::to_string(fans) + " sheets meet");
    if (boundary_next[v].size() > 2) t.defect("a vertex on " + std::to_string(boundary_next[v].size() / 2) + " rims");
  }

  // Components of the faces, boundary loops as components of the boundary-edge graph.
  for (std::size_t f = 0; f < faces.size(); ++f) t.components += pieces.find(f) == f ? 1 : 0;
  UnionFind rims(n);
  std::vector<char> on_rim(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t w : boundary_next[v]) {
      rims.join(v, w);
      on_rim[v] = 1;
    }
  for (std::size_t v = 0; v < n; ++v) t.loops += on_rim[v] && rims.find(v) == v ? 1 : 0;
  t.chi = long(n - t.isolated) - long(t.edges) + long(t.faces);
  return t;
}

// The distinct positions, in the order of their ids, as `x y z` lines.
bool write_distinct(const std::vector<Point>& points, const std::vector<std::size_t>& ids, std::size_t distinct,
                    const char* path) {
  std::vector<const Point*> first(distinct, nullptr);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!first[ids[i]]) first[ids[i]] = &points[i];
  std::FILE* f = std::fopen(path, "w");
  if (!f) return false;
  for (const Point* p : first) std::fprintf(f, "%.17g %.17g %.17g\n", p->x(), p->y(), p->z());
  return std::fclose(f) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: real_models_truth <mesh file> [points.xyz]\n");
    return 2;
  }
  std::vector<Point> points;
  std::vector<Face> faces;
  if (!CGAL::IO::read_polygon_soup(argv[1], points, faces) || points.empty()) {
    std::fprintf(stderr, "real_models_truth: cannot read %s as a polygon mesh\n", argv[1]);
    return 1;
  }
  std::size_t distinct = 0;
  std::vector<std::size_t> ids = position_ids(points, distinct), same(points.size());
  std::iota(same.begin(), same.end(), std::size_t(0));
  Truth t = analyse(distinct, renumbered(faces, ids));
  if (!t.manifold && distinct < points.size()) {
    Truth apart = analyse(points.size(), renumbered(faces, same));
    if (apart.manifold) t = apart;
  }
  const std::size_t coincident = points.size() - distinct;
  if (argc == 3 && !write_distinct(points, ids, distinct, argv[2])) {
    std::fprintf(stderr, "real_models_truth: cannot write %s\n", argv[2]);
    return 1;
  }
  t.vertices = distinct;
  long twice_genus = 2 * long(t.components) - t.chi - long(t.loops);
  std::printf("vertices=%zu coincident=%zu isolated=%zu faces=%zu degenerate=%zu manifold=%d components=%zu loops=%zu chi=%ld",
              t.vertices, coincident, t.isolated, t.faces, t.degenerate, t.manifold ? 1 : 0, t.components, t.loops, t.chi);
  if (t.manifold) std::printf(" genus=%ld", twice_genus / 2);
  if (!t.manifold) std::printf(" reason=%s", t.reason.c_str());
  std::printf("\n");
  return 0;
}
