#pragma once
// The quadtree on the parameter patches (paper §4.2): it places the simulation nodes and gives the
// integration cells. Each patch rectangle is tiled by nearly square root cells (nx × ny, so that cells
// are squares on the surface where the map is conformal); a cell of size l is split into four while
// λ·l exceeds the target spacing h on the surface ("if λl is larger than a threshold ... we keep
// subdividing"), then the tree is made one-level adjusted (2:1 balanced across edges, also across
// seams). Every leaf holds one node at its centre and is a quadrature cell.
//
// Refinement during a run (fracture, paper §4.3 and Fig. 9b) splits leaves with split(); the tree keeps
// itself balanced, and the discretization is rebuilt from it (discretization.h: rediscretize).
#include <vector>

#include "core/common/types.h"
#include "core/param/parameterization.h"
#include "core/shell/seam_map.h"

namespace ps::shell {

struct QuadtreeOptions {
  // Node spacing h on the surface; 0 = derive it from target_nodes.
  double spacing = 0;
  // Target number of leaves (= nodes) when spacing = 0: h is searched so the count comes closest.
  int target_nodes = 500;
  int max_level = 12;          // below the root cells
  bool balance = true;         // 2:1 ("one-level adjusted", paper §4.2)
};

struct Cell {
  int patch = 0;
  int level = 0;               // 0 = root cell of its patch
  int i = 0, j = 0;            // integer position among the cells of this level in the patch
  int parent = -1;
  int first_child = -1;        // children are first_child .. first_child + 3 (−1: leaf)
  Vec2 lo = Vec2::Zero();      // lower corner (θ1, θ2)
  Vec2 size = Vec2::Zero();    // side lengths (nearly equal)
  bool leaf() const { return first_child < 0; }
  Vec2 center() const { return lo + 0.5 * size; }
};

class Quadtree {
 public:
  Quadtree() = default;
  // Builds the root grids and refines by the λ·l rule. λ in a cell: the largest λ of the cloud points
  // inside it, or of the nearest cloud point of the patch when the cell holds none.
  static Quadtree build(const param::Parameterization& param, const QuadtreeOptions& options);

  const std::vector<Cell>& cells() const { return cells_; }
  const Cell& cell(int c) const { return cells_[std::size_t(c)]; }
  // Leaf cell indices in a stable order (patch, then depth-first): node k sits in leaves()[k].
  std::vector<int> leaves() const;
  int leaf_count() const;
  double spacing() const { return spacing_; }     // the h used (given or found)
  int max_depth() const;

  // Splits a leaf into four and restores the 2:1 balance (may split neighbours too).
  // Returns the cells that were split.
  std::vector<int> split(int cell);
  // Local refinement (point loads, crack tips): splits every leaf of the patch that meets the square of
  // half side `radius` around θ until its larger side is at most `size` (parameter units), keeping 2:1.
  // Where the square reaches beyond a glued side, its image in the neighbouring patch is refined too.
  // Returns how many leaves were split.
  int refine_around(int patch, const Vec2& theta, double radius, double size);
  // Splits leaves until every pair of edge neighbours differs by at most one level.
  void balance();

  // A leaf by its place in its patch's cell hierarchy. The leaf keys (in leaves() order), spacing() and
  // the parameterization determine the tree: a checkpoint stores them (checkpoint.h) and restores a tree
  // that was refined during a run by building it for spacing() and calling refine_to.
  struct LeafKey {
    int patch = 0, level = 0, i = 0, j = 0;
    bool operator==(const LeafKey& o) const { return patch == o.patch && level == o.level && i == o.i && j == o.j; }
  };
  std::vector<LeafKey> leaf_keys() const;
  // Splits cells (no balancing: the keys come from a balanced tree) until every key is a leaf. Throws
  // ps::Error when a key lies outside its patch grid or is coarser than a leaf this tree already has there.
  void refine_to(const std::vector<LeafKey>& keys);
  // Whether the tree is 2:1 balanced (for tests).
  bool balanced() const;

  // The leaf containing θ in the patch (clamped to the patch rectangle), or −1 outside the patch.
  int locate(int patch, const Vec2& theta) const;
  // Leaves sharing an edge (or part of one) with the leaf, including across seams.
  std::vector<int> edge_neighbours(int leaf) const;
  // The same across one side (0: θ1 min, 1: θ1 max, 2: θ2 min, 3: θ2 max); empty at a free patch side.
  std::vector<int> neighbours_across(int leaf, int side) const { return across(leaf, side, 3); }

 private:
  friend struct QuadtreeBuilder;
  struct PatchGrid {
    Eigen::AlignedBox2d domain;
    int nx = 1, ny = 1;
    Vec2 root_size = Vec2::Ones();
    std::vector<int> roots;   // nx * ny, row-major in i
  };
  struct Probe {
    int patch;
    Vec2 theta;
  };
  void split_one(int cell);
  int leaf_at(int patch, const Vec2& theta) const;   // no clamping; −1 outside the rectangle
  // Points just beyond a side of a leaf, and the leaves there (following seams out of the patch).
  std::vector<Probe> side_probes(int leaf, int side, int count) const;
  std::vector<int> across(int leaf, int side, int count) const;
  bool too_coarse(int leaf, int neighbour) const;

  std::vector<Cell> cells_;
  std::vector<PatchGrid> grids_;
  std::vector<SeamMap> maps_;
  double spacing_ = 0;
  int max_level_ = 12;
};

}  // namespace ps::shell
