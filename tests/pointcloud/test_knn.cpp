// kNN and radius queries agree with brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/pointcloud/knn.h"

namespace ps::pointcloud {

TEST(Knn, AgreesWithBruteForce) {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Points pts(2000);
  for (auto& p : pts) p = Vec3(u(g), u(g), u(g));
  KdTree tree(pts);
  for (int q = 0; q < 50; ++q) {
    Vec3 x(u(g), u(g), u(g));
    std::vector<std::pair<double, int>> all;
    for (int i = 0; i < int(pts.size()); ++i) all.emplace_back((pts[i] - x).squaredNorm(), i);
    std::sort(all.begin(), all.end());
    std::vector<int> got = tree.knn(x, 12);
    ASSERT_EQ(got.size(), 12u);
    for (int k = 0; k < 12; ++k) EXPECT_EQ(got[k], all[k].second);
    std::vector<int> rad = tree.radius(x, 0.2);
    std::size_t expect = std::count_if(all.begin(), all.end(), [](auto& a) { return a.first <= 0.04; });
    EXPECT_EQ(rad.size(), expect);
    EXPECT_EQ(tree.nearest(x), all[0].second);
  }
}

TEST(Knn, NeighboursExcludeSelf) {
  Points pts;
  for (int i = 0; i < 30; ++i) pts.emplace_back(i, 0, 0);
  KdTree tree(pts);
  Neighbours nb = compute_neighbours(tree, pts, 2);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NE(nb.of(i)[j], int(i));
  EXPECT_EQ(nb.of(10)[0] + nb.of(10)[1], 20);  // 9 and 11
  EXPECT_DOUBLE_EQ(nb.dist_of(10)[0], 1.0);
  EXPECT_THROW(compute_neighbours(tree, pts, 30), std::exception);
}

}  // namespace ps::pointcloud
