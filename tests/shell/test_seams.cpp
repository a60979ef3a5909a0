// Supports reaching across seams (paper §4.2, Fig. 8c): on the open cylinder (a periodic seam of one
// patch) the shape functions and the reference surface are continuous across the seam; on a plate split
// into two patches (glued by a translation, or by a point reflection θ_b = −θ_a + t) the shape functions
// equal those of the same plate as one patch, node for node, with derivatives transformed by the map.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <random>

#include "core/common/error.h"
#include "core/shell/discretization.h"
#include "core/shell/seam_map.h"
#include "tests/shell/analytic_param.h"

namespace ps::shell {
namespace {

TEST(Seams, MapsBothWaysAndIntervals) {
  auto s = testing::two_patch_plate(1000, true);
  const std::vector<SeamMap> maps = seam_maps(s.param);
  ASSERT_EQ(maps.size(), 2u);
  for (const SeamMap& m : maps) {
    const Vec2 t(0.3, 0.7);
    EXPECT_LT((m.inverse(m.apply(t)) - t).norm(), 1e-14);
  }
  EXPECT_EQ(maps[1].from_patch, 1);
  EXPECT_EQ(maps[1].side, 1);
  EXPECT_DOUBLE_EQ(maps[1].lo, 0);
  EXPECT_DOUBLE_EQ(maps[1].hi, 1);
  // θ = (0.9, 0.2) in patch 0 is the point (0.9, 0.2); seen from patch 1 it is (6 − 0.9, 1 − 0.2).
  EXPECT_LT((maps[0].apply(Vec2(0.9, 0.2)) - Vec2(5.1, 0.8)).norm(), 1e-14);
  param::Parameterization bad = s.param;
  bad.seams[0].rotation << 2, 0, 0, 1;
  EXPECT_THROW(seam_maps(bad), Error);
  bad = s.param;
  bad.seams[0].patch_b = 7;
  EXPECT_THROW(seam_maps(bad), Error);
}

TEST(Seams, CylinderShapeFunctionsAreContinuousAcrossTheSeam) {
  auto s = testing::open_cylinder(1, 2, 6000);
  DiscretizationOptions o;
  o.target_nodes = 300;
  const Discretization d = discretize(*s.cloud, s.param, o);
  const double period = s.param.patches[0].domain.max().x();
  const double eps = 1e-7;
  auto by_node = [](const ShapeValues& v) {
    std::map<int, std::array<double, 6>> m;
    for (int k = 0; k < v.size(); ++k) m[v.nodes[std::size_t(k)]] = {v.N[k], v.N1[k], v.N2[k], v.N11[k], v.N12[k], v.N22[k]};
    return m;
  };
  int crossing = 0;
  for (double z : {-0.93, -0.4, 0.0, 0.37, 0.88}) {
    const ShapeValues a = d.evaluate(0, Vec2(eps, z)), b = d.evaluate(0, Vec2(period - eps, z));
    const auto ma = by_node(a), mb = by_node(b);
    // The same nodes (those near both sides), with the same values and derivatives.
    for (const auto& [node, va] : ma) {
      const auto it = mb.find(node);
      const double tiny = std::abs(va[0]) + std::abs(va[1]) * 1e-3;
      if (it == mb.end()) {
        EXPECT_LT(tiny, 1e-5) << "node " << node << " only on one side";
        continue;
      }
      for (int c = 0; c < 6; ++c) EXPECT_NEAR(va[std::size_t(c)], it->second[std::size_t(c)], 1e-4 * (1 + std::abs(va[std::size_t(c)])));
      if (std::abs(d.nodes[std::size_t(node)].theta.x() - eps) > period / 2) ++crossing;
    }
    // The reference surface and its tangents agree too.
    EXPECT_LT((d.reference_position(a) - d.reference_position(b)).norm(), 1e-6);
    EXPECT_LT((a.combine(a.N1, d.reference) - b.combine(b.N1, d.reference)).norm(), 1e-5);
    EXPECT_LT((a.combine(a.N11, d.reference) - b.combine(b.N11, d.reference)).norm(), 1e-4);
    EXPECT_LT((d.reference_position(a) - s.surface(0, Vec2(0, z))).norm(), 1e-3);
  }
  EXPECT_GT(crossing, 10) << "nodes from the far side of the seam must reach points near θ1 = 0";
  // Without the seam, points next to θ1 = 0 see only their own side: the shape functions differ.
  param::Parameterization cut = s.param;
  cut.seams.clear();
  const Discretization e = discretize(*s.cloud, cut, o);
  const ShapeValues a = e.evaluate(0, Vec2(eps, 0.0)), b = e.evaluate(0, Vec2(period - eps, 0.0));
  std::vector<int> common;
  for (int n : a.nodes)
    if (std::find(b.nodes.begin(), b.nodes.end(), n) != b.nodes.end()) common.push_back(n);
  EXPECT_TRUE(common.empty());
}

// Two patches vs one: identical nodes (spacing 0.1 on unit patches and on the 2 × 1 plate), identical
// shape functions at the same physical point.
void compare_with_single_patch(bool reflect) {
  auto two = testing::two_patch_plate(4000, reflect);
  auto one = testing::plate(2, 1, 4000);
  DiscretizationOptions o;
  o.spacing = 0.1;
  const Discretization d2 = discretize(*two.cloud, two.param, o);
  const Discretization d1 = discretize(*one.cloud, one.param, o);
  ASSERT_EQ(d1.node_count(), 200);
  ASSERT_EQ(d2.node_count(), 200);
  const param::Seam& seam = two.param.seams[0];
  // physical (x ∈ [0, 2], y ∈ [0, 1]) → single-plate θ and two-patch (patch, θ)
  auto physical_of = [&](const Node& n) -> Vec2 {
    return n.patch == 0 ? n.theta : Vec2(seam.rotation.transpose() * (n.theta - seam.translation));
  };
  std::map<std::pair<long, long>, int> single;   // node by rounded physical position
  auto key = [](const Vec2& p) { return std::make_pair(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6)); };
  for (int I = 0; I < d1.node_count(); ++I) single[key(d1.nodes[std::size_t(I)].theta + Vec2(1, 0.5))] = I;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int across = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec2 p(0.6 + 0.8 * u(rng), u(rng));   // a band around the seam x = 1
    const int patch = p.x() <= 1 ? 0 : 1;
    const Vec2 t = patch == 0 ? p : Vec2(seam.rotation * p + seam.translation);
    const ShapeValues v2 = d2.evaluate(patch, t);
    const ShapeValues v1 = d1.evaluate(0, p - Vec2(1, 0.5));
    ASSERT_EQ(v1.size(), v2.size());
    // derivative factor: ∂/∂θ_b = R ∂/∂x with R = ±I here; second derivatives unchanged.
    const double f = patch == 1 && reflect ? -1.0 : 1.0;
    for (int a = 0; a < v2.size(); ++a) {
      const Node& n = d2.nodes[std::size_t(v2.nodes[std::size_t(a)])];
      if (n.patch != patch) ++across;
      const auto it = single.find(key(physical_of(n)));
      ASSERT_NE(it, single.end());
      int b = 0;
      while (b < v1.size() && v1.nodes[std::size_t(b)] != it->second) ++b;
      ASSERT_LT(b, v1.size());
      EXPECT_NEAR(v2.N[a], v1.N[b], 1e-12);
      EXPECT_NEAR(v2.N1[a], f * v1.N1[b], 1e-9);
      EXPECT_NEAR(v2.N2[a], f * v1.N2[b], 1e-9);
      EXPECT_NEAR(v2.N11[a], v1.N11[b], 1e-6);
      EXPECT_NEAR(v2.N12[a], v1.N12[b], 1e-6);
      EXPECT_NEAR(v2.N22[a], v1.N22[b], 1e-6);
    }
  }
  EXPECT_GT(across, 500);   // 748 node contributions of 300 points come from the other patch
  // The fitted surfaces agree (both planes, fitted exactly).
  EXPECT_LT(d2.fit.rms, 1e-10);
}

TEST(Seams, TwoPatchesByTranslationEqualOnePatch) { compare_with_single_patch(false); }
TEST(Seams, TwoPatchesByPointReflectionEqualOnePatch) { compare_with_single_patch(true); }

// Torus: the four corners of the fundamental rectangle are one point. A point next to a corner needs the
// nodes of the diagonal quadrant, two seams away; with them the shape functions agree at all four corners.
TEST(Seams, TorusCornersSeeAllFourQuadrants) {
  auto s = testing::torus(2, 1, 8000);
  DiscretizationOptions o;
  o.target_nodes = 300;
  const Discretization d = discretize(*s.cloud, s.param, o);
  const Eigen::AlignedBox2d box = s.param.patches[0].domain;
  const double e = 1e-7;
  const Vec2 lo = box.min(), hi = box.max();
  const Vec2 corners[4] = {Vec2(lo.x() + e, lo.y() + e), Vec2(hi.x() - e, lo.y() + e), Vec2(lo.x() + e, hi.y() - e),
                           Vec2(hi.x() - e, hi.y() - e)};
  std::vector<ShapeValues> v;
  for (const Vec2& c : corners) v.push_back(d.evaluate(0, c));
  auto sorted = [](std::vector<int> n) {
    std::sort(n.begin(), n.end());
    return n;
  };
  for (int k = 1; k < 4; ++k) {
    EXPECT_EQ(sorted(v[std::size_t(k)].nodes), sorted(v[0].nodes)) << "corner " << k;
    EXPECT_LT((d.reference_position(v[std::size_t(k)]) - d.reference_position(v[0])).norm(), 1e-5);
    EXPECT_LT((v[std::size_t(k)].combine(v[std::size_t(k)].N1, d.reference) - v[0].combine(v[0].N1, d.reference)).norm(), 1e-4);
  }
  // The corner is the inner equator point (R − r, 0, 0) (u = 0, w = ±W/2 ↔ v = ±π).
  EXPECT_LT((d.reference_position(v[0]) - Vec3(1, 0, 0)).norm(), 2e-3);
  // Nodes from every quadrant: their cells lie near each of the four corners.
  int quadrants = 0;
  for (int qx = 0; qx < 2; ++qx)
    for (int qy = 0; qy < 2; ++qy) {
      bool found = false;
      for (int n : v[0].nodes) {
        const Vec2 t = d.nodes[std::size_t(n)].theta;
        if ((t.x() > box.center().x()) == bool(qx) && (t.y() > box.center().y()) == bool(qy)) found = true;
      }
      quadrants += found ? 1 : 0;
    }
  EXPECT_EQ(quadrants, 4);
  // λ varies 3× around the tube: the tree is graded and still balanced, the fit good.
  EXPECT_TRUE(d.tree.balanced());
  EXPECT_GE(d.tree.max_depth(), 1);
  EXPECT_LT(d.fit.relative_rms, 1e-3);
}

}  // namespace
}  // namespace ps::shell
