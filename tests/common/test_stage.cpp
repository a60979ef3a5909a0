// Lazy stages: computed on first request, cached per key, recomputed when the key changes, counted.
#include <gtest/gtest.h>

#include "core/common/stage.h"

namespace ps {

TEST(Stage, ComputesOnceAndCounts) {
  reset_stage_counts();
  Lazy<int> s("test_stage_a");
  int calls = 0;
  StageKey k;
  k.add("k", 16);
  EXPECT_FALSE(s.ready(k));
  EXPECT_EQ(s.get(k, [&] { return ++calls; }), 1);
  EXPECT_EQ(s.get(k, [&] { return ++calls; }), 1);
  EXPECT_TRUE(s.ready(k));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(stage_count("test_stage_a"), 1);
}

TEST(Stage, ParameterChangeRecomputesAndChangesVersion) {
  reset_stage_counts();
  Lazy<double> s("test_stage_b");
  StageKey a, b;
  a.add("k", 16);
  b.add("k", 30);
  s.get(a, [] { return 1.0; });
  auto v1 = s.version();
  EXPECT_EQ(s.get(b, [] { return 2.0; }), 2.0);
  EXPECT_NE(s.version(), v1);
  EXPECT_EQ(stage_count("test_stage_b"), 2);
  // Capacity 1: going back recomputes.
  EXPECT_EQ(s.get(a, [] { return 3.0; }), 3.0);
  EXPECT_EQ(stage_count("test_stage_b"), 3);
}

TEST(Stage, CapacityKeepsSeveralKeys) {
  reset_stage_counts();
  Lazy<int> s("test_stage_c", log::Level::verbose, 2);
  StageKey a, b;
  a.add("k", 1);
  b.add("k", 2);
  s.get(a, [] { return 1; });
  s.get(b, [] { return 2; });
  EXPECT_EQ(s.get(a, [] { return 99; }), 1);
  EXPECT_EQ(stage_count("test_stage_c"), 2);
  s.purge();
  EXPECT_FALSE(s.ready(a));
}

TEST(Stage, DownstreamKeyCarriesUpstreamVersion) {
  // A downstream stage keyed on the upstream version recomputes exactly when the upstream does.
  reset_stage_counts();
  Lazy<int> up("test_up"), down("test_down");
  auto get_down = [&](int k) {
    StageKey ku;
    ku.add("k", k);
    int u = up.get(ku, [&] { return k * 10; });
    StageKey kd;
    kd.add("up", up.version());
    return down.get(kd, [&] { return u + 1; });
  };
  EXPECT_EQ(get_down(1), 11);
  EXPECT_EQ(get_down(1), 11);
  EXPECT_EQ(stage_count("test_down"), 1);
  EXPECT_EQ(get_down(2), 21);
  EXPECT_EQ(stage_count("test_up"), 2);
  EXPECT_EQ(stage_count("test_down"), 2);
}

TEST(Stage, ThrowingComputationCachesNothing) {
  reset_stage_counts();
  Lazy<int> s("test_throw");
  EXPECT_THROW(s.get([]() -> int { throw std::runtime_error("x"); }), std::runtime_error);
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(stage_count("test_throw"), 0);
  EXPECT_EQ(s.get([] { return 5; }), 5);
}

}  // namespace ps
