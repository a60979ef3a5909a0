#include "tests/shell/sampled_clouds.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ps::shell::testing {

std::string to_string(Sampling s) {
  switch (s) {
    case Sampling::jittered: return "jittered";
    case Sampling::random: return "random";
    case Sampling::noisy: return "noisy";
  }
  return "?";
}

SampledRectangle sample_rectangle(Sampling kind, int n, double aspect, unsigned seed,
                                  const std::function<Vec3(double, double)>& map,
                                  const std::function<Vec3(double, double)>& normal) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const int nv = std::max(3, int(std::lround(std::sqrt(n / aspect))));
  const int nu = std::max(3, int(std::lround(nv * aspect)));
  const double du = 1.0 / (nu - 1), dv = 1.0 / (nv - 1);
  std::vector<Vec2> uv;
  auto interior = [&](double u, double v) {
    return Vec2(std::clamp(u, 0.25 * du, 1 - 0.25 * du), std::clamp(v, 0.25 * dv, 1 - 0.25 * dv));
  };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const bool side = i == 0 || j == 0 || i == nu - 1 || j == nv - 1;
      const Vec2 g(i == nu - 1 ? 1.0 : i * du, j == nv - 1 ? 1.0 : j * dv);
      if (side) {
        uv.push_back(g);
      } else if (kind == Sampling::jittered) {
        uv.push_back(interior(g.x() + 0.6 * du * (uniform(rng) - 0.5), g.y() + 0.6 * dv * (uniform(rng) - 0.5)));
      } else if (kind == Sampling::noisy) {
        uv.push_back(interior(g.x() + 0.1 * du * gauss(rng), g.y() + 0.1 * dv * gauss(rng)));
      } else {
        uv.push_back(interior(uniform(rng), uniform(rng)));
      }
    }
  SampledRectangle out;
  Points x, nrm;
  for (std::size_t k = 0; k < uv.size(); ++k) {
    const double u = uv[k].x(), v = uv[k].y();
    x.push_back(map(u, v));
    nrm.push_back(normal(u, v).normalized());
    const int id = int(k);
    const bool s[4] = {u == 0, u == 1, v == 0, v == 1};
    if (s[0] || s[1] || s[2] || s[3]) out.edge.push_back(id);
    out.sides.resize(4);
    for (int q = 0; q < 4; ++q)
      if (s[q]) out.sides[std::size_t(q)].push_back(id);
  }
  out.cloud = pointcloud::Cloud(std::move(x), std::move(nrm));
  return out;
}

}  // namespace ps::shell::testing
