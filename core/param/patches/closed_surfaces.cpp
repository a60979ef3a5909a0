// Closed genus g >= 2 (paper §3.2 "From 1-form to parameters"): ω2 an integer combination of the basis
// forms (its integral curves of ω1 close), θ2 circle valued, cut into cylinders at its 2g − 2 zeros' levels.
#include <algorithm>
#include <limits>
#include <string>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/param/integrate.h"
#include "core/param/patches.h"
#include "core/param/patches/internal.h"
#include "core/param/zeros.h"
#include "core/pointcloud/cloud.h"

namespace ps::param {

using patches::LevelForm;

namespace {

struct Form {
  std::vector<int> c;
  Eigen::VectorXd F;   // θ2 = Σ c_j f_j (jump c_j across cut j)
  Points w2;           // ω2 = Σ c_j ω_j
  ZeroPoints zeros;
  std::vector<double> levels;
  double gap = 0;
};

}  // namespace

void decompose_into_patches(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                            const HomologyBasis& hb, const PatchOptions& options, const HarmonicOptions& solver_options,
                            Parameterization& out) {
  log::ScopedTimer timer("patch decomposition (genus >= 2)");
  const int g = hb.genus, g2 = 2 * g;
  const std::size_t n = cloud.size();
  require(g >= 2, "patches: the decomposition into cylinders is for closed surfaces of genus >= 2");
  require(int(hb.functions.size()) == g2 && int(hb.forms.size()) == g2 && int(hb.cuts.size()) == g2,
          "patches: the homology basis lacks its forms");
  const Points& x = cloud.positions();
  const Points& normals = cloud.normals();
  const double h = cloud.spacing();

  // === 1. The form: ω2 with integer periods (closed integral curves of ω1), 2g − 2 zeros.
  std::vector<std::vector<int>> candidates;
  if (!options.form.empty()) {
    require(int(options.form.size()) == g2, "parameterization: a genus-" + std::to_string(g) + " surface needs " +
                                                std::to_string(g2) + " integer coefficients for the form (got " +
                                                std::to_string(options.form.size()) + ")");
    require(std::any_of(options.form.begin(), options.form.end(), [](int v) { return v != 0; }),
            "parameterization: the form's coefficients are all zero");
    candidates.push_back(options.form);
  } else {
    // Every combination with coefficients in {-1, 0, 1} (up to sign), most uniform |ω| first: a single
    // basis form is dual to a loop on one handle and nearly vanishes on the others (measured on the double
    // torus: θ2 varies by 1e-4 of its period over the far handle, both zeros sit there, λ is huge there).
    candidates = patches::uniform_integer_combinations(hb.forms, 6);
  }
  // Each admissible candidate is integrated (θ1 = ∫ω1, ω1 = −*ω2, least squares on the surface cut along
  // every homology loop, periods unknown; one factorization for all). The rms residual of that fit says
  // whether ω1 is closed, i.e. ω2 co-closed: a form built on a cut with label conflicts (homology.h,
  // label_conflicts) is not, and its map came out with a distortion of 3 (8,000-point double torus, seed
  // 2: residual 0.29 spacing·|ω| against 0.004 for the other forms). The first candidate (most uniform)
  // with a small residual is kept, else the one with the smallest.
  std::vector<EdgeJumps> J;
  for (const Cut& cut : hb.cuts) J.push_back(jumps_from_cut(lap, cut));
  const HarmonicSolver solver(lap, {}, solver_options);
  Form best;
  best.gap = -1;
  Points w1;
  Integral I1;
  double best_residual = std::numeric_limits<double>::infinity();
  std::string failures;
  for (const auto& c : candidates) {
    Form f;
    f.c = c;
    f.F = Eigen::VectorXd::Zero(Eigen::Index(n));
    f.w2.assign(n, Vec3::Zero());
    for (int j = 0; j < g2; ++j) {
      if (c[std::size_t(j)] == 0) continue;
      f.F += double(c[std::size_t(j)]) * hb.functions[std::size_t(j)];
      for (std::size_t i = 0; i < n; ++i) f.w2[i] += double(c[std::size_t(j)]) * hb.forms[std::size_t(j)][i];
    }
    try {
      f.zeros = find_zeros(cloud, f.w2, 2 * g - 2);
    } catch (const Error& e) {
      failures += std::string("; ") + e.what();
      continue;
    }
    f.levels = patches::critical_levels(f.F, f.zeros, options.same_level);
    f.gap = patches::smallest_gap(f.levels);
    if (f.gap < options.min_gap) {
      failures += "; critical levels " + std::to_string(f.gap) + " apart (thinner than min_gap)";
      continue;
    }
    Points v(n);
    std::vector<double> mag(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = -normals[i].cross(f.w2[i]), mag[i] = v[i].norm();
    std::nth_element(mag.begin(), mag.begin() + std::ptrdiff_t(n / 2), mag.end());
    Integral I = integrate_least_squares(solver, x, v, J);
    const double residual = I.rms_residual / (h * mag[n / 2]);
    log::detail("patches: candidate form with " + std::to_string(f.levels.size()) + " critical levels, smallest gap " +
                std::to_string(f.gap) + ", integration residual " + std::to_string(residual) + " spacing·|ω|");
    if (residual < best_residual) {
      best_residual = residual;
      best = std::move(f);
      w1 = std::move(v);
      I1 = std::move(I);
    }
    if (residual < options.max_residual) break;
  }
  if (best.gap < 0)
    throw Error("patches: no combination of the basis forms has the " + std::to_string(2 * g - 2) +
                " zeros a genus-" + std::to_string(g) + " surface requires, with critical levels at least " +
                std::to_string(options.min_gap) + " of the period apart" + failures);
  if (best_residual > options.fail_residual)
    throw Error("patches: every candidate 1-form integrates with an rms residual of at least " +
                std::to_string(best_residual) + " spacing·|ω| (bound " + std::to_string(options.fail_residual) +
                "): the harmonic forms are not co-closed, most likely because two strands of a homology loop run "
                "closer than the cut band and its labels conflict; resample more densely or use fewer operator "
                "neighbours");
  LevelForm level;
  level.F = best.F;
  level.circular = true;
  level.w1 = std::move(w1);
  level.w2 = best.w2;
  level.T1 = I1.theta;
  level.p1 = I1.periods;
  for (int c : best.c) level.c2.push_back(double(c));
  for (const ZeroPoint& z : best.zeros.zeros) level.zeros.push_back(z.point);
  level.levels = best.levels;
  const double sigma = patches::cut_into_cylinders(cloud, grad, hb.cuts, level, options, out);
  // Periods of ω on the loops: ∮_{γ_i} (Σ_j p_j ω_j) = Σ_j I_ij p_j.
  out.periods.clear();
  const Eigen::MatrixXd I = hb.intersection.cast<double>();
  Eigen::VectorXd P1(g2), C2(g2);
  for (int c = 0; c < g2; ++c) P1[c] = I1.periods[std::size_t(c)], C2[c] = double(best.c[std::size_t(c)]);
  for (int i = 0; i < g2; ++i) out.periods.push_back({sigma * I.row(i).dot(P1), sigma * I.row(i).dot(C2)});
  out.basis = hb.forms;
  out.combination.assign(I1.periods.begin(), I1.periods.end());  // ω1 = Σ p_j ω_j: the form with the same periods
  for (double& c : out.combination) c *= sigma;
  timer.set_extra(std::to_string(out.patches.size()) + " cylinders, " + std::to_string(out.seams.size()) + " seams, " +
                  std::to_string(level.levels.size()) + " critical levels");
}

}  // namespace ps::param
