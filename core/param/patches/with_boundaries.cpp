// Genus g >= 1 with boundaries (a torus with holes, paper §3.2): θ2 = the combined handle functions (0 on
// every rim), cut into cylinders at the levels of its interior zeros and of the rims that carry zeros.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/integrate.h"
#include "core/param/path_cut.h"
#include "core/param/patches.h"
#include "core/param/patches/internal.h"
#include "core/param/zeros.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

using patches::LevelForm;

namespace {

// The handle forms (canonical rows a_k, b_k of the symplectic basis) and their functions: each Σ_j S_kj f_j,
// jump S_kj across cut j, 0 on every rim.
struct HandleForms {
  std::vector<Points> forms;
  std::vector<Eigen::VectorXd> functions;
};

HandleForms handle_forms(const HomologyBasis& hb, std::size_t n) {
  const int g2 = 2 * hb.genus, nl = int(hb.loops.size());
  HandleForms hf;
  hf.forms.assign(std::size_t(g2), Points(n, Vec3::Zero()));
  hf.functions.assign(std::size_t(g2), Eigen::VectorXd::Zero(Eigen::Index(n)));
  for (int k = 0; k < g2; ++k)
    for (int j = 0; j < nl; ++j) {
      const int c = hb.symplectic(k, j);
      if (!c) continue;
      hf.functions[std::size_t(k)] += double(c) * hb.functions[std::size_t(j)];
      for (std::size_t i = 0; i < n; ++i) hf.forms[std::size_t(k)][i] += double(c) * hb.forms[std::size_t(j)][i];
    }
  return hf;
}

// θ2 = Σ c_k h_k + Σ d_l f_l and its gradient ω2.
void combined(const HomologyBasis& hb, const HandleForms& hf, const std::vector<int>& c, const std::vector<double>& d,
              Eigen::VectorXd& F, Points& w2) {
  const std::size_t n = hf.forms.empty() ? 0 : hf.forms[0].size();
  const int g2 = int(hf.forms.size()), b = hb.boundaries;
  F = Eigen::VectorXd::Zero(Eigen::Index(n));
  w2.assign(n, Vec3::Zero());
  for (int k = 0; k < g2; ++k) {
    if (!c[std::size_t(k)]) continue;
    F += double(c[std::size_t(k)]) * hf.functions[std::size_t(k)];
    for (std::size_t i = 0; i < n; ++i) w2[i] += double(c[std::size_t(k)]) * hf.forms[std::size_t(k)][i];
  }
  for (int l = 0; l + 1 < b; ++l) {
    if (d[std::size_t(l)] == 0) continue;
    F += d[std::size_t(l)] * hb.boundary_functions[std::size_t(l)];
    for (std::size_t i = 0; i < n; ++i) w2[i] += d[std::size_t(l)] * hb.boundary_forms[std::size_t(l)][i];
  }
}

// The rms residual of the integration over the Laplacian's edges away from the rims: next to a rim the
// one-sided gradient stencils are off and the residual there grows with the form's flux through the rim
// (measured on the torus with two holes, 6,000 points: 0.002 for a loop form with flux 0.02, 0.012 for
// the boundary form with flux 0.86, in model units), which says nothing about whether ω1 is closed.
double interior_residual(const Laplacian& lap, const Points& x, const std::vector<char>& near_rim,
                         const std::vector<Cut>& cuts, const Integral& I, const Points& w) {
  double sum = 0;
  std::size_t cnt = 0;
  for (int col = 0; col < lap.L.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lap.L, col); it; ++it) {
      const int i = int(it.row()), j = int(it.col());
      if (i == j || near_rim[std::size_t(i)] || near_rim[std::size_t(j)]) continue;
      double d = I.theta[j] - I.theta[i] - 0.5 * (w[std::size_t(i)] + w[std::size_t(j)]).dot(x[std::size_t(j)] - x[std::size_t(i)]);
      for (std::size_t c = 0; c < cuts.size(); ++c) d -= cuts[c].jump(i, j) * I.periods[c];
      sum += d * d;
      ++cnt;
    }
  return cnt ? std::sqrt(sum / double(cnt)) : 0.0;
}

struct Candidate {
  std::vector<int> c;
  std::vector<double> d;
  Eigen::VectorXd F;
  Points w1, w2;
  ZeroPoints zeros;
  std::vector<char> partial;
  std::vector<double> levels;
  Integral I;
  double residual = std::numeric_limits<double>::infinity();
};

// The decomposition of one candidate into `out`; throws (naming the piece) when a piece is not a cylinder
// or a seam cannot be measured: then the next candidate is tried.
void finish(const pointcloud::Cloud& cloud, const GradientOperator& grad, const HomologyBasis& hb,
            const std::vector<Cut>& cuts, const std::vector<int>& rim_of, const PatchOptions& options,
            const Candidate& best, log::ScopedTimer& timer, Parameterization& out) {
  const int g2 = 2 * hb.genus, b = hb.boundaries, nl = int(hb.loops.size());
  const auto& loops = cloud.boundaries().loops;
  const Points& x = cloud.positions();
  LevelForm level;
  level.F = best.F;
  level.circular = true;
  level.w1 = best.w1;
  level.w2 = best.w2;
  level.T1 = best.I.theta;
  level.p1 = best.I.periods;
  for (int j = 0; j < nl; ++j) {
    int c2 = 0;
    for (int k = 0; k < g2; ++k) c2 += best.c[std::size_t(k)] * hb.symplectic(k, j);
    level.c2.push_back(double(c2));
  }
  for (int l = 1; l < b; ++l) level.c2.push_back(0.0);  // the rim-to-rim path cuts: θ2 is single valued there
  for (const ZeroPoint& z : best.zeros.zeros) level.zeros.push_back(z.point);
  level.rim_zeros = best.zeros.boundary_points;
  level.levels = best.levels;
  level.rim = rim_of;
  level.loops = loops;
  level.partial = best.partial;
  const double sigma = patches::cut_into_cylinders(cloud, grad, cuts, level, options, out);
  // Periods of ω = ω1 + iω2: on the canonical loops a_k, b_k (line integrals along the traced loops), then
  // around rims 1 .. b − 1.
  out.periods.clear();
  for (int k = 0; k < g2; ++k) {
    double p1 = 0, p2 = 0;
    for (int j = 0; j < nl; ++j) {
      const int c = hb.symplectic(k, j);
      if (!c) continue;
      p1 += c * loop_integral(hb.loops[std::size_t(j)].nearest, x, best.w1);
      p2 += c * loop_integral(hb.loops[std::size_t(j)].nearest, x, best.w2);
    }
    out.periods.push_back({sigma * p1, sigma * p2});
  }
  for (int l = 1; l < b; ++l)
    out.periods.push_back({sigma * loop_integral(loops[std::size_t(l)], x, best.w1),
                           sigma * loop_integral(loops[std::size_t(l)], x, best.w2)});
  out.basis = holomorphic_basis(hb);
  out.combination.clear();  // ω2 = ∇θ2 = σ (Σ c_k ω_k + Σ d_l ∇f_l): handle coefficients, then boundary ones
  for (int c : best.c) out.combination.push_back(sigma * c);
  for (double v : best.d) out.combination.push_back(sigma * v);
  timer.set_extra(std::to_string(out.patches.size()) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
                  std::to_string(level.levels.size()) + " critical levels, " + std::to_string(level.rim_zeros.size()) +
                  " rim zeros");
}

}  // namespace

void decompose_with_boundaries(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                               const HomologyBasis& hb, const PatchOptions& options,
                               const HarmonicOptions& solver_options, Parameterization& out) {
  log::ScopedTimer timer("patch decomposition (genus >= 1 with boundaries)");
  const int g = hb.genus, g2 = 2 * g, b = hb.boundaries, nl = int(hb.loops.size());
  const std::size_t n = cloud.size();
  const auto& loops = cloud.boundaries().loops;
  require(g >= 1 && b >= 1, "patches: this decomposition is for genus >= 1 with boundaries");
  require(int(loops.size()) == b && nl == g2 + b - 1 && int(hb.functions.size()) == nl && int(hb.cuts.size()) == nl &&
              hb.symplectic.rows() == nl && int(hb.boundary_functions.size()) == b - 1,
          "patches: the homology basis does not match the cloud's " + std::to_string(loops.size()) + " boundaries");
  const Points& x = cloud.positions();
  const Points& normals = cloud.normals();
  const double h = cloud.spacing();

  // === 1. The handle forms, the candidate coefficients.
  const HandleForms handle = handle_forms(hb, n);
  std::vector<double> d0 = options.boundary;
  require(d0.empty() || int(d0.size()) == b - 1, "parameterization: a surface with " + std::to_string(b) +
                                                     " boundaries takes " + std::to_string(b - 1) +
                                                     " boundary-form coefficients after the handle ones");
  d0.resize(std::size_t(b - 1), 0.0);
  std::vector<std::vector<int>> candidates;
  if (!options.form.empty()) {
    require(int(options.form.size()) == g2, "parameterization: a genus-" + std::to_string(g) + " surface needs " +
                                                std::to_string(g2) + " integer coefficients for the handle forms (got " +
                                                std::to_string(options.form.size()) + ")");
    require(std::any_of(options.form.begin(), options.form.end(), [](int v) { return v != 0; }),
            "parameterization: the handle forms' coefficients are all zero");
    candidates.push_back(options.form);
  } else {
    candidates = patches::uniform_integer_combinations(handle.forms, 6);
  }
  // The boundary coefficients are the given ones (default 0). Searched over {0, ±0.5} per rim and ranked by
  // the uniformity of |ω|, they helped on 3 of 7 two-hole tori and hurt on 4 (mean σ1/σ2 1.0342 → 1.0978 on
  // one): not a default (docs/param.md).

  // θ1 = ∫ω1 needs the surface cut along every homology loop, and with b >= 2 also from each rim l >= 1 to
  // rim 0: ω1 = −*∇θ2 has the flux of θ2 through rim l as its period around it, which no closed loop's cut
  // is crossed by (the rims are in the radical of the intersection form).
  std::vector<Cut> cuts = hb.cuts;
  if (b >= 2) {
    const double band = stencil_band(cloud, std::max(lap.k, grad.k()));
    for (int l = 1; l < b; ++l)
      cuts.push_back(cut_along_path(cloud, shortest_path(cloud, 8, loops[std::size_t(l)], loops[0]), band));
  }
  std::vector<EdgeJumps> J;
  for (const Cut& cut : cuts) J.push_back(jumps_from_cut(lap, cut));
  const HarmonicSolver solver(lap, {}, solver_options);
  std::vector<int> rim_of(n, 0);
  std::vector<char> near_rim(n, 0);
  for (int l = 0; l < b; ++l)
    for (int i : loops[std::size_t(l)]) {
      rim_of[std::size_t(i)] = l + 1;
      for (int q : cloud.tree().radius(x[std::size_t(i)], 3 * h)) near_rim[std::size_t(q)] = 1;
    }

  std::string failures;
  std::vector<Candidate> rest;  // integrated, but with a residual above max_residual: tried last, best first
  bool any_zeros = false;
  for (const auto& c : candidates) {
    Candidate f;
    f.c = c;
    f.d = d0;
    combined(hb, handle, f.c, f.d, f.F, f.w2);
    try {
      f.zeros = find_zeros(cloud, f.w2, 2 * g - 2 + b);
    } catch (const Error& e) {
      failures += std::string("; ") + e.what();
      continue;
    }
    // Critical levels: the interior zeros' and those of the rims that carry zeros.
    f.partial.assign(std::size_t(b), 0);
    for (int z : f.zeros.boundary_points) f.partial[std::size_t(rim_of[std::size_t(z)] - 1)] = 1;
    f.levels = patches::critical_levels_with_rims(f.F, f.zeros, loops, f.partial, options.same_level);
    const double gap = patches::smallest_gap(f.levels);
    if (f.levels.empty() || gap < options.min_gap) {
      failures += "; critical levels " + std::to_string(gap) + " apart (thinner than min_gap)";
      continue;
    }
    f.w1.resize(n);
    std::vector<double> mag(n);
    for (std::size_t i = 0; i < n; ++i) f.w1[i] = -normals[i].cross(f.w2[i]), mag[i] = f.w1[i].norm();
    std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(n / 2), mag.end());
    f.I = integrate_least_squares(solver, x, f.w1, J);
    f.residual = interior_residual(lap, x, near_rim, cuts, f.I, f.w1) / (h * mag[n / 2]);
    log::detail("patches: candidate form with " + std::to_string(f.zeros.count) + " interior zeros, " +
                std::to_string(f.zeros.on_boundary) + " on the rims, " + std::to_string(f.levels.size()) +
                " critical levels, smallest gap " + std::to_string(gap) + ", integration residual " +
                std::to_string(f.residual) + " spacing·|ω|");
    any_zeros = true;
    if (f.residual < options.max_residual) {
      try {
        finish(cloud, grad, hb, cuts, rim_of, options, f, timer, out);
        return;
      } catch (const Error& e) {
        failures += std::string("; ") + e.what();
        continue;
      }
    }
    rest.push_back(std::move(f));
  }
  std::sort(rest.begin(), rest.end(), [](const Candidate& a, const Candidate& b) { return a.residual < b.residual; });
  for (const Candidate& f : rest) {
    if (f.residual > options.fail_residual) break;
    try {
      finish(cloud, grad, hb, cuts, rim_of, options, f, timer, out);
      return;
    } catch (const Error& e) {
      failures += std::string("; ") + e.what();
    }
  }
  if (!any_zeros)
    throw Error("patches: no combination of the handle forms has the " + std::to_string(2 * g - 2 + b) +
                " zeros (2g - 2 + b, rim zeros counting one half) a genus-" + std::to_string(g) + " surface with " +
                std::to_string(b) + " boundaries requires, with critical levels at least " +
                std::to_string(options.min_gap) + " of the period apart" + failures);
  if (!rest.empty() && rest.front().residual > options.fail_residual)
    throw Error("patches: every candidate 1-form integrates with an rms residual of at least " +
                std::to_string(rest.front().residual) + " spacing·|ω| (bound " + std::to_string(options.fail_residual) +
                "): the harmonic forms are not co-closed; resample more densely or use fewer operator neighbours" +
                failures);
  throw Error("patches: no candidate 1-form decomposes into cylinders" + failures);
}

}  // namespace ps::param
