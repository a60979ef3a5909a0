#pragma once
// Cracks on the deformed surface (paper §4.3: cracks are segments in the parameter domain; here they are
// mapped back to 3-D for viewing): every crack point at x = Σ φ_I(θ) (X̄_I + u_I), evaluated just left and
// just right of the crack line, the curve at the mean of both faces and the opening |x_left − x_right|.
#include <vector>

#include "core/fracture/crack.h"
#include "core/io/point_data.h"
#include "core/shell/shell.h"

namespace ps::fracture {

struct CrackCurve {
  int crack = 0;                 // index in the cracks
  int patch = 0;                 // patch of this piece
  std::vector<Vec2> theta;       // the piece's points
  std::vector<Vec3> position;    // mean of the two faces, deformed
  std::vector<double> opening;   // distance between the two faces
};

// One curve per crack piece.
std::vector<CrackCurve> crack_curves(const std::vector<Crack>& cracks, const shell::Shell& shell);

// The curves as ParaView data: every crack point a vertex (arrays crack (1-based), patch (0-based), opening,
// theta) and every piece a polyline of kind io::line_kind::crack tagged with its crack (1-based).
io::PointData crack_curve_data(const std::vector<CrackCurve>& curves);

}  // namespace ps::fracture
