#pragma once
// Clouds on a rectangle that the product's blue-noise generators did not make: a jittered grid, i.i.d.
// uniform points, and a grid with Gaussian noise. Each keeps exact points on the four sides (so that
// conditions sit on the edge) and maps (u, v) ∈ [0, 1]² to the surface; the shell then runs on the
// parameterization core/param computes for the cloud.
#include <functional>
#include <string>
#include <vector>

#include "core/common/types.h"
#include "core/pointcloud/cloud.h"

namespace ps::shell::testing {

enum class Sampling { jittered, random, noisy };
std::string to_string(Sampling s);

struct SampledRectangle {
  pointcloud::Cloud cloud;
  std::vector<int> edge;          // points on the four sides
  std::vector<std::vector<int>> sides;  // u = 0, u = 1, v = 0, v = 1
};

// About n points, nu : nv = aspect along (u, v). jittered: each interior grid point moved by up to ±30 % of
// the spacing per axis; random: i.i.d. uniform interior points; noisy: Gaussian noise of σ = 10 % of the
// spacing. `map` gives the surface point and `normal` its normal (for the parameterization).
SampledRectangle sample_rectangle(Sampling kind, int n, double aspect, unsigned seed,
                                  const std::function<Vec3(double, double)>& map,
                                  const std::function<Vec3(double, double)>& normal);

}  // namespace ps::shell::testing
