#pragma once
// k-nearest-neighbour and radius queries on 3-D points (nanoflann kd-tree).
#include <memory>
#include <vector>

#include "core/common/types.h"

namespace ps::pointcloud {

struct Neighbours;

class KdTree {
 public:
  explicit KdTree(const Points& points);
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;

  // The k points closest to q, nearest first (q itself included if it is a cloud point).
  std::vector<int> knn(const Vec3& q, int k, std::vector<double>* squared_distances = nullptr) const;
  // Every point within distance r of q, nearest first.
  std::vector<int> radius(const Vec3& q, double r) const;
  int nearest(const Vec3& q) const;
  std::size_t size() const;

 private:
  friend Neighbours compute_neighbours(const KdTree& tree, const Points& points, int k);
  friend struct RadiusNeighbours compute_radius_neighbours(const KdTree& tree, const Points& points, double r);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The k nearest neighbours of every cloud point, itself excluded, nearest first: row i of a
// size() × k table. This is the neighbourhood N(p) of the paper's §3.3.
struct Neighbours {
  int k = 0;
  std::vector<int> index;      // size() * k
  std::vector<double> dist;    // Euclidean distances, same layout
  const int* of(std::size_t i) const { return index.data() + i * std::size_t(k); }
  const double* dist_of(std::size_t i) const { return dist.data() + i * std::size_t(k); }
};

Neighbours compute_neighbours(const KdTree& tree, const Points& points, int k);
// The first k columns of a wider table (same points): the k nearest are the first k of the k' nearest.
Neighbours truncate_neighbours(const Neighbours& wider, int k);

// Every point within distance r of each cloud point, itself excluded, nearest first, in compressed rows:
// row i is index[start[i] .. start[i + 1]). Same rows as KdTree::radius, computed over the cores.
struct RadiusNeighbours {
  std::vector<std::size_t> start;  // size() + 1
  std::vector<int> index;
  std::vector<double> dist;        // Euclidean distances, same layout
};

RadiusNeighbours compute_radius_neighbours(const KdTree& tree, const Points& points, double r);

}  // namespace ps::pointcloud
