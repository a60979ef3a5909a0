#pragma once
// Genus 1 (paper §3.2 with Σ = {a, b}, the two homology loops from the fair Morse function): two periodic
// harmonic functions f_a, f_b (jump 1 across each cut, eq. 1), their gradients ∇f_a, ∇f_b (the basis of
// harmonic 1-forms), the holomorphic form ω = ω1 + i *ω1 with ω1 = c_a ∇f_a + c_b ∇f_b, and its
// integral θ by least squares with the four periods as unknowns. The periods on the two loops span the
// lattice; θ is rotated so that the longer period is real, then the fundamental parallelogram is the
// single patch (kind "torus") and its opposite sides are glued by the two lattice translations.
// The modulus τ = (short period)/(long period), |τ| ≤ 1; for a torus of revolution τ = i r/√(R² - r²).
#include <complex>
#include <string>
#include <vector>

#include "core/param/chart.h"
#include "core/param/cut.h"
#include "core/param/harmonic.h"

namespace ps::param {

struct TorusChart {
  Chart chart;
  std::complex<double> tau;           // modulus, |τ| ≤ 1, Im τ > 0
  std::vector<Points> basis;          // ∇f_a, ∇f_b
  std::vector<double> combination;    // (c_a, c_b)
};

// Lagrange–Gauss reduction of a lattice basis: returns (u, w) spanning the same lattice with |u| ≤ |w| and
// |Re(w / u)| ≤ ½ (the homology loops the Morse function gives need not be a reduced basis: a torus cut
// along a and a + b has periods Pa, Pa + Pb, and τ would come out as τ/(1 + τ²) without this).
std::pair<std::complex<double>, std::complex<double>> reduce_lattice(std::complex<double> a, std::complex<double> b);

// combine: (c_a, c_b), empty for (1, 0) (on a torus every real combination is a complex multiple of
// the same holomorphic form, so the conformal factor's uniformity does not depend on it).
TorusChart torus_to_parallelogram(const pointcloud::Cloud& cloud, const Laplacian& lap, const GradientOperator& grad,
                                  const Cut& cut_a, const Cut& cut_b, const std::vector<double>& combine,
                                  const HarmonicOptions& options);

}  // namespace ps::param
