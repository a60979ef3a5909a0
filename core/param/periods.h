#pragma once
// Periods of 1-forms on loops and the normalized period matrix (docs/param.md; Riemann bilinear relations:
// for a canonical homology basis (a_k, b_k) and holomorphic forms normalized by ∮_{a_k} φ_l = δ_kl, the
// matrix Ω_kl = ∮_{b_k} φ_l is symmetric with positive-definite imaginary part). Computed from line
// integrals along the traced loops, independently of how the forms were solved: a correctness check of
// the loops, the cuts and the forms together. Genus 1: Ω = τ, the modulus of the torus.
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"

namespace ps::pointcloud {
class Cloud;
}

namespace ps::param {

struct HomologyBasis;
struct Loop;

// ∮ field · dx along the closed polyline (midpoint rule, field interpolated at each segment midpoint).
double line_integral(const pointcloud::Cloud& cloud, const Loop& loop, const std::vector<Vec3>& field);

struct PeriodMatrix {
  Eigen::MatrixXcd periods;      // loops × forms: ∮_i ω_j + i ∮_i *ω_j of the holomorphic φ_j = ω_j + i *ω_j
  Eigen::MatrixXcd omega;        // g × g normalized period matrix in the canonical basis
  double asymmetry = 0;          // |Ω - Ωᵀ| / |Ω| (Frobenius)
  double min_imaginary_eigenvalue = 0;  // of (Im Ω + Im Ωᵀ)/2
};

// From the basis' harmonic forms ω_j (and *ω_j = n × ω_j with the cloud's normals), its loops and its
// symplectic change of basis (the canonical a/b rows).
PeriodMatrix period_matrix(const pointcloud::Cloud& cloud, const HomologyBasis& basis);

// The modulus τ brought into the fundamental region of SL(2, Z) (|Re τ| ≤ ½, |τ| ≥ 1): equal for every
// choice of homology basis of the same torus. A rectangular torus with side ratio ρ ≤ 1 gives i/ρ.
std::complex<double> reduce_modulus(std::complex<double> tau);

}  // namespace ps::param
