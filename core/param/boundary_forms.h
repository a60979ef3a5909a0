#pragma once
// Genus 0 with b ≥ 3 boundaries (the bunny opened at two ear tips and the bottom, paper Fig. 4): the b - 1
// boundary forms of §3.2 (f_k = 1 on loop k, 0 on the others, eq. 1, one factorization for all), their
// combination ω1 = Σ c_k ∇f_k (default: the most uniform conformal factor), ω2 = *ω1, θ1 = Σ c_k f_k
// (single valued: every boundary form is exact), and θ2 = ∫ ω2 by least squares with one unknown period
// per boundary loop, the cuts placed where a spanning-tree integral disagrees by a period (integrate.h).
// The combined form has 2g - 2 + b = b - 2 zeros (saddles of θ1, found by index). Without given
// coefficients the most uniform combination is kept only if those zeros are all found and none sits at a
// level within 5 % of the range of a rim's value or another zero's (a thin cylinder); otherwise the splits
// of the rims into two groups at 0 and 1 are tried (a unit sphere with 3 holes: the most uniform put the
// zero next to a rim). The result is one chart with slits along the path cuts; θ2 jumps by the loop periods
// across them. core/param/patches.h cuts it into the paper's cylinders.
#include <string>
#include <vector>

#include "core/param/chart.h"
#include "core/param/harmonic.h"

namespace ps::param {

struct FormsChart {
  Chart chart;
  std::vector<Points> basis;        // ∇f_k, k = 1 .. b - 1
  std::vector<double> combination;  // c_k
  std::vector<Cut> slit_cuts;       // the cuts from loop l ≥ 1 to loop 0
  std::vector<Vec2> slits;          // θ jumps (0, P_l) across them
};

// Unit coefficients c (up to sign) minimizing the weighted variance of log |Σ c_k ω_k| over the points, the
// weakest 2 % (neighbourhoods of the zeros, where log |ω| → -∞) left out. 1-D scan + golden section for
// two forms, a random search with local refinement for more.
std::vector<double> most_uniform_combination(const std::vector<Points>& basis, const Eigen::VectorXd& weights);

FormsChart boundary_forms_map(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                              const std::vector<std::vector<int>>& loops, const std::vector<double>& combine,
                              const HarmonicOptions& options, const std::string& integration);

}  // namespace ps::param
