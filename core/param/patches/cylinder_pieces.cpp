// Paper §3.2 step 2: the cylinders are the connected pieces of the intervals between critical levels.
#include <cmath>
#include <limits>
#include <queue>

#include "core/common/error.h"
#include "core/param/patches/internal.h"
#include "core/pointcloud/cloud.h"

namespace ps::param::patches {

Pieces find_pieces(const CutInput& in, const Graph& adj, const Levels& lv) {
  const std::size_t n = in.cloud.size();
  const Points& x = in.cloud.positions();
  const double h = in.cloud.spacing();
  Pieces pc;
  // Points next to a zero are left out of the connectivity: a neighbour pair there can join two pieces
  // across the saddle (opposite sectors of the same level range). They join the piece of their nearest
  // labelled neighbour afterwards.
  pc.near_zero.assign(n, 0);
  for (int z : in.zero_points)
    for (int i : in.cloud.tree().radius(x[std::size_t(z)], 2 * h)) pc.near_zero[std::size_t(i)] = 1;
  std::vector<int>& label = pc.label;
  label.assign(n, -1);
  int pieces = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] >= 0 || pc.near_zero[s]) continue;
    std::queue<int> queue;
    queue.push(int(s));
    label[s] = pieces;
    while (!queue.empty()) {
      const int i = queue.front();
      queue.pop();
      for (int j : adj[std::size_t(i)])
        if (label[std::size_t(j)] < 0 && !pc.near_zero[std::size_t(j)] && lv.same_piece(i, j)) {
          label[std::size_t(j)] = pieces;
          queue.push(j);
        }
    }
    ++pieces;
  }
  std::vector<int> parent(n, -1);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (label[i] >= 0) continue;
      double best_d = std::numeric_limits<double>::infinity();
      for (int j : adj[i])
        if (label[std::size_t(j)] >= 0 && lv.same_piece(int(i), j) && (x[std::size_t(j)] - x[i]).norm() < best_d) {
          best_d = (x[std::size_t(j)] - x[i]).norm();
          parent[i] = j;
        }
      if (parent[i] >= 0) {
        label[i] = label[std::size_t(parent[i])];
        changed = true;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    require(label[i] >= 0, "patches: the point at " + where(x[i]) + " next to a zero joins no cylinder");
  pc.count = pieces;
  pc.points.assign(std::size_t(pieces), 0);
  pc.interval.assign(std::size_t(pieces), 0);
  for (std::size_t i = 0; i < n; ++i) ++pc.points[std::size_t(label[i])], pc.interval[std::size_t(label[i])] = lv.interval[i];
  return pc;
}

}  // namespace ps::param::patches
