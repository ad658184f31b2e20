// The minimal partition (model §1) and its guard-count guarantee.
#include <gtest/gtest.h>

#include <algorithm>

#include "error.h"
#include "partition/partition.h"
#include "test_support.h"

namespace guardspeed {
namespace {

struct RuleStats {
  int worst = 0;
  int at_chvatal = 0;  // partitions with n_g >= floor(n/3)
};

RuleStats stats_over_all_triangulations(int n, PartitionRule rule) {
  RuleStats s;
  for (const Triangulation& t : test::all_convex_triangulations(n)) {
    const Partition p = partition_polygon(n, t, rule);
    const int ng = combinatorial_guard_count(p);
    s.worst = std::max(s.worst, ng);
    s.at_chvatal += ng >= n / 3;
  }
  return s;
}

TEST(Partition, TriangulationCountsAreCatalan) {
  const int expected[] = {1430, 4862, 16796, 58786};
  for (int n = 10; n <= 13; ++n)
    EXPECT_EQ(test::all_convex_triangulations(n).size(), static_cast<std::size_t>(expected[n - 10]));
}

TEST(Partition, EveryTriangulationOfConvex10To13GonsIsValid) {
  for (int n = 10; n <= 13; ++n)
    for (PartitionRule rule : {PartitionRule::kHybrid, PartitionRule::kFewestArcs, PartitionRule::kLeafRooted}) {
      const auto all = test::all_convex_triangulations(n);
      // Check a spread of them in full (all of them for n <= 11).
      const std::size_t step = n <= 11 ? 1 : 7;
      for (std::size_t k = 0; k < all.size(); k += step)
        test::expect_valid_partition(n, all[k], partition_polygon(n, all[k], rule),
                                     "n=" + std::to_string(n) + " #" + std::to_string(k) + " " +
                                         partition_rule_name(rule));
      if (HasFailure()) return;
    }
}

TEST(Partition, FewestArcsRuleReproducesOraclesWorstCounts) {
  const int worst[] = {2, 2, 3, 3};  // docs/model.md, n = 10..13
  for (int n = 10; n <= 13; ++n) {
    const RuleStats s = stats_over_all_triangulations(n, PartitionRule::kFewestArcs);
    EXPECT_EQ(s.worst, worst[n - 10]) << "n=" << n;
    EXPECT_EQ(s.at_chvatal, 0) << "n=" << n;
  }
}

TEST(Partition, HybridRuleNeverReachesChvatalBound) {
  for (int n = 10; n <= 13; ++n) {
    const RuleStats hybrid = stats_over_all_triangulations(n, PartitionRule::kHybrid);
    EXPECT_EQ(hybrid.at_chvatal, 0) << "n=" << n;
    EXPECT_LT(hybrid.worst, n / 3) << "n=" << n;
  }
}

TEST(Partition, LeafRootedRuleReachesChvatalBoundAsOraclesSays) {
  // docs/model.md: the leaf-rooted rule hits floor(n/3) on 250 of 1430 (n=10), 550 of 4862 (n=11),
  // 0 of 16796 (n=12), worst n_g = 3 each time. A triangulation counts when some choice of
  // root leaf reaches the bound (with the smallest-index leaf alone: 70 and 165).
  const int hits[] = {250, 550, 0};
  const int smallest_leaf_hits[] = {70, 165, 0};
  for (int n = 10; n <= 12; ++n) {
    int worst = 0, some_leaf = 0, default_leaf = 0;
    for (const Triangulation& t : test::all_convex_triangulations(n)) {
      bool hit = false;
      for (int leaf : dual_tree_leaves(n, t)) {
        const int ng = combinatorial_guard_count(partition_polygon(n, t, PartitionRule::kLeafRooted, leaf));
        worst = std::max(worst, ng);
        hit |= ng >= n / 3;
      }
      some_leaf += hit;
      default_leaf += combinatorial_guard_count(partition_polygon(n, t, PartitionRule::kLeafRooted)) >= n / 3;
    }
    EXPECT_EQ(worst, 3) << "n=" << n;
    EXPECT_EQ(some_leaf, hits[n - 10]) << "n=" << n;
    EXPECT_EQ(default_leaf, smallest_leaf_hits[n - 10]) << "n=" << n;
  }
}

TEST(Partition, HybridRuleKeepsTheBoundFromEveryRootLeaf) {
  for (int n = 10; n <= 13; ++n)
    for (const Triangulation& t : test::all_convex_triangulations(n))
      for (int leaf : dual_tree_leaves(n, t)) {
        const Partition p = partition_polygon(n, t, PartitionRule::kHybrid, leaf);
        ASSERT_LT(combinatorial_guard_count(p), n / 3) << "n=" << n << " leaf " << leaf;
      }
}

TEST(Partition, FanTriangulationsMatchOracles) {
  auto sizes = [](int n) {
    const Partition p = partition_polygon(n, test::fan_triangulation(n), PartitionRule::kFewestArcs);
    std::vector<int> s;
    for (const Piece& piece : p.pieces) s.push_back(static_cast<int>(piece.vertices.size()));
    std::sort(s.begin(), s.end());
    return s;
  };
  EXPECT_EQ(sizes(10), (std::vector<int>{6, 6}));
  EXPECT_EQ(sizes(14), (std::vector<int>{6, 6, 6}));
  EXPECT_EQ(sizes(20), (std::vector<int>{6, 6, 6, 8}));
}

TEST(Partition, SmallPolygonsAreOnePiece) {
  for (int n : {3, 4, 5, 6, 7, 8, 9}) {
    const Partition p = partition_polygon(n, test::fan_triangulation(n));
    ASSERT_EQ(p.pieces.size(), 1u) << n;
    EXPECT_EQ(p.pieces[0].leftover, n <= 5) << n;
    EXPECT_EQ(p.pieces[0].vertices.size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(p.cuts.empty());
  }
  const Partition ten = partition_polygon(10, test::fan_triangulation(10));
  EXPECT_EQ(ten.pieces.size(), 2u);
  EXPECT_EQ(combinatorial_guard_count(ten), 2);
}

TEST(Partition, GuardCountBoundsWithoutLeftover) {
  // (n-2)/6 <= n_g <= 2(n-2)/7 when there is no leftover piece; n_g < floor(n/3) always.
  for (int n = 6; n <= 400; n += 7) {
    const Partition p = partition_polygon(n, test::fan_triangulation(n));
    const int ng = combinatorial_guard_count(p);
    EXPECT_LT(ng, n / 3) << n;
    const bool leftover = std::any_of(p.pieces.begin(), p.pieces.end(), [](const Piece& x) { return x.leftover; });
    if (!leftover) {
      EXPECT_GE(6 * ng, n - 2) << n;
      EXPECT_LE(7 * ng, 2 * (n - 2)) << n;
    }
  }
}

TEST(Partition, LargeFanIsPartitionedInLinearTime) {
  const int n = 200000;  // the quadratic rule would take minutes here
  const Triangulation t = test::fan_triangulation(n);
  const Partition p = partition_polygon(n, t);
  test::expect_valid_partition(n, t, p, "fan 200000");
  EXPECT_LT(combinatorial_guard_count(p), n / 3);
}

TEST(Partition, RejectsWhatIsNotATriangulation) {
  Triangulation t = test::fan_triangulation(8);
  t.triangles.pop_back();
  EXPECT_THROW(partition_polygon(8, t), Error);
  Triangulation dup = test::fan_triangulation(8);
  dup.triangles[1] = dup.triangles[0];
  EXPECT_THROW(partition_polygon(8, dup), Error);
  EXPECT_THROW(partition_polygon(kMaxFewestArcsVertices + 1, test::fan_triangulation(kMaxFewestArcsVertices + 1),
                                 PartitionRule::kFewestArcs),
               Error);
}

}  // namespace
}  // namespace guardspeed
