#pragma once
// Gauss–Legendre quadrature on the quadtree leaf cells (paper §4.2: "the quad-tree cells can be also
// utilized as integration cells"). Weights are in parameter space (dθ1 dθ2); the mechanics multiplies
// by the reference area element |ā1 × ā2| (= λ² on a conformal map).
#include <vector>

#include "core/common/types.h"
#include "core/shell/quadtree.h"

namespace ps::shell {

// Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1] (n ≥ 1; exact for degree 2n − 1).
struct GaussRule {
  std::vector<double> x, w;
};
GaussRule gauss_legendre(int n);

struct CellPoint {
  int cell = -1;
  Vec2 theta = Vec2::Zero();
  double weight = 0;     // dθ1 dθ2
};

// order × order tensor-product points on one rectangle.
std::vector<CellPoint> cell_quadrature(const Cell& cell, int cell_index, const GaussRule& rule);
// On every leaf of the tree, in leaves() order.
std::vector<CellPoint> leaf_quadrature(const Quadtree& tree, int order);

}  // namespace ps::shell
