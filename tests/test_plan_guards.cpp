// Guard plans of pieces (model §3) on the worked cases, and the pipeline on small n.
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/exact_geometry.h"
#include "pipeline.h"
#include "strategy/plan_guards.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using test::iota_cycle;
using test::polygon_from;

const Polygon& n9() {
  static const Polygon p = polygon_from({{"0", "0"}, {"7", "-1"}, {"13", "-1"}, {"6", "0"}, {"3", "7"},
                                         {"0", "12"}, {"3", "5"}, {"-2", "0"}, {"-5", "-5"}});
  return p;
}

TEST(PlanGuards, N9HasExactlyTheListedDiagonals) {
  const auto& p = n9();
  EXPECT_FALSE(p.reversed);
  EXPECT_EQ(twice_signed_area(p.vertices), 74);
  const auto d = piece_diagonals(p.vertices, iota_cycle(9));
  const std::vector<std::pair<int, int>> expected = {{0, 2}, {0, 3}, {0, 6}, {0, 7}, {1, 3},
                                                     {3, 5}, {3, 6}, {4, 6}, {6, 8}};
  EXPECT_EQ(d, expected);
}

TEST(PlanGuards, N9IsSplitWithoutHexagonPentagonDiagonal) {
  const auto& p = n9();
  const PiecePlan plan = plan_piece(p.vertices, iota_cycle(9));
  EXPECT_EQ(plan.geometry.reflex, (std::vector<int>{0, 3, 6}));
  EXPECT_TRUE(plan.geometry.kernel_empty());
  ASSERT_EQ(plan.plan, PlanKind::kSplit);
  ASSERT_TRUE(plan.split.has_value());
  ASSERT_EQ(plan.parts.size(), 2u);
  const std::size_t small = plan.parts[0].vertices.size(), big = plan.parts[1].vertices.size();
  EXPECT_TRUE((small == 3 && big == 8) || (small == 4 && big == 7)) << small << "+" << big;
  EXPECT_EQ(plan.parts[0].plan, PlanKind::kStatic);
  EXPECT_EQ(guard_count(plan), 2);
  // The parts tile the 9-gon.
  const Rational a0 = twice_signed_area(test::ring_of(p, plan.parts[0].vertices));
  const Rational a1 = twice_signed_area(test::ring_of(p, plan.parts[1].vertices));
  EXPECT_GT(a0, 0);
  EXPECT_GT(a1, 0);
  EXPECT_EQ(a0 + a1, 74);
  // The small side's static guard sees all of its part.
  const auto ring = test::ring_of(p, plan.parts[0].vertices);
  ASSERT_TRUE(plan.guards[0].position.has_value());
  for (const Point& v : ring) EXPECT_TRUE(segment_in_polygon(ring, *plan.guards[0].position, v));
}

TEST(PlanGuards, H1IsMobileAndH2IsStatic) {
  const Polygon h1 = polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}});
  const PiecePlan p1 = plan_piece(h1.vertices, iota_cycle(6));
  EXPECT_EQ(p1.plan, PlanKind::kMobile);
  ASSERT_EQ(p1.guards.size(), 1u);
  EXPECT_EQ(p1.guards[0].kind, GuardKind::kMobile);
  EXPECT_FALSE(p1.guards[0].position.has_value());  // no roadmap yet: no number claimed
  EXPECT_EQ(p1.geometry.star_regions.size(), 2u);

  const Polygon h2 = polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}});
  const PiecePlan p2 = plan_piece(h2.vertices, iota_cycle(6));
  EXPECT_EQ(p2.plan, PlanKind::kStatic);
  ASSERT_EQ(p2.guards.size(), 1u);
  EXPECT_EQ(p2.guards[0].kind, GuardKind::kStatic);
  for (const Point& v : h2.vertices) EXPECT_TRUE(segment_in_polygon(h2.vertices, *p2.guards[0].position, v));
}

TEST(PlanGuards, ConvexPolygonGetsOneStaticGuard) {
  const Polygon p = polygon_from({{"0", "0"}, {"5", "0"}, {"7", "3"}, {"5", "6"}, {"0", "6"}, {"-2", "3"}, {"-1", "1"}});
  const Report r = solve_polygon(p, test::paper_plan());
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_EQ(r.plans[0].plan, PlanKind::kStatic);
  EXPECT_EQ(r.guards_total, 1);
}

TEST(PlanGuards, SmallNThroughThePipeline) {
  struct Case {
    const char* name;
    std::vector<std::pair<std::string, std::string>> coords;
    std::size_t pieces;
    PlanKind first;
  };
  const std::vector<Case> cases = {
      {"n=3", {{"0", "0"}, {"1", "0"}, {"0", "1"}}, 1, PlanKind::kStatic},
      {"n=5", {{"0", "0"}, {"4", "0"}, {"4", "4"}, {"2", "1"}, {"0", "4"}}, 1, PlanKind::kStatic},
      {"n=6", {{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}}, 1, PlanKind::kMobile},
      {"n=9", {{"0", "0"}, {"7", "-1"}, {"13", "-1"}, {"6", "0"}, {"3", "7"}, {"0", "12"}, {"3", "5"}, {"-2", "0"}, {"-5", "-5"}},
       1, PlanKind::kSplit},
  };
  for (const Case& c : cases) {
    const Report r = solve_polygon(polygon_from(c.coords), test::paper_plan());
    ASSERT_EQ(r.plans.size(), c.pieces) << c.name;
    EXPECT_EQ(r.plans[0].plan, c.first) << c.name;
    EXPECT_EQ(r.partition.pieces[0].leftover, c.coords.size() <= 5) << c.name;
  }
  // n = 10: a comb with two teeth-notches; two pieces, each planned.
  const Report ten = solve_polygon(polygon_from({{"0", "0"}, {"9", "0"}, {"9", "5"}, {"7", "5"}, {"7", "2"},
                                                 {"5", "2"}, {"5", "5"}, {"2", "5"}, {"2", "2"}, {"0", "2"}}),
                                   test::paper_plan());
  EXPECT_EQ(ten.polygon.size(), 10);
  EXPECT_EQ(ten.plans.size(), 2u);
  EXPECT_LT(ten.guards_total, 10 / 3);
}

}  // namespace
}  // namespace guardspeed
