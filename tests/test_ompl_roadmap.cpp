// OMPL roadmap builders (MODEL 4): legs inside the piece, never shorter than the exact leg.
#include <gtest/gtest.h>

#include "exact_geometry.h"
#include "geodesic.h"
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
          for (roadmap::OmplPlanner p : roadmap::all_ompl_planners()) {
            const auto leg =
                roadmap::plan_ompl_leg(ring, s.path.points.front(), s.path.points.back(), OmplOptions{p, 0.05, 3});
            expect_leg_valid(ring, leg, s.path.length, std::string(file) + " " + roadmap::ompl_planner_name(p));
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
  int mobile = 0;
  for (const auto& ms : r.mobile)
    for (const MobilePlan& m : ms) {
      ++mobile;
      EXPECT_EQ(m.roadmap.builder, "rrtstar");
      EXPECT_GE(m.speed.ratio, m.exact_roadmap_ratio * (1 - 1e-9));
    }
  EXPECT_GT(mobile, 0);
}

}  // namespace
}  // namespace guardspeed
