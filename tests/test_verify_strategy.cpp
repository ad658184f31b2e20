// The strategy's position map and its verification (MODEL 6), on hand-made pieces and on every
// shared polygon.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "generate_polygon.h"

#include "exact_geometry.h"
#include "pipeline.h"
#include "plan_guards.h"
#include "strategy.h"
#include "test_support.h"
#include "verify_strategy.h"

namespace guardspeed {
namespace {

using test::polygon_from;

Polygon h1() { return polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}}); }

Point pt(double x, double y) { return Point{Rational(x), Rational(y)}; }

TEST(Strategy, H1PositionMapRestsAtTheHubAndReachesTheSpokeEndOnTheShadowRay) {
  const Report r = solve_polygon(h1(), {});
  const std::vector<GuardCell> cells = guard_cells(r);
  ASSERT_EQ(cells.size(), 1u);
  const CellStrategy s(cells[0]);
  ASSERT_EQ(s.shadows().size(), 1u);
  const Shadow& sh = s.shadows()[0];
  const Spoke& spoke = cells[0].roadmap.spokes[0];
  // The ray from C through the floor region is cut where it leaves the hexagon.
  EXPECT_GE(locate_in_polygon(cells[0].ring, sh.end), 0);
  EXPECT_EQ(locate_in_polygon(cells[0].ring, sh.end), 0);  // on the boundary
  EXPECT_FALSE(sh.pocket.empty());
  // The pocket is hidden from the hub; the spoke end sees all of it.
  const Point hub = cells[0].roadmap.hub;
  const Point end = spoke.path.points.back();
  for (const Point& v : sh.pocket) EXPECT_TRUE(segment_in_polygon(cells[0].ring, end, v));
  // The vertex farthest from the ray, outside the pocket, is beyond the zone: the hub.
  const double r0 = cells[0].radii[0];
  ASSERT_GT(r0, 0);
  const Point* far = nullptr;
  double far_d = 0;
  for (const Point& v : cells[0].ring) {
    const double d = distance_to_segment(to_double(sh.corner), to_double(sh.end), to_double(v));
    if (locate_in_polygon(sh.pocket, v) < 0 && d > far_d) {
      far_d = d;
      far = &v;
    }
  }
  ASSERT_TRUE(far);
  ASSERT_GT(far_d, r0);
  EXPECT_EQ(s.point_at(s.position_of(*far)), hub);
  // On the ray and in the pocket: the spoke's end.
  EXPECT_EQ(s.point_at(s.position_of(sh.corner)), end);
  // Part-way into the zone: part-way along the spoke, as delta / r says.
  int inside = 0;
  for (double t : {0.1, 0.3, 0.6, 0.9}) {
    const PointD c = to_double(sh.corner), e = to_double(sh.end);
    // A point at distance t * r0 from the ray, beside its middle, on the side away from the pocket.
    const double mx = (c.x + e.x) / 2, my = (c.y + e.y) / 2, len = std::hypot(e.x - c.x, e.y - c.y);
    const double nx = -(e.y - c.y) / len, ny = (e.x - c.x) / len;
    for (int side : {-1, 1}) {
      const Point x = pt(mx + side * nx * t * r0, my + side * ny * t * r0);
      if (locate_in_polygon(cells[0].ring, x) <= 0 || locate_in_polygon(sh.pocket, x) >= 0) continue;
      ++inside;
      const RoadmapPosition p = s.position_of(x);
      EXPECT_EQ(p.spoke, 0);
      EXPECT_NEAR(p.along, s.spoke_length(0) * (1 - t), 1e-9 * s.spoke_length(0));
    }
  }
  EXPECT_GE(inside, 3);
}

TEST(Strategy, RoadmapMovesAreAlongTheTree) {
  const Report r = solve_file(test::data_path("agplib/randsimple-500-1.pol"), test::paper_plan());
  for (const GuardCell& c : guard_cells(r)) {
    if (c.kind != GuardKind::kMobile || c.roadmap.spokes.size() < 2) continue;
    const CellStrategy s(c);
    const RoadmapPosition a{0, s.spoke_length(0) * 0.5}, b{1, s.spoke_length(1) * 0.25};
    EXPECT_NEAR(s.roadmap_distance(a, b), s.spoke_length(0) * 0.5 + s.spoke_length(1) * 0.25, 1e-12);
    // Moving from a to b passes the hub; a short step stays on spoke 0.
    const RoadmapPosition p = s.advance(a, b, s.spoke_length(0) * 0.1);
    EXPECT_EQ(p.spoke, 0);
    EXPECT_NEAR(p.along, s.spoke_length(0) * 0.4, 1e-12);
    EXPECT_EQ(s.advance(a, b, 1e300).spoke, 1);
    return;
  }
  FAIL() << "randsimple-500-1 has two guards with two spokes; none found";
}

TEST(Verify, BrokenPlansAreCaught) {
  // H1 verifies as planned. With zones ten times too big, or a claimed speed below the map's
  // true Lipschitz constant, it must not.
  const Report r = solve_polygon(h1(), test::paper_plan());
  GuardCell c = guard_cells(r)[0];
  const VerifyOptions o;
  const CellCheck good = verify_cell(CellStrategy(c), o);
  EXPECT_TRUE(good.ok());
  EXPECT_GT(good.samples, 1000);
  EXPECT_NEAR(good.lipschitz_ratio, c.speed_ratio, 1e-3 * c.speed_ratio);  // the map attains its constant

  GuardCell slow = c;
  slow.speed_ratio *= 0.9;
  EXPECT_FALSE(verify_cell(CellStrategy(slow), o).lipschitz_ok());

  GuardCell wide = c;
  for (double& rr : wide.radii) rr *= 10;
  wide.speed_ratio /= 10;
  const CellCheck bad = verify_cell(CellStrategy(wide), o);
  EXPECT_GT(bad.violations, 0);
  ASSERT_TRUE(bad.counterexample);
  EXPECT_FALSE(segment_in_polygon(c.ring, *bad.counterexample, *bad.counterexample_guard));
}

TEST(Verify, StaticGuardOutsideTheKernelIsCaught) {
  // H2: one static guard in the kernel, the triangle (4,0),(6,0),(5,1). Moved to (1,1) it no
  // longer sees the right-hand room's corner behind (6,2).
  const Report r = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}}), {});
  GuardCell c = guard_cells(r).at(0);
  ASSERT_EQ(c.kind, GuardKind::kStatic);
  EXPECT_TRUE(verify_cell(CellStrategy(c), {}).ok());
  c.position = pt(1, 1);
  const CellCheck moved = verify_cell(CellStrategy(c), {});
  EXPECT_FALSE(moved.ok());
  EXPECT_GT(moved.violations, 0);
}

TEST(Verify, PaperSpeedIsTooLowOnSomePiecesAndReplanningFixesIt) {
  SolveOptions no_replan;
  no_replan.replan = false;
  const std::string file = test::data_path("agplib/randsimple-200-1.pol");
  const Report paper = solve_file(file, no_replan);
  const Report fixed = solve_file(file, {});
  ASSERT_GT(paper.count(VerifyStatus::kFailed), 0);
  EXPECT_EQ(fixed.count(VerifyStatus::kFailed), 0);
  EXPECT_EQ(fixed.count(VerifyStatus::kReplanned), paper.count(VerifyStatus::kFailed));
  for (std::size_t k = 0; k < paper.plans.size(); ++k) {
    const PieceVerification& v = paper.verification[k];
    if (v.status != VerifyStatus::kFailed) continue;
    // The counterexample is real: exactly, the intruder there is hidden from its guard.
    ASSERT_TRUE(v.check.counterexample);
    bool hidden_in_some_cell = false;
    for (const GuardCell& c : piece_guard_cells(paper, static_cast<int>(k)))
      if (locate_in_polygon(c.ring, *v.check.counterexample) >= 0)
        hidden_in_some_cell |= !segment_in_polygon(c.ring, *v.check.counterexample, *v.check.counterexample_guard);
    EXPECT_TRUE(hidden_in_some_cell) << "piece " << k;
    // Re-planned: the paper's speed is kept beside a higher verified one.
    const PieceVerification& w = fixed.verification[k];
    EXPECT_EQ(w.status, VerifyStatus::kReplanned) << "piece " << k;
    EXPECT_EQ(w.check.violations, 0) << "piece " << k;
    EXPECT_NEAR(w.paper_speed_ratio, piece_speed_ratio(paper.mobile[k]), 1e-12);
    EXPECT_GT(piece_speed_ratio(fixed.mobile[k]), w.paper_speed_ratio) << "piece " << k;
  }
  EXPECT_GE(fixed.speed_ratio, paper.speed_ratio);
  EXPECT_EQ(fixed.paper_speed_ratio, paper.speed_ratio);
}

/// Every shared simple polygon: every plan in the final report is verified or re-planned and
/// then verified, and the re-planned plans are checked again from scratch here.
TEST(Verify, EverySharedPolygonEndsVerified) {
  int replanned = 0, pieces = 0, dense_checked = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Report r = solve_file(test::data_path(file), {});
    ASSERT_EQ(r.verification.size(), r.plans.size()) << file;
    EXPECT_EQ(r.count(VerifyStatus::kFailed), 0) << file;
    EXPECT_EQ(r.count(VerifyStatus::kSkipped), 0) << file;
    EXPECT_GE(r.speed_ratio, r.paper_speed_ratio) << file;
    EXPECT_GE(r.guards_total, r.paper_guards_total) << file;
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      const PieceVerification& v = r.verification[k];
      ++pieces;
      EXPECT_GT(v.check.samples, 0) << file << " piece " << k;
      // A denser grid (other points than the default's and the re-planner's confirmation grid)
      // finds nothing they missed.
      for (const GuardCell& c : piece_guard_cells(r, static_cast<int>(k))) {
        if (c.kind != GuardKind::kMobile) continue;
        VerifyOptions dense;
        dense.grid_samples = 5000;
        const CellCheck d = verify_cell(CellStrategy(c), dense);
        EXPECT_TRUE(d.ok()) << file << " piece " << k << ": " << d.violations << " violations, ratio "
                            << d.lipschitz_ratio << " vs " << d.bound;
        ++dense_checked;
      }
      if (v.status != VerifyStatus::kReplanned) continue;
      ++replanned;
      EXPECT_GT(v.paper_check.violations + (v.paper_check.lipschitz_ok() ? 0 : 1), 0) << file << " piece " << k;
      for (const GuardCell& c : piece_guard_cells(r, static_cast<int>(k)))
        EXPECT_TRUE(verify_cell(CellStrategy(c), {}).ok()) << file << " piece " << k;
    }
  }
  EXPECT_GT(pieces, 3000);
  EXPECT_GT(dense_checked, 100);
  EXPECT_GT(replanned, 0);  // the paper's speed is too low somewhere among them
}

/// Where no zone radius verifies (the pocket behind a corner is not all visible from the spoke's
/// end, say), the piece gets more guards: random star polygons have such pieces (trials 8 and 36
/// of the invariants test's sequence).
TEST(Verify, MoreGuardsWhereNoZoneRadiusVerifies) {
  std::mt19937 rng(20261213);
  int more = 0;
  for (int trial = 0; trial <= 36; ++trial) {
    const int n = 6 + static_cast<int>(rng() % 300);
    if (trial != 8 && trial != 36) continue;
    const Polygon poly = random_star_polygon(n, 1000 + trial, 1e4);
    SolveOptions keep;
    keep.replan = false;
    const Report paper = solve_polygon(poly, keep);
    const Report r = solve_polygon(poly, {});
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      const PieceVerification& v = r.verification[k];
      if (v.replan != "more guards") continue;
      ++more;
      const std::string where = "trial " + std::to_string(trial) + " piece " + std::to_string(k);
      EXPECT_EQ(paper.verification[k].status, VerifyStatus::kFailed) << where;
      // The smallest zones the search tries (1/1024 of the paper's) do not verify either.
      for (GuardCell c : piece_guard_cells(paper, static_cast<int>(k))) {
        if (c.kind != GuardKind::kMobile) continue;
        for (double& radius : c.radii) radius /= 1024;
        c.speed_ratio *= 1024;
        EXPECT_FALSE(verify_cell(CellStrategy(c), {}).ok()) << where;
      }
      // The new parts tile the piece, each with one guard that verifies afresh.
      const std::vector<int>& piece = r.partition.pieces[k].vertices;
      Rational area = 0;
      for (const GuardCell& c : piece_guard_cells(r, static_cast<int>(k))) {
        area += twice_signed_area(c.ring);
        for (int vtx : c.vertices) EXPECT_NE(std::find(piece.begin(), piece.end(), vtx), piece.end()) << where;
        EXPECT_TRUE(verify_cell(CellStrategy(c), {}).ok()) << where;
      }
      EXPECT_EQ(area, twice_signed_area(r.polygon.vertices, piece)) << where;
      EXPECT_GT(guard_count(r.plans[k]), v.paper_guards) << where;
      EXPECT_EQ(r.plans[k].parts.size(), r.plans[k].guards.size()) << where;
    }
    EXPECT_EQ(r.count(VerifyStatus::kFailed), 0);
    EXPECT_GT(r.guards_total, r.paper_guards_total);
  }
  EXPECT_EQ(more, 4);
}

}  // namespace
}  // namespace guardspeed
