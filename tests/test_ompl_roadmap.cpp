// OMPL roadmap builders (model §4): legs inside the piece, never shorter than the exact leg.
#include <gtest/gtest.h>

#include <algorithm>

#include "error.h"
#include "geodesic.h"
#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "ompl_roadmap.h"
#include "pipeline.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using roadmap::OmplOptions;
using roadmap::PieceGeodesics;

void expect_leg_valid(const std::vector<Point>& ring, const roadmap::OmplLeg& leg, double exact,
                      const std::string& where) {
  if (!leg.solved) return;
  double len = 0;
  for (std::size_t k = 0; k + 1 < leg.path.points.size(); ++k) {
    EXPECT_TRUE(segment_in_polygon(ring, leg.path.points[k], leg.path.points[k + 1])) << where;
    len += segment_length(leg.path.points[k], leg.path.points[k + 1]);
  }
  EXPECT_NEAR(len, leg.path.length, 1e-9 * std::max(1.0, len)) << where;
  EXPECT_GE(leg.path.length, exact * (1 - 1e-9)) << where << ": shorter than the geodesic";
}

TEST(OmplRoadmap, LegAroundACornerIsNeverShorterThanTheGeodesic) {
  // An L: from the bottom arm to the top arm the geodesic bends at the reflex corner (2, 2).
  const Polygon l = test::polygon_from({{"0", "0"}, {"10", "0"}, {"10", "2"}, {"2", "2"}, {"2", "10"}, {"0", "10"}});
  const Point a{9, 1}, b{1, 9};
  const double exact = PieceGeodesics(l.vertices).shortest_path(a, b).length;
  EXPECT_GT(exact, segment_length(a, b) + 1);  // the straight line cuts the corner
  for (roadmap::OmplPlanner p : roadmap::all_ompl_planners()) {
    const auto leg = roadmap::plan_ompl_leg(l.vertices, a, b, OmplOptions{p, 0.2, 7});
    EXPECT_TRUE(leg.solved) << roadmap::ompl_planner_name(p);
    expect_leg_valid(l.vertices, leg, exact, roadmap::ompl_planner_name(p));
  }
}

/// A spoke planned to a region: as a leg, and it ends in the region.
void expect_spoke_valid(const std::vector<Point>& ring, const std::vector<Point>& region, const roadmap::OmplLeg& leg,
                        double exact, const std::string& where) {
  expect_leg_valid(ring, leg, exact, where);
  if (!leg.solved) return;
  ASSERT_FALSE(leg.path.points.empty()) << where;
  EXPECT_GE(locate_in_polygon(region, leg.path.points.back()), 0) << where << ": ends outside the star region";
}

TEST(OmplRoadmap, SpokeToARegionAroundACornerIsNeverShorterThanTheGeodesic) {
  // The L again: from the bottom arm to any point of the top arm's square above y = 2. The nearest
  // point is the reflex corner (2, 2), so every planner's leg is at least |(9, 1) - (2, 2)|.
  const Polygon l = test::polygon_from({{"0", "0"}, {"10", "0"}, {"10", "2"}, {"2", "2"}, {"2", "10"}, {"0", "10"}});
  const std::vector<Point> region = {{2, 2}, {2, 10}, {0, 10}, {0, 2}};
  const Point a{9, 1};
  const Path exact = PieceGeodesics(l.vertices).shortest_path(std::vector<Point>{a}, region);
  EXPECT_EQ(exact.points.back(), (Point{2, 2}));
  for (roadmap::OmplPlanner p : roadmap::all_ompl_planners()) {
    const auto leg = roadmap::plan_ompl_leg_to_region(l.vertices, a, region, OmplOptions{p, 0.2, 7});
    EXPECT_TRUE(leg.solved) << roadmap::ompl_planner_name(p) << ": " << leg.failure;
    expect_spoke_valid(l.vertices, region, leg, exact.length, roadmap::ompl_planner_name(p));
  }
  // A hub already in the region needs no leg.
  const auto none = roadmap::plan_ompl_leg_to_region(l.vertices, Point{1, 5}, region, OmplOptions{});
  EXPECT_TRUE(none.solved);
  EXPECT_EQ(none.path.points.size(), 1u);
}

TEST(OmplRoadmap, BitStarSpokesToARegionDoNotCrash) {
  // OMPL 1.5.2's BIT* with many goal states can prune its own solution's start and goal and then
  // dereference them (ompl/ompl#949); without the workaround one of these ten spokes segfaults,
  // whatever the seed (checked with seeds 1, 3 and 7).
  const Polygon l = test::polygon_from({{"0", "0"}, {"10", "0"}, {"10", "2"}, {"2", "2"}, {"2", "10"}, {"0", "10"}});
  const std::vector<Point> region = {{2, 2}, {2, 10}, {0, 10}, {0, 2}};
  for (int i = 0; i < 10; ++i) {
    const Point a{Rational(18 - i) / 2, 1};
    const double exact = PieceGeodesics(l.vertices).shortest_path(std::vector<Point>{a}, region).length;
    const auto leg = roadmap::plan_ompl_leg_to_region(l.vertices, a, region,
                                                      OmplOptions{roadmap::OmplPlanner::kBitStar, 0.05, 3});
    EXPECT_TRUE(leg.solved) << i << ": " << leg.failure;
    expect_spoke_valid(l.vertices, region, leg, exact, "BIT* spoke " + std::to_string(i));
  }
}

TEST(OmplRoadmap, AnIterationCountReplacesTheTimeBudget) {
  // Around the L's corner one RRT* iteration cannot reach the other arm; a few thousand do, even
  // with a time budget far too small to matter. PRM* is refused (a second thread checks its
  // roadmap, so a count would not make it repeat).
  const Polygon l = test::polygon_from({{"0", "0"}, {"10", "0"}, {"10", "2"}, {"2", "2"}, {"2", "10"}, {"0", "10"}});
  const std::vector<Point> region = {{2, 2}, {2, 10}, {0, 10}, {0, 2}};
  OmplOptions o{roadmap::OmplPlanner::kRrtStar, 1e-9, 5};
  o.iterations = 1;
  EXPECT_FALSE(roadmap::plan_ompl_leg_to_region(l.vertices, Point{9, 1}, region, o).solved);
  o.iterations = 5000;
  const auto leg = roadmap::plan_ompl_leg_to_region(l.vertices, Point{9, 1}, region, o);
  EXPECT_TRUE(leg.solved) << leg.failure;
  o.planner = roadmap::OmplPlanner::kPrmStar;
  EXPECT_THROW(roadmap::plan_ompl_leg_to_region(l.vertices, Point{9, 1}, region, o), Error);
}

TEST(OmplRoadmap, EveryPlannersLegsLieInTheirPieces) {
  int legs = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/random-200-1.pol", "ipa_csv/mei-5.csv"}) {
    const Polygon poly = test::load(test::data_path(file));
    const Report r = solve_polygon(poly, test::paper_plan());
    for (std::size_t k = 0; k < r.mobile.size() && legs < 8; ++k)
      for (const MobilePlan& m : r.mobile[k]) {
        const std::vector<int>& cycle = r.plans[k].plan == PlanKind::kSplit ? r.plans[k].parts[m.part].vertices
                                                                            : r.partition.pieces[k].vertices;
        const auto ring = test::ring_of(poly, cycle);
        for (const Spoke& s : m.roadmap.spokes) {
          ++legs;
          const int pos = static_cast<int>(std::find(cycle.begin(), cycle.end(), s.corner) - cycle.begin());
          const std::vector<Point> star = exact_star_region(poly.vertices, cycle, pos);
          for (roadmap::OmplPlanner p : roadmap::all_ompl_planners()) {
            const std::string where = std::string(file) + " " + roadmap::ompl_planner_name(p);
            // Between the exact hub and spoke end, and from the hub to the star region (the spoke's task).
            const auto leg =
                roadmap::plan_ompl_leg(ring, s.path.points.front(), s.path.points.back(), OmplOptions{p, 0.05, 3});
            expect_leg_valid(ring, leg, s.path.length, where);
            const auto spoke = roadmap::plan_ompl_leg_to_region(ring, s.path.points.front(), star, OmplOptions{p, 0.05, 3});
            if (p != roadmap::OmplPlanner::kFmtStar) {
              EXPECT_TRUE(spoke.solved) << where << ": " << spoke.failure;
            }
            expect_spoke_valid(ring, star, spoke, s.path.length, where + " to the star region");
          }
        }
      }
  }
  EXPECT_GE(legs, 8);
}

TEST(OmplRoadmap, LegsAlongAnEdgeArePlannedFromStatesInside) {
  // A hub on an edge with its spoke running along that edge: no double lies on the leg inside
  // the piece, so the planner's end states must be moved inside (they once rounded outside, or
  // landed on the other end and crashed InformedRRT*'s sampler).
  int legs = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/randsimple-1000-1.pol", "agplib/random-1000-1.pol"}) {
    const Polygon poly = test::load(test::data_path(file));
    const Report r = solve_polygon(poly, test::paper_plan());
    for (std::size_t k = 0; k < r.mobile.size(); ++k)
      for (const MobilePlan& m : r.mobile[k]) {
        const std::vector<int>& cycle = r.plans[k].plan == PlanKind::kSplit ? r.plans[k].parts[m.part].vertices
                                                                            : r.partition.pieces[k].vertices;
        const auto ring = test::ring_of(poly, cycle);
        for (const Spoke& s : m.roadmap.spokes) {
          const Point &a = s.path.points.front(), &b = s.path.points.back();
          const Point mid{(a.x + b.x) / 2, (a.y + b.y) / 2};
          if (s.path.points.size() != 2 || locate_in_polygon(ring, a) != 0 || locate_in_polygon(ring, mid) != 0 ||
              legs >= 6)
            continue;
          ++legs;
          for (roadmap::OmplPlanner p : roadmap::all_ompl_planners()) {
            const auto leg = roadmap::plan_ompl_leg(ring, a, b, OmplOptions{p, 0.05, 3});
            const std::string where = std::string(file) + " piece " + std::to_string(k) + " " + roadmap::ompl_planner_name(p);
            if (p != roadmap::OmplPlanner::kFmtStar) {
              EXPECT_TRUE(leg.solved) << where << ": " << leg.failure;
            }
            expect_leg_valid(ring, leg, s.path.length, where);
          }
        }
      }
  }
  EXPECT_GE(legs, 1);
}

TEST(OmplRoadmap, PipelineWithOmplNeverBeatsTheExactRoadmap) {
  SolveOptions o = test::paper_plan();
  o.ompl = OmplOptions{roadmap::OmplPlanner::kRrtStar, 0.05, 11};
  const Report r = solve_file(test::data_path("agplib/randsimple-200-1.pol"), o);
  const Polygon& poly = r.polygon;
  int mobile = 0, planned = 0;
  for (std::size_t k = 0; k < r.mobile.size(); ++k)
    for (const MobilePlan& m : r.mobile[k]) {
      ++mobile;
      EXPECT_EQ(m.roadmap.builder, "rrtstar");
      EXPECT_GE(m.speed.ratio, m.exact_roadmap_ratio * (1 - 1e-9));
      // Every spoke ends in its corner's star region, wherever the planner entered it.
      const std::vector<int>& cycle = r.plans[k].plan == PlanKind::kSplit ? r.plans[k].parts[m.part].vertices
                                                                          : r.partition.pieces[k].vertices;
      for (const Spoke& s : m.roadmap.spokes) {
        const int pos = static_cast<int>(std::find(cycle.begin(), cycle.end(), s.corner) - cycle.begin());
        EXPECT_GE(locate_in_polygon(exact_star_region(poly.vertices, cycle, pos), s.path.points.back()), 0);
        ++planned;
      }
    }
  EXPECT_GT(mobile, 0);
  EXPECT_GT(planned, 0);
}

}  // namespace
}  // namespace guardspeed
