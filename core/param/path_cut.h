#pragma once
// Open cuts between boundary loops (genus 0 with b ≥ 2 boundaries): the conjugate θ2 = ∫ *ω1 is multivalued
// around each boundary loop, so the surface is cut from every loop but the first to the first loop along a
// shortest path of the neighbour graph, and θ2 is integrated by least squares with one unknown period per
// cut (integrate.h). A path from boundary to boundary cannot be walked around, so its band needs no care at
// the ends (unlike a closed loop's). The side labels follow core/param/cut.h: +1 to the left of the
// direction of travel seen from the normal.
#include <utility>
#include <vector>

#include "core/param/cut.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

// Shortest path (Euclidean edge lengths over the symmetrized k-neighbour graph) from any point of `from`
// to the nearest point of `to`, as cloud indices from `from` to `to`. Throws if they are not connected.
// The symmetrized k-nearest-neighbour graph (a kNN relation is not symmetric): adj[i] = (j, |x_i − x_j|).
using NeighbourGraph = std::vector<std::vector<std::pair<int, double>>>;
NeighbourGraph neighbour_graph(const pointcloud::Cloud& cloud, int k);

std::vector<int> shortest_path(const pointcloud::Cloud& cloud, int k, const std::vector<int>& from,
                               const std::vector<int>& to);

// Labels the points within `band` of the polyline through the path's points.
Cut cut_along_path(const pointcloud::Cloud& cloud, const std::vector<int>& path, double band);

// A band half-width covering every stencil of k nearest neighbours: the largest k-th neighbour distance.
double stencil_band(const pointcloud::Cloud& cloud, int k);

}  // namespace ps::param
