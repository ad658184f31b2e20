// The strategy's position map and its verification (model §6), on hand-made pieces and on every
// shared polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include "geometry/generate_polygon.h"

#include "geometry/exact_geometry.h"
#include "pipeline.h"
#include "strategy/plan_guards.h"
#include "strategy/prove_strategy.h"
#include "strategy/replan.h"
#include "strategy/strategy.h"
#include "strategy/verify_strategy.h"
#include "test_support.h"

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

/// The exact point test: x, in the cell, does not see where the strategy puts the guard.
bool hidden_exactly(const GuardCell& c, const Point& x) {
  const CellStrategy s(c);
  return locate_in_polygon(c.ring, x) >= 0 && !segment_in_polygon(c.ring, x, s.point_at(s.position_of(x)));
}

TEST(Prove, H1IsProvedAtThePapersSpeed) {
  const Report r = solve_polygon(h1(), {});
  ASSERT_EQ(r.verification.size(), 1u);
  EXPECT_EQ(r.verification[0].status, VerifyStatus::kProved);
  EXPECT_TRUE(r.verification[0].replan.empty());
  EXPECT_NEAR(r.speed_ratio, 2.0 / 5, 1e-9);
  const GuardCell c = guard_cells(r)[0];
  const CellProof p = prove_cell(CellStrategy(c), {});
  EXPECT_EQ(p.verdict, ProofVerdict::kProved);
  EXPECT_GT(p.subcells, 0);
  EXPECT_NEAR(p.lipschitz, c.speed_ratio, 1e-12);
}

/// Mutations of a proved plan: a radius past its proved value, a moved hub, a dropped spoke, a
/// claimed speed below the map's constant. Each must be refuted, with a counterexample that the
/// exact point test confirms where it is a visibility failure.
TEST(Prove, MutatedPlansFailWithExactCounterexamples) {
  int refuted = 0, mutated = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/randsimple-1000-1.pol", "ipa_csv/skimage-horse.csv"}) {
    const Report r = solve_file(test::data_path(file), {});
    for (const GuardCell& c : guard_cells(r)) {
      if (c.kind != GuardKind::kMobile) continue;
      const std::string where = std::string(file) + " piece " + std::to_string(c.piece);
      ASSERT_EQ(prove_cell(CellStrategy(c), {}).verdict, ProofVerdict::kProved) << where;
      std::vector<GuardCell> mutants;
      GuardCell wide = c;  // every radius ten times the proved one, at the speed that gives
      for (double& rr : wide.radii) rr *= 10;
      wide.speed_ratio /= 10;
      mutants.push_back(wide);
      GuardCell moved = c;  // the hub moved to a vertex of the cell that does not see it all
      for (const Point& v : c.ring)
        if (!(v == c.roadmap.hub)) {
          moved.roadmap.hub = v;
          for (Spoke& sp : moved.roadmap.spokes) sp.path.points.front() = v;
          break;
        }
      mutants.push_back(moved);
      if (c.roadmap.spokes.size() >= 2) {
        GuardCell dropped = c;
        dropped.roadmap.spokes.pop_back();
        dropped.radii.pop_back();
        mutants.push_back(dropped);
      }
      for (const GuardCell& m : mutants) {
        ++mutated;
        const CellProof p = prove_cell(CellStrategy(m), {});
        if (p.verdict == ProofVerdict::kProved) continue;  // a mutation that happens to be harmless
        EXPECT_EQ(p.verdict, ProofVerdict::kFailed) << where << ": " << p.reason;
        ++refuted;
        ASSERT_TRUE(p.counterexample) << where;
        if (p.reason == "visibility") {
          EXPECT_TRUE(hidden_exactly(m, *p.counterexample)) << where;
        }
      }
      GuardCell slow = c;  // the claim 10% below the map's constant
      slow.speed_ratio *= 0.9;
      const CellProof p = prove_cell(CellStrategy(slow), {});
      EXPECT_EQ(p.verdict, ProofVerdict::kFailed) << where;
      EXPECT_EQ(p.reason, "speed") << where;
      EXPECT_NEAR(p.lipschitz, c.speed_ratio, 1e-9 * c.speed_ratio) << where;
    }
  }
  EXPECT_GT(mutated, 20);
  EXPECT_GT(refuted, mutated / 2);  // most mutations break the plan, and every broken one is refuted
}

/// zones_meet_at by plain exact arithmetic: in the cell, outside every pocket, strictly inside
/// two zones.
bool zones_meet_plainly(const CellStrategy& s, const Point& x) {
  if (locate_in_polygon(s.cell().ring, x) < 0) return false;
  int inside = 0;
  for (std::size_t j = 0; j < s.shadows().size(); ++j) {
    const Shadow& sh = s.shadows()[j];
    if (sh.pocket.size() >= 3 && locate_in_polygon(sh.pocket, x) >= 0) return false;
    const Rational r(s.cell().radii[j]);
    inside += squared_distance_to_segment(sh.corner, sh.end, x) < r * r;
  }
  return inside >= 2;
}

TEST(Prove, JumpWitnessesAreExactAndStayWitnessesAsZonesGrow) {
  // Zones grown until the proof fails with a jump: its point is where two zones meet, exactly as
  // the plain test says, at that scale and at every larger one; at the proved radii no point
  // of the cell (the witnesses, a grid) is in two zones.
  int jumps = 0, points = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/randsimple-1000-1.pol"}) {
    const Report r = solve_file(test::data_path(file), {});
    for (const GuardCell& c : guard_cells(r)) {
      if (c.kind != GuardKind::kMobile || c.radii.size() < 2) continue;
      const std::string where = std::string(file) + " piece " + std::to_string(c.piece);
      std::vector<Point> witnesses;
      const std::vector<double> scales{1.25, 1.6, 2, 3, 5, 8};
      for (double f : scales) {
        GuardCell g = c;
        for (double& rr : g.radii) rr *= f;
        g.speed_ratio /= f;
        const CellProof p = prove_cell(CellStrategy(g), {});
        if (p.verdict != ProofVerdict::kFailed || p.reason != "jump" || !p.counterexample) continue;
        const CellStrategy s(g);
        if (!zones_meet_plainly(s, *p.counterexample)) continue;  // two pockets meeting: any radii
        ++jumps;
        EXPECT_TRUE(zones_meet_at(s, *p.counterexample)) << where << " x" << f;
        witnesses.push_back(*p.counterexample);
        for (double larger : scales) {
          if (larger <= f) continue;
          GuardCell h = c;
          for (double& rr : h.radii) rr *= larger;
          EXPECT_TRUE(zones_meet_at(CellStrategy(h), *p.counterexample)) << where << " x" << larger;
        }
      }
      const CellStrategy proved(c);
      ASSERT_EQ(prove_cell(proved, {}).verdict, ProofVerdict::kProved) << where;
      const BoxD box = bounding_box(c.ring);
      for (int i = 0; i <= 12; ++i)
        for (int k = 0; k <= 12; ++k)
          witnesses.push_back(pt(box.x0 + (box.x1 - box.x0) * i / 12, box.y0 + (box.y1 - box.y0) * k / 12));
      for (const Point& x : witnesses) {
        ++points;
        EXPECT_EQ(zones_meet_at(proved, x), zones_meet_plainly(proved, x)) << where;
        EXPECT_FALSE(zones_meet_at(proved, x)) << where;
      }
    }
  }
  EXPECT_GT(jumps, 50);
  EXPECT_GT(points, 1000);
}

TEST(Prove, StaticGuardOutsideTheKernelIsRefuted) {
  // H2: one static guard in the kernel, the triangle (4,0),(6,0),(5,1). Moved to (1,1) it no
  // longer sees the right-hand room's corner behind (6,2).
  const Report r = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}}), {});
  GuardCell c = guard_cells(r).at(0);
  ASSERT_EQ(c.kind, GuardKind::kStatic);
  EXPECT_TRUE(verify_cell(CellStrategy(c), {}).ok());
  c.position = pt(1, 1);
  const CellCheck moved = verify_cell(CellStrategy(c), {});
  EXPECT_EQ(moved.proof, ProofVerdict::kFailed);
  ASSERT_TRUE(moved.counterexample);
  EXPECT_FALSE(segment_in_polygon(c.ring, *moved.counterexample, c.position));
  // The sampled oracle agrees.
  EXPECT_GT(sample_cell(CellStrategy(c), {}).violations, 0);
}

/// A hexagon worked by hand, with its roadmap fixed: hub at the reflex vertex V = (0,0), one
/// spoke to b = (72/25, 96/25), the point of S(C) nearest V, for the corner C = (8,0).
/// From a guard part-way along the spoke, the sector behind V between the direction b -> V and
/// the wall V -> W (W = (2,-4)) is hidden, so the zone must not reach that wall: the largest
/// radius is the distance from C to the wall's line, 16 / sqrt(5) (the foot (8/5, -16/5) lies on
/// the wall), below the paper's radius |C - V| = 8. Every other point of the zone sees its
/// guard (the pocket behind C sees b, which lies on the line of C's second edge). So the
/// threshold speed is |b - V| / (16 / sqrt 5) = (24/5) sqrt(5) / 16 = 0.3 sqrt 5 = 0.670820...
GuardCell worked_hexagon(double radius) {
  const std::vector<Point> ring{pt(0, 0), pt(8, 0), pt(12, -3), pt(12, 6), pt(-4, 6), pt(2, -4)};
  GuardCell c;
  c.vertices = {0, 1, 2, 3, 4, 5};
  c.ring = ring;
  c.kind = GuardKind::kMobile;
  c.roadmap.hub = ring[0];
  Spoke s;
  s.corner = 1;
  s.path.points = {ring[0], Point{Rational(72, 25), Rational(96, 25)}};
  s.path.length = 24.0 / 5;
  c.roadmap.spokes.push_back(s);
  c.radii = {radius};
  c.speed_ratio = proved_speed_ratio(c.roadmap, c.radii);  // (24/5) / radius, rounded up
  return c;
}

TEST(Prove, TheClaimedSpeedIsAnUpperBoundOfTheExactOne) {
  // The spoke is exactly 24/5 long: 4.8 as a double is below it, so (24.0 / 5) / r may be too.
  for (double radius : {8.0, 7.0, 6.5, 3.0, 1.0 / 3}) {
    GuardCell c = worked_hexagon(radius);
    const Rational exact = Rational(24, 5) / Rational(radius);
    EXPECT_GE(Rational(c.speed_ratio), exact) << radius;
    double lower = c.speed_ratio;  // and tight: within 3 ulps
    for (int k = 0; k < 3; ++k) lower = std::nextafter(lower, 0.0);
    EXPECT_LT(Rational(lower), exact) << radius;
    // A claim one ulp lower is refused for its speed, whatever else holds.
    c.speed_ratio = std::nextafter(c.speed_ratio, 0.0);
    const CellProof p = prove_cell(CellStrategy(c), {});
    EXPECT_EQ(p.verdict, ProofVerdict::kFailed) << radius;
    EXPECT_EQ(p.reason, "speed") << radius;
  }
}

TEST(Prove, WorkedHexagonThresholdIsFoundWithinOnePercent) {
  const double threshold = 16 / std::sqrt(5.0);
  // The paper's radius fails, with a point on or near the wall that is hidden exactly.
  const GuardCell paper = worked_hexagon(8);
  const CellProof p = prove_cell(CellStrategy(paper), {});
  ASSERT_EQ(p.verdict, ProofVerdict::kFailed);
  ASSERT_TRUE(p.counterexample);
  EXPECT_TRUE(hidden_exactly(paper, *p.counterexample));
  // Just below the threshold it is proved; just above, refuted.
  EXPECT_EQ(prove_cell(CellStrategy(worked_hexagon(threshold * 0.999)), {}).verdict, ProofVerdict::kProved);
  EXPECT_EQ(prove_cell(CellStrategy(worked_hexagon(threshold * 1.001)), {}).verdict, ProofVerdict::kFailed);
  // The re-planner's search lands within 0.5% of it: the proved speed within 1% of 0.3 sqrt 5.
  const std::optional<double> s = largest_proved_radius_scale(paper, {});
  ASSERT_TRUE(s);
  const double speed = paper.speed_ratio / *s;
  EXPECT_GE(speed, 0.3 * std::sqrt(5.0));
  EXPECT_LE(speed, 0.3 * std::sqrt(5.0) * 1.01);
}

TEST(Prove, PaperSpeedIsTooLowOnSomePiecesAndReplanningProvesAHigherOne) {
  SolveOptions no_replan;
  no_replan.replan = false;
  const std::string file = test::data_path("agplib/randsimple-200-1.pol");
  const Report paper = solve_file(file, no_replan);
  const Report fixed = solve_file(file, {});
  ASSERT_GT(paper.count(VerifyStatus::kFailed), 0);
  EXPECT_EQ(fixed.count(VerifyStatus::kProved), static_cast<int>(fixed.plans.size()));
  EXPECT_EQ(fixed.replanned(), paper.count(VerifyStatus::kFailed));
  for (std::size_t k = 0; k < paper.plans.size(); ++k) {
    const PieceVerification& v = paper.verification[k];
    if (v.status != VerifyStatus::kFailed) continue;
    // The counterexample is real: exactly, the intruder there is hidden from its guard.
    ASSERT_TRUE(v.check.counterexample);
    bool hidden_in_some_cell = false;
    for (const GuardCell& c : piece_guard_cells(paper, static_cast<int>(k)))
      if (locate_in_polygon(c.ring, *v.check.counterexample) >= 0)
        hidden_in_some_cell |= hidden_exactly(c, *v.check.counterexample);
    EXPECT_TRUE(hidden_in_some_cell) << "piece " << k;
    const PieceVerification& w = fixed.verification[k];
    EXPECT_EQ(w.status, VerifyStatus::kProved) << "piece " << k;
    EXPECT_FALSE(w.replan.empty()) << "piece " << k;
    EXPECT_NEAR(w.paper_speed_ratio, piece_speed_ratio(paper.mobile[k]), 1e-12);
    EXPECT_GT(piece_speed_ratio(fixed.mobile[k]), w.paper_speed_ratio) << "piece " << k;
    // Tight: radii 0.5% larger than the re-planned ones are not proved.
    if (w.replan == "smaller zones")
      for (GuardCell c : piece_guard_cells(fixed, static_cast<int>(k))) {
        if (c.kind != GuardKind::kMobile) continue;
        for (double& rr : c.radii) rr *= 1.005;
        c.speed_ratio /= 1.005;
        EXPECT_NE(prove_cell(CellStrategy(c), {}).verdict, ProofVerdict::kProved) << "piece " << k;
      }
  }
  EXPECT_GE(fixed.speed_ratio, paper.speed_ratio);
  EXPECT_EQ(fixed.paper_speed_ratio, paper.speed_ratio);
}

/// Every shared simple polygon: every piece proved after re-planning, the hand-over premises
/// hold, and the sampler, an independent oracle, finds no violation in any proved cell.
TEST(Prove, EverySharedPolygonIsProvedAndTheSamplerAgrees) {
  int replanned = 0, pieces = 0, sampled = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Report r = solve_file(test::data_path(file), {});
    ASSERT_EQ(r.verification.size(), r.plans.size()) << file;
    EXPECT_EQ(r.count(VerifyStatus::kProved), static_cast<int>(r.plans.size())) << file;
    EXPECT_EQ(r.handover, "") << file;
    EXPECT_GE(r.partition_speed_ratio, r.paper_speed_ratio) << file;  // re-planning only raises speeds
    EXPECT_GE(r.partition_guards_total, r.paper_guards_total) << file;  // re-planning only adds guards
    EXPECT_LE(r.guards_total, r.partition_guards_total) << file;        // merging only removes them
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      const PieceVerification& v = r.verification[k];
      ++pieces;
      EXPECT_GT(v.check.subcells, 0) << file << " piece " << k;
      EXPECT_FALSE(v.check.sampled) << file << " piece " << k;  // nothing fell back to sampling
      replanned += !v.replan.empty();
      for (const GuardCell& c : piece_guard_cells(r, static_cast<int>(k))) {
        if (c.kind != GuardKind::kMobile) continue;
        const CellCheck d = sample_cell(CellStrategy(c), {});
        EXPECT_EQ(d.violations, 0) << file << " piece " << k;
        EXPECT_TRUE(d.lipschitz_ok()) << file << " piece " << k << ": ratio " << d.lipschitz_ratio << " vs "
                                      << d.bound;
        ++sampled;
      }
    }
  }
  EXPECT_GT(pieces, 3000);
  EXPECT_GT(sampled, 100);
  EXPECT_GT(replanned, 0);  // the paper's speed is too low somewhere among them
}

/// The certificate, re-checked here with plain exact predicates (not the prover's): in every
/// mobile cell the leaf triangles lie in the cell and add up to its area with disjoint
/// interiors (so they cover it), the hull of each triangle with each of its guard sets lies in
/// the cell, and the strategy's guard for the triangle's corners and centre lies in one of the
/// guard sets' hulls.
TEST(Prove, CertificateRechecksIndependently) {
  int leaves = 0;
  for (const char* file : {"agplib/randsimple-200-1.pol", "agplib/randsimple-500-1.pol"}) {
    const Report r = solve_file(test::data_path(file), {});
    ProofOptions keep;
    keep.keep_certificate = true;
    for (const GuardCell& c : guard_cells(r)) {
      if (c.kind != GuardKind::kMobile) continue;
      const CellStrategy s(c);
      const CellProof p = prove_cell(s, keep);
      ASSERT_EQ(p.verdict, ProofVerdict::kProved);
      ASSERT_EQ(static_cast<int>(p.certificate.size()), p.subcells);
      Rational area = 0;
      for (std::size_t i = 0; i < p.certificate.size(); ++i) {
        const ProofSubcell& leaf = p.certificate[i];
        const std::vector<Point> tri(leaf.triangle.begin(), leaf.triangle.end());
        ASSERT_GT(twice_signed_area(tri), 0);
        area += twice_signed_area(tri);
        for (const Point& v : tri) EXPECT_GE(test::reference_locate(c.ring, v), 0);
        for (const std::vector<Point>& g : leaf.guard)
          for (const Point& a : g)
            for (const Point& v : tri) EXPECT_TRUE(test::reference_segment_inside(c.ring, a, v));
        // Disjoint interiors: a separating edge line between every pair.
        for (std::size_t k = 0; k < i; ++k) {
          const std::vector<Point> other(p.certificate[k].triangle.begin(), p.certificate[k].triangle.end());
          EXPECT_TRUE(test::separated(tri, other)) << file << " piece " << c.piece;
        }
        std::vector<Point> probes = tri;
        probes.push_back(Point{(tri[0].x + tri[1].x + tri[2].x) / 3, (tri[0].y + tri[1].y + tri[2].y) / 3});
        for (const Point& x : probes) {
          const Point g = s.point_at(s.position_of(x));
          bool held = false;
          for (const std::vector<Point>& set : leaf.guard) held |= test::in_hull(set, g);
          EXPECT_TRUE(held) << file << " piece " << c.piece << " leaf " << i << " (" << leaf.region << ")";
        }
        ++leaves;
      }
      EXPECT_EQ(area, twice_signed_area(c.ring)) << file << " piece " << c.piece;
    }
  }
  EXPECT_GT(leaves, 20);
}

/// Where no zone radius is proved (the pocket behind a corner is not all visible from the
/// spoke's end, say), the piece gets more guards: random star polygons have such pieces.
TEST(Prove, MoreGuardsWhereNoZoneRadiusIsProved) {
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
      EXPECT_NE(paper.verification[k].status, VerifyStatus::kProved) << where;
      // The smallest zones the search tries (1/1024 of the paper's) are not proved either.
      for (GuardCell c : piece_guard_cells(paper, static_cast<int>(k))) {
        if (c.kind != GuardKind::kMobile) continue;
        for (double& radius : c.radii) radius /= 1024;
        c.speed_ratio *= 1024;
        EXPECT_FALSE(verify_cell(CellStrategy(c), {}).ok()) << where;
      }
      // The new parts tile the piece, each with one guard that is proved afresh.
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
    EXPECT_EQ(r.count(VerifyStatus::kProved), static_cast<int>(r.plans.size()));
  }
  EXPECT_GT(more, 0);
}


/// A strategy remembers the stretches of a leg a triangle was seen whole from as the union of the
/// intervals that passed: a stretch within it passes, one reaching past it does not.
TEST(Strategy, StretchChecksRememberTheUnionOfWhatPassed) {
  const Report r = solve_polygon(h1(), {});
  const CellStrategy s(guard_cells(r)[0]);
  EXPECT_FALSE(s.stretch_check_passed(5, 0, 0.2, 0.25));
  s.note_stretch_check_passed(5, 0, 0.1, 0.3);
  s.note_stretch_check_passed(5, 0, 0.5, 0.7);
  EXPECT_TRUE(s.stretch_check_passed(5, 0, 0.15, 0.25));
  EXPECT_TRUE(s.stretch_check_passed(5, 0, 0.5, 0.7));
  EXPECT_FALSE(s.stretch_check_passed(5, 0, 0.25, 0.55));  // across the gap
  EXPECT_FALSE(s.stretch_check_passed(5, 0, 0.05, 0.2));   // below the first
  EXPECT_FALSE(s.stretch_check_passed(5, 1, 0.15, 0.25));  // another leg
  EXPECT_FALSE(s.stretch_check_passed(6, 0, 0.15, 0.25));  // another triangle
  s.note_stretch_check_passed(5, 0, 0.3, 0.5);  // touches both: one interval
  EXPECT_TRUE(s.stretch_check_passed(5, 0, 0.1, 0.7));
  EXPECT_FALSE(s.stretch_check_passed(5, 0, 0.1, 0.71));
  const CellStrategy copy = s;  // copies share what was remembered
  EXPECT_TRUE(copy.stretch_check_passed(5, 0, 0.2, 0.6));
}

/// What a strategy remembers across proofs at other radii (first triangles, radius-free premises,
/// sight checks of the hub, spoke ends and stretches) changes no proof: on one strategy whose radii
/// go down and up again, every proof's verdict, reason, counterexample, leaves and triangles tested
/// are those of a proof on a fresh strategy.
TEST(Prove, ProofsOnOneStrategyAtManyRadiiAreThoseOfFreshOnes) {
  const Report r = solve_file(test::data_path("agplib/randsimple-500-1.pol"), {});
  int mobile = 0, compared = 0, failed = 0;
  for (const GuardCell& c : guard_cells(r)) {
    if (c.kind != GuardKind::kMobile || mobile++ >= 12) continue;
    CellStrategy shared(c);
    for (double s : {1.0, 1.5, 1.3, 1.2, 1.1, 0.6, 1.25, 1.05, 2.0, 1.0}) {
      std::vector<double> radii = c.radii;
      for (double& x : radii) x *= s;
      GuardCell d = c;
      d.radii = radii;
      d.speed_ratio = proved_speed_ratio(d.roadmap, radii);
      shared.set_radii(radii, d.speed_ratio);
      EXPECT_EQ(shared.proved_speed_ratio(radii), d.speed_ratio);
      const CellProof a = prove_cell(shared, {}), b = prove_cell(CellStrategy(d), {});
      ASSERT_EQ(a.verdict, b.verdict) << "scale " << s;
      EXPECT_EQ(a.reason, b.reason);
      EXPECT_EQ(a.subcells, b.subcells);
      EXPECT_EQ(a.tested, b.tested);
      ASSERT_EQ(a.counterexample.has_value(), b.counterexample.has_value());
      if (a.counterexample) {
        EXPECT_EQ(*a.counterexample, *b.counterexample);
      }
      ++compared;
      failed += a.verdict == ProofVerdict::kFailed;
    }
  }
  EXPECT_GE(mobile, 3);
  EXPECT_GT(failed, 0);                // larger zones were refuted
  EXPECT_GT(compared - failed, 0);     // and some proved
}

// A triangle that two overlapping zones both reach is a leaf where a line keeps the zones
// apart in it, instead of being subdivided until one zone no longer reaches it. Such a leaf
// has no hidden point and no jump, so the first failure in the subdivision's order is the
// same: the same verdicts, reasons and counterexamples, with fewer triangles (near the scales
// where two zones start to overlap, which the merge's zone search approaches).
TEST(Prove, LeavesWhereALineKeepsTwoZonesApartChangeNoVerdict) {
  const Report r = solve_file(test::data_path("agplib/randsimple-1000-1.pol"), {});
  ProofOptions off;
  off.separate_zones = false;
  int compared = 0, fewer = 0, failed = 0, proved = 0;
  long tested_on = 0, tested_off = 0;
  for (const GuardCell& c : guard_cells(r)) {
    if (c.kind != GuardKind::kMobile) continue;
    for (double s : {1.0, 1.6, 1.4, 1.25, 1.15, 1.08, 1.04, 1.02}) {
      GuardCell d = c;
      for (double& x : d.radii) x *= s;
      d.speed_ratio = proved_speed_ratio(d.roadmap, d.radii);
      const CellProof a = prove_cell(CellStrategy(d), {}), b = prove_cell(CellStrategy(d), off);
      if (a.verdict == ProofVerdict::kUnproved || b.verdict == ProofVerdict::kUnproved) continue;  // a limit
      ASSERT_EQ(a.verdict, b.verdict) << "scale " << s;
      EXPECT_EQ(a.reason, b.reason);
      ASSERT_EQ(a.counterexample.has_value(), b.counterexample.has_value());
      if (a.counterexample) {
        EXPECT_EQ(*a.counterexample, *b.counterexample);
        EXPECT_EQ(*a.counterexample_guard, *b.counterexample_guard);
      }
      EXPECT_LE(a.tested, b.tested);
      fewer += a.tested < b.tested;
      tested_on += a.tested;
      tested_off += b.tested;
      ++compared;
      failed += a.verdict == ProofVerdict::kFailed;
      proved += a.verdict == ProofVerdict::kProved;
    }
  }
  EXPECT_GT(failed, 0);
  EXPECT_GT(proved, 0);
  EXPECT_GT(fewer, 0) << "no proof used a separated leaf";
  std::printf("%d proofs compared: %d with fewer triangles; %ld triangles against %ld\n", compared, fewer, tested_on,
              tested_off);
}

}  // namespace
}  // namespace guardspeed
