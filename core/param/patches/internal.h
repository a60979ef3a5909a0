#pragma once
// Steps of the patch decomposition (paper §3.2 "From 1-form to parameters", steps 2-4) shared by the three
// decompositions in core/param/patches.h. Internal to core/param/patches/: one step per file.
//
//  cut_into_cylinders (cylinders.cpp) runs, for one level form θ2:
//    split_at_levels      level_intervals.cpp   the intervals between the critical levels (and partial rims)
//    find_pieces          cylinder_pieces.cpp   cylinders = connected pieces of each interval
//    unwrap_theta1        unwrap.cpp            θ1 unwrapped on each piece along a spanning tree
//    cylinder_periods     cylinder_periods.cpp  the period of each piece's level circles
//    slice_rectangles     rectangles.cpp        θ1 wrapped at one value (the ω2 slice), the θ2 sides
//    seam_table           seam_table.cpp        the seams (free_intervals.cpp: the rims' free parts)
//    lay_out              layout.cpp            the rectangles apart in the plane
//    write_patches        output.cpp            θ, λ, patches, seams scaled so the mean λ is 1
//  and the form's choice: form_candidates.cpp (integer combinations), critical_levels.cpp.
#include <limits>
#include <string>
#include <vector>

#include "core/common/types.h"
#include "core/param/chart.h"
#include "core/param/cut.h"
#include "core/param/operators.h"
#include "core/param/parameterization.h"
#include "core/param/patches.h"
#include "core/param/zeros.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param::patches {

double frac(double x);
// "(x, y, z)" with 4 digits, for the error messages.
std::string where(const Vec3& x);

// === The form's choice (critical_levels.cpp, form_candidates.cpp).

// The distinct critical levels (θ2 mod 1 at the zeros), sorted in [0, 1); levels closer than `tol` around
// the circle are one level.
std::vector<double> critical_levels(const Eigen::VectorXd& F, const ZeroPoints& z, double tol);
// The same with the levels of the rims that carry zeros (`partial`, per loop): a rim's value wins over a zero's
// within `tol` (its points are Dirichlet points, they must sit on the level they split).
std::vector<double> critical_levels_with_rims(const Eigen::VectorXd& F, const ZeroPoints& z,
                                              const std::vector<std::vector<int>>& loops,
                                              const std::vector<char>& partial, double tol);
// Smallest circular gap between consecutive levels (1 for a single level).
double smallest_gap(const std::vector<double>& levels);
// Every combination of the forms with coefficients in {-1, 0, 1} (up to sign), ranked by the variance of
// log |ω| with the weakest 2 % (the zeros' neighbourhoods) left out, most uniform first; the first `keep`.
std::vector<std::vector<int>> uniform_integer_combinations(const std::vector<Points>& forms, std::size_t keep);

// === Steps 2-4 for one level form.

// The form whose level curves cut the surface: θ2 (its level function) and θ1 = ∫ω1 on the surface cut
// along `cuts`, ω1 = −*ω2, ω2 = ∇θ2. Closed genus g >= 2: θ2 circle valued (period 1, integer jumps
// c2 across the homology cuts). Genus 0 with boundaries: θ2 real (an exact form: no jumps), constant on
// every boundary loop (the rims).
struct LevelForm {
  Eigen::VectorXd F;            // θ2
  bool circular = true;         // θ2 in R/Z (else in R)
  Points w1, w2;                // ω1, ω2
  Eigen::VectorXd T1;           // θ1 on the cut surface
  std::vector<double> p1, c2;   // jumps of θ1 and θ2 across each cut
  std::vector<int> zeros;       // one cloud point per zero
  std::vector<double> levels;   // distinct critical levels (θ2 at the zeros; mod 1 when circular), sorted
  std::vector<int> rim;         // per point: 1 + index of its boundary loop, 0 off the rims (empty: closed)
  std::vector<std::vector<int>> loops;  // the boundary loops, points in loop order
  // Per loop: ∂θ2/∂ν changes sign along it (zeros of ω on the rim, ZeroPoints::on_boundary). Such a rim is
  // not a whole side: its level is a critical level (in `levels`), the pieces meet it from both sides, and
  // each side there is partly the rim (free) and partly glued across the level curves that leave the rim at
  // its zeros. The torus with one hole: every closed form has flux 0 through the one rim, so every rim of
  // a handle form is such a rim.
  std::vector<char> partial;
  std::vector<int> rim_zeros;   // one cloud point per zero on a rim
};

// Steps 2-4 of §3.2 for a level form: intervals between the critical levels, cylinders = connected
// pieces of each, θ1 unwrapped on each and wrapped at one value (the slice), the seam table, the
// rectangles laid out apart in the plane. Writes theta, patch, lambda, distortion, patches, seams,
// zeros and omega1/2 of `out`, θ scaled so the mean λ is 1; returns that scale σ.
double cut_into_cylinders(const pointcloud::Cloud& cloud, const GradientOperator& grad, const std::vector<Cut>& cuts,
                          const LevelForm& form, const PatchOptions& options, Parameterization& out);

// What every step reads: the cloud, the cuts, the form, and the zeros inside and on the rims (both are left
// out of the connectivity, the distortion and λ's estimate).
struct CutInput {
  const pointcloud::Cloud& cloud;
  const GradientOperator& grad;
  const std::vector<Cut>& cuts;
  const LevelForm& form;
  const PatchOptions& options;
  std::vector<int> zero_points;
  // A point of a rim that carries zeros (LevelForm::partial).
  bool is_partial(std::size_t i) const;
  // A point of a rim that is a whole side (a level curve of θ2 with ∂θ2/∂ν of one sign).
  bool on_rim(std::size_t i) const;
};

// The neighbour graph that defines the pieces' connectivity and measures the seams: the first `k` of the
// gradient stencil, symmetrized, sorted.
using Graph = std::vector<std::vector<int>>;
Graph neighbour_graph(const GradientOperator& grad, int k);

// Cut-crossing counts of the pair i → j, one per cut.
Eigen::VectorXi cut_jumps(const std::vector<Cut>& cuts, int i, int j);

// The intervals between the critical levels. Circular θ2: u = θ2 − (lowest level) mod 1, the m levels cut
// the circle into m intervals. Real θ2: u = θ2, the m levels cut the line into m + 1 intervals (the outer
// ones end at rims).
struct Levels {
  bool circular = true;
  int m = 0, intervals = 0;
  double base = 0;
  std::vector<double> edges;      // interior interval boundaries in u, increasing
  std::vector<double> u;          // per point
  std::vector<int> interval;      // per point
  std::vector<int> rim_level;     // per loop: the critical level of a partial rim, else -1
  std::vector<signed char> rim_side;  // per point: 2 on the bottom side of its piece, 3 on the top side
  double lo(int k) const;         // interval k's ends
  double hi(int k) const;
  int above(int k) const;         // the interval above interval k
  double level_u(int k) const;    // critical level k in u
  int interval_above(int k) const;  // the intervals just above and below critical level k
  int interval_below(int k) const;
  // Same interval and, for circular θ2, not across the wrap of u.
  bool same_piece(int i, int j) const;
};
Levels split_at_levels(const CutInput& in, const Graph& adj);

// Cylinders = connected pieces of the intervals.
struct Pieces {
  int count = 0;
  std::vector<char> near_zero;       // per point: within 2 spacings of a zero (left out of the connectivity)
  std::vector<int> label;            // per point: its piece
  std::vector<int> points;           // per piece: its number of points
  std::vector<int> interval;         // per piece: its interval
};
Pieces find_pieces(const CutInput& in, const Graph& adj, const Levels& lv);

// Whether the cut labels of the neighbour pair i → j explain the difference of the global θ1 and θ2 (the
// label-implied increment agrees with ∫ω, midpoint rule). The labels can be inconsistent in a few places
// (where a loop's band folds, e.g. where the loop was closed), and an edge there would count a cut crossing
// that is not one. A wrong label shifts the increment by a whole jump (P1 or C2 of one cut): the tolerance
// is 0.5 spacing × |ω| there, and never below a quarter of the smallest jump. Without that floor, where |ω|
// is far below its median (the body of a bunny opened by small holes lies near one level of θ2: ω1 there
// disagrees with the differences of T1 by up to 10 spacings × |ω1|) the trees did not grow and θ1 was filled
// by integrating ω1 (a piece's closing mismatches then spread ±30 % around its period).
struct LabelCheck {
  explicit LabelCheck(const CutInput& in);
  bool operator()(int i, int j) const;
  Eigen::VectorXd P1, C2;  // the cuts' jumps of θ1 and θ2
  double w_median = 0;     // median |ω1|
  double floor1 = std::numeric_limits<double>::infinity(), floor2 = std::numeric_limits<double>::infinity();

 private:
  const CutInput& in_;
};

// θ1 unwrapped on each piece: T = T1 − N·P1 with N the cut crossings along a spanning tree from its root.
struct Unwrapped {
  std::vector<Eigen::VectorXi> N;
  std::vector<double> T;
  std::vector<int> root;   // per piece
  double w_median = 0;     // median |ω1|
};
Unwrapped unwrap_theta1(const CutInput& in, const Graph& adj, const Levels& lv, const Pieces& pc);

// The period of each piece's level circles.
std::vector<double> cylinder_periods(const CutInput& in, const Graph& adj, const Levels& lv, const Pieces& pc,
                                     const Unwrapped& uw);

// Each piece's rectangle before the layout: θ = (θ1 wrapped into [start, start + P), u), and its θ2 sides.
struct Rectangles {
  std::vector<double> start, bottom, top;  // per piece
  std::vector<char> rim_bottom, rim_top;   // per piece: that side is a whole rim (free)
  std::vector<Vec2> theta;                 // per point
};
Rectangles slice_rectangles(const CutInput& in, const Levels& lv, const Pieces& pc, const Unwrapped& uw,
                            const std::vector<double>& period);

// Free intervals of the sides at partial rims: consecutive loop points on the same side of the same piece,
// their θ1 range (split where θ1 jumps by more than half the period: the piece's slice passes there).
struct FreeInterval {
  int piece, side;  // side 2 (bottom) or 3 (top)
  double first, last;
};
std::vector<FreeInterval> free_intervals(const CutInput& in, const Levels& lv, const Pieces& pc, const Rectangles& r,
                                         const std::vector<double>& period);

// The seams: θ1 sides of each cylinder to each other, top sides to the bottoms of the pieces above.
// `sigma`: the scale of θ (mean λ = 1), which sets the tolerance of the translations.
std::vector<Seam> seam_table(const CutInput& in, const Graph& adj, const Levels& lv, const Pieces& pc,
                             const Unwrapped& uw, const Rectangles& r, const std::vector<double>& period, double sigma);

// The offset of each piece's rectangle in the plane.
std::vector<Vec2> lay_out(const Levels& lv, const Pieces& pc, const Rectangles& r, const std::vector<double>& period);

// Writes the decomposition into `out`, θ scaled by σ; λ capped next to the zeros.
// `q`: the conformal factor and distortion of the multivalued map (θ1, θ2).
void write_patches(const CutInput& in, const Pieces& pc, const Rectangles& r, const std::vector<double>& period,
                   const std::vector<Vec2>& offset, const MapQuality& q, double sigma, std::vector<Seam> seams,
                   Parameterization& out);

}  // namespace ps::param::patches
