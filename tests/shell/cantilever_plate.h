#pragma once
// The default scenario's model as a test fixture (tests and the frame-time benchmark share it): a
// 1 m × 0.5 m aluminium plate (E = 7e10, ν = 0.33, t = 2 mm, ρ = 2700, Rayleigh α_M = 2) with its analytic
// parameterization, clamped along x = −0.5 (`edge`), pulled down at its two free corners (`corners`: the
// points within 3 cm of (0.5, ±0.25)); `tip` is the point nearest (0.5, 0.25).
#include <vector>

#include "core/shell/shell.h"
#include "tests/shell/analytic_param.h"

namespace ps::shell::testing {

struct CantileverPlate {
  AnalyticShape shape;
  std::vector<int> edge, corners;
  int tip = -1;
  explicit CantileverPlate(int points);
  // Material and damping as above, `nodes` simulation nodes, cubic basis; solver choices are the caller's.
  ShellOptions options(bool nonlinear, int nodes) const;
  // Clamps the edge and pulls each corner selection down by 2 N in total, ramped over 0.1 s then held.
  void load(Shell& s) const;
};

}  // namespace ps::shell::testing
