#pragma once
// The reference (undeformed) middle surface x̄(θ) = Σ_I φ_I(θ) X̄_I (paper eq. 2), isoparametric with the
// displacement field: the nodal positions X̄_I are fitted by least squares to the ORIGINAL cloud points
// at their parameters θ_p, min Σ_p |Σ_I φ_I(θ_p) X̄_I − x_p|². A tiny Tikhonov term pulls each X̄_I toward
// the φ-weighted mean of the points it influences, so a node that sees almost no points stays defined
// (its size is reported: it is 1e-10 of the data term, negligible where the fit is well posed).
#include <vector>

#include "core/common/types.h"
#include "core/shell/mls_basis.h"

namespace ps::shell {

struct FitReport {
  double rms = 0;           // rms of |x̄(θ_p) − x_p| over the cloud
  double max = 0;           // largest of them
  int worst_point = -1;     // cloud index of the largest
  double relative_rms = 0;  // rms / bounding-box diagonal
  double seconds = 0;
};

struct ReferenceFit {
  std::vector<Vec3> nodal;   // X̄_I
  FitReport report;
};

// shapes[p]: the shape values at cloud point p (only N is used). node_count: number of nodes.
ReferenceFit fit_reference_surface(const Points& positions, const std::vector<ShapeValues>& shapes, int node_count);

}  // namespace ps::shell
