#pragma once
// Laplace–Beltrami operators on a point cloud (paper §3.3 "Approximating the Laplacian"; docs/param.md).
// Both are returned in the same symmetric form: a stiffness matrix L (positive semidefinite, rows sum to
// zero, so constants are in its null space) and a diagonal mass. The Laplacian of f at point i is
// Δf(i) ≈ -(L f)_i / mass_i; harmonic functions solve L f = 0 at the free points.
#include <memory>
#include <string>

#include <Eigen/Sparse>

#include "core/pointcloud/cloud.h"

namespace ps::param {

struct HarmonicFactorCache;  // harmonic.cpp

struct Laplacian {
  Eigen::SparseMatrix<double> L;   // n × n, symmetric, PSD, L·1 = 0
  Eigen::VectorXd mass;            // lumped mass (an area per point for "robust"; not an area for "umbrella")
  std::string kind;                // "robust" | "umbrella"
  int k = 0;                       // neighbours used
  // Factorizations of L's free blocks made by HarmonicSolver, kept with the operator so that a second
  // solver on the same L and the same fixed set reuses the factor (the homology basis and the torus map
  // both pin one point of the same robust L: 200k points, 2.8 s of CPU each). Entries are keyed by the
  // fixed set and a hash of L, so a modified copy of L never sees a stale factor (harmonic.cpp).
  mutable std::shared_ptr<HarmonicFactorCache> factors;
};

// The paper's scale-dependent umbrella operator (Desbrun et al. 1999): weights 1/|q - p| over the k
// nearest neighbours. On the symmetrized kNN graph, W_ij = 1/|e_ij|, the paper's normalized operator
// Σ ε_pq (f(q) - f(p)) equals M⁻¹(W - D) with M_ii = Σ_j W_ij, so L = D - W and mass = M give exactly the
// same harmonic functions. Its mass is not an area: it is not a consistent Laplace–Beltrami operator
// (docs/param.md measured τ -35 % on random points); kept as the paper's baseline.
Laplacian umbrella_laplacian(const pointcloud::Cloud& cloud, int k = 12);

struct RobustLaplacianOptions {
  int k = 30;                     // neighbours of each local Delaunay fan (k = 12 leaves gaps, docs/param.md)
  double mollify = 1e-5;          // intrinsic mollification, as a fraction of the mean edge length
};

// The robust point-cloud Laplacian (Sharp & Crane 2020, "A Laplacian for nonmanifold triangle meshes",
// §5.7 point clouds): project the k nearest neighbours of each point onto its tangent plane, take the
// Delaunay fan of the point in that plane, take the union of all fans (each triangle weighted 1/3, as it
// appears in up to three fans), mollify the edge lengths intrinsically, and build the cotan Laplacian
// and the lumped (barycentric) mass. Not done here: the tufted cover and intrinsic Delaunay flips (they
// make the off-diagonal weights non-positive; the cotan matrix is PSD without them). Throws ps::Error when
// the cloud is smaller than k + 1 or a point gets no fan triangle (isolated point: resample or raise k).
Laplacian robust_laplacian(const pointcloud::Cloud& cloud, const RobustLaplacianOptions& options = {});

// Either operator by name ("robust" | "umbrella"), with k neighbours.
Laplacian make_laplacian(const pointcloud::Cloud& cloud, const std::string& kind, int k);

// Connected components of the graph of L's off-diagonal entries: a component label per point.
std::vector<int> components(const Eigen::SparseMatrix<double>& L, int* count = nullptr);

}  // namespace ps::param
