// Exact geodesics and hub-and-spoke roadmaps (model §4), and the speeds they give.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "geodesic.h"
#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "pipeline.h"
#include "test_support.h"
#include "strategy/plan_mobile_guard.h"

namespace guardspeed {
namespace {

using roadmap::PieceGeodesics;
using test::polygon_from;

const MobilePlan& only_mobile(const Report& r) {
  for (const auto& m : r.mobile)
    if (!m.empty()) return m.front();
  throw std::runtime_error("no mobile piece");
}

TEST(Roadmap, H1HasTheOraclesLegAndSpeed) {
  const Report r = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}}), test::paper_plan());
  const MobilePlan& m = only_mobile(r);
  ASSERT_EQ(m.roadmap.spokes.size(), 1u);
  EXPECT_NEAR(m.roadmap.spokes[0].path.length, 6.0 / 5, 1e-9);  // |gamma_p|
  EXPECT_NEAR(m.program.clearance[0], 3.0, 1e-12);               // o_12
  EXPECT_NEAR(r.speed_ratio, 2.0 / 5, 1e-9);
  // V_g* scales with V_e.
  SolveOptions fast = test::paper_plan();
  fast.evader_speed = 2.5;
  const Report r2 = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}}), fast);
  EXPECT_NEAR(r2.speed_ratio * r2.evader_speed, 2.5 * 2.0 / 5, 1e-9);
}

TEST(Roadmap, H2IsStaticWithZeroSpeed) {
  const Report r = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}}), test::paper_plan());
  EXPECT_EQ(r.speed_ratio, 0.0);
  EXPECT_TRUE(r.mobile[0].empty());
}

TEST(Roadmap, OwnHexagonsWithDisjointStarRegionsMatchHandWork) {
  // Symmetric notch: S(7,1) = (32/5,0),(10,0),(10,1),(7,1); S(3,1) = (0,0),(18/5,0),(3,1),(0,1).
  // Closest points (18/5,0) and (32/5,0) along the floor: |gamma_p| = 14/5, o_12 = 4: V = 7/10.
  const Report a = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"7", "1"}, {"3", "1"}, {"0", "6"}}), test::paper_plan());
  EXPECT_NEAR(only_mobile(a).roadmap.spokes.at(0).path.length, 14.0 / 5, 1e-9);
  EXPECT_NEAR(a.speed_ratio, 7.0 / 10, 1e-9);
  // H1 mirrored (x -> -x) and doubled: the ratio is scale- and mirror-invariant, 2/5.
  const Report b = solve_polygon(polygon_from({{"0", "0"}, {"0", "8"}, {"-6", "2"}, {"-12", "2"}, {"-20", "12"},
                                               {"-20", "0"}}),
                                 test::paper_plan());
  EXPECT_NEAR(only_mobile(b).roadmap.spokes.at(0).path.length, 12.0 / 5, 1e-9);
  EXPECT_NEAR(b.speed_ratio, 2.0 / 5, 1e-9);
}

/// Random exact points inside a ring.
std::vector<Point> sample_inside(const std::vector<Point>& ring, int count, std::mt19937& rng) {
  const BoxD box = bounding_box(ring);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
  std::vector<Point> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 100 * count; ++tries) {
    const Point p{Rational(ux(rng)), Rational(uy(rng))};
    if (locate_in_polygon(ring, p) >= 0) out.push_back(p);
  }
  return out;
}

void expect_path_inside(const PieceGeodesics& g, const Path& path, const std::string& where) {
  double len = 0;
  for (std::size_t k = 0; k + 1 < path.points.size(); ++k) {
    EXPECT_TRUE(g.visible(path.points[k], path.points[k + 1])) << where;
    len += segment_length(path.points[k], path.points[k + 1]);
  }
  EXPECT_NEAR(len, path.length, 1e-9 * std::max(1.0, len)) << where;
}

TEST(Geodesic, ShortestPathPropertiesOnMobilePieces) {
  std::mt19937 rng(99);
  int pieces = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/random-500-1.pol", "ipa_csv/mei-5.csv",
                           "office_like/simple_600_1.graphml.xz", "agplib/vonkoch-500-1.pol"}) {
    const Polygon poly = test::load(test::data_path(file));
    const Report r = solve_polygon(poly, test::paper_plan());
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      if (r.plans[k].geometry.reflex.size() < 2) continue;
      const auto ring = test::ring_of(poly, r.partition.pieces[k].vertices);
      const PieceGeodesics g(ring);
      const auto pts = sample_inside(ring, 6, rng);
      for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = 0; j < pts.size(); ++j) {
          const Path p = g.shortest_path(pts[i], pts[j]);
          const double straight = segment_length(pts[i], pts[j]);
          EXPECT_GE(p.length, straight * (1 - 1e-12)) << file;
          if (g.visible(pts[i], pts[j])) {
            EXPECT_NEAR(p.length, straight, 1e-9 * std::max(1.0, straight)) << file;
          }
          expect_path_inside(g, p, file);
          for (std::size_t l = 0; l < pts.size(); l += 2) {
            const double via = g.shortest_path(pts[i], pts[l]).length + g.shortest_path(pts[l], pts[j]).length;
            EXPECT_LE(p.length, via * (1 + 1e-12) + 1e-12) << file << ": triangle inequality";
          }
        }
      if (++pieces > 40 || HasFailure()) return;
    }
  }
}

/// The exact closest pair of two regions and its squared distance, by brute force over every
/// candidate pair (vertices of one against vertices and feet of perpendiculars on the other).
std::pair<std::pair<Point, Point>, Rational> brute_force_closest(const std::vector<Point>& a,
                                                                 const std::vector<Point>& b) {
  std::optional<Rational> best;
  std::pair<Point, Point> pair;
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}})
    for (const Point& p : *from) {
      std::vector<Point> cands(to->begin(), to->end());
      if (to->size() >= 2)
        for (std::size_t k = 0; k < to->size(); ++k)
          cands.push_back(nearest_on_segment((*to)[k], (*to)[(k + 1) % to->size()], p));
      for (const Point& c : cands) {
        const Rational dx = c.x - p.x, dy = c.y - p.y, d2 = dx * dx + dy * dy;
        if (!best || d2 < *best) {
          best = d2;
          pair = {p, c};
        }
      }
    }
  return {pair, *best};
}

TEST(Geodesic, StraightRegionLegsAreTheExactClosestPair) {
  // The builder rules candidates out by floating-point distances with an error bound; when the
  // exact closest pair of the two regions see each other, the leg must still be exactly that.
  int straight = 0;
  for (const char* file : {"agplib/randsimple-1000-1.pol", "agplib/random-1000-1.pol", "ipa_csv/mei-5.csv",
                           "office_like/simple_1600_1.graphml.xz", "sbd_cgal_poly/srpg_iso0000245.poly"}) {
    const Polygon poly = test::load(test::data_path(file));
    const Report r = solve_polygon(poly, test::paper_plan());
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      const PiecePlan& plan = r.plans[k];
      if (plan.plan == PlanKind::kSplit || plan.geometry.reflex.size() < 2) continue;
      const std::vector<int>& cycle = r.partition.pieces[k].vertices;
      const PieceGeodesics geo(test::ring_of(poly, cycle));
      std::vector<std::vector<Point>> stars;
      for (int c : plan.geometry.reflex)
        stars.push_back(exact_star_region(
            poly.vertices, cycle, static_cast<int>(std::find(cycle.begin(), cycle.end(), c) - cycle.begin())));
      for (std::size_t i = 0; i < stars.size(); ++i)
        for (std::size_t j = 0; j < stars.size(); ++j) {
          // Region to region, and piece vertex (as a one-point region) to region.
          const std::vector<Point> from = i == j ? std::vector<Point>{poly.vertices[cycle[i % cycle.size()]]} : stars[i];
          if (roadmap::common_point(from, stars[j])) continue;
          const Path p = geo.shortest_path(from, stars[j]);
          const auto [pair, d2] = brute_force_closest(from, stars[j]);
          EXPECT_GE(p.length, std::sqrt(d2.get_d()) * (1 - 1e-12)) << file << " piece " << k;
          if (!geo.visible(pair.first, pair.second)) continue;
          ASSERT_EQ(p.points.size(), 2u) << file << " piece " << k;
          const Rational dx = p.points[1].x - p.points[0].x, dy = p.points[1].y - p.points[0].y;
          ASSERT_EQ(Rational(dx * dx + dy * dy), d2) << file << " piece " << k;
          ++straight;
        }
    }
  }
  EXPECT_GT(straight, 100);
}

TEST(Roadmap, PlanAbandonedAboveALimitIsTheFullPlanBelowIt) {
  // What a merge asks: the same plan when its score is within the limit, and none (infinite
  // speed, no roadmap) when it is above, found early.
  int kept = 0, abandoned = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/random-500-1.pol", "ipa_csv/mei-5.csv",
                           "agplib/randsimple-1000-1.pol", "agplib/vonkoch-500-1.pol"}) {
    const Polygon poly = test::load(test::data_path(file));
    const SolveOptions options = test::paper_plan();
    const Report r = solve_polygon(poly, options);
    for (std::size_t k = 0; k < r.plans.size(); ++k) {
      const PieceGeometry& g = r.plans[k].geometry;
      if (g.reflex.size() < 2 || !g.kernel_empty()) continue;
      const std::vector<int>& cycle = r.partition.pieces[k].vertices;
      const MobilePlan full = plan_mobile_guard(poly.vertices, cycle, g, options);
      const MobilePlan within = plan_mobile_guard(poly.vertices, cycle, g, options, full.closed_form_ratio);
      EXPECT_EQ(within.speed.ratio, full.speed.ratio) << file << " piece " << k;
      EXPECT_TRUE(within.roadmap.hub == full.roadmap.hub) << file << " piece " << k;
      ASSERT_EQ(within.roadmap.spokes.size(), full.roadmap.spokes.size()) << file << " piece " << k;
      for (std::size_t j = 0; j < full.roadmap.spokes.size(); ++j)
        EXPECT_TRUE(within.roadmap.spokes[j].path.points == full.roadmap.spokes[j].path.points) << file;
      ++kept;
      const MobilePlan above = plan_mobile_guard(poly.vertices, cycle, g, options, full.closed_form_ratio * (1 - 1e-9));
      EXPECT_TRUE(std::isinf(above.speed.ratio)) << file << " piece " << k;
      EXPECT_TRUE(above.roadmap.spokes.empty()) << file << " piece " << k;
      ++abandoned;
    }
  }
  EXPECT_GT(kept, 20);
  EXPECT_EQ(abandoned, kept);
}

TEST(Roadmap, EveryMobileGuardOfEverySharedPolygonIsValid) {
  int guards = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Polygon poly = test::load(test::data_path(file));
    const Report r = solve_polygon(poly, test::paper_plan());
    double system = 0;
    for (std::size_t k = 0; k < r.plans.size(); ++k)
      for (const MobilePlan& m : r.mobile[k]) {
        ++guards;
        const PiecePlan& plan = r.plans[k];
        const std::vector<int>& cycle =
            plan.plan == PlanKind::kSplit ? plan.parts[m.part].vertices : r.partition.pieces[k].vertices;
        const PieceGeometry& g = plan.plan == PlanKind::kSplit ? plan.parts[m.part].geometry : plan.geometry;
        const auto ring = test::ring_of(poly, cycle);
        const PieceGeodesics geo(ring);
        const std::string where = file + " piece " + std::to_string(k);
        EXPECT_GE(locate_in_polygon(ring, m.roadmap.hub), 0) << where << ": hub outside the piece";
        EXPECT_FALSE(m.roadmap.spokes.empty()) << where;
        for (const Spoke& s : m.roadmap.spokes) {
          EXPECT_EQ(s.path.points.front(), m.roadmap.hub) << where;
          const int pos = static_cast<int>(std::find(cycle.begin(), cycle.end(), s.corner) - cycle.begin());
          const auto star = exact_star_region(poly.vertices, cycle, pos);
          EXPECT_GE(locate_in_polygon(star, s.path.points.back()), 0) << where << ": spoke ends outside S(C_j)";
          EXPECT_EQ(locate_in_polygon(star, m.roadmap.hub), -1) << where << ": a spoke to a region holding the hub";
          expect_path_inside(geo, s.path, where);
        }
        // Corners without a spoke are seen around from the hub.
        EXPECT_LE(m.roadmap.spokes.size(), g.reflex.size()) << where;
        EXPECT_EQ(solvers::constraint_violation(m.program, m.speed.radii), "") << where;
        system = std::max(system, m.speed.ratio);
      }
    EXPECT_DOUBLE_EQ(r.speed_ratio, system) << file;
    if (HasFailure()) return;
  }
  EXPECT_GT(guards, 100);
}

}  // namespace
}  // namespace guardspeed

namespace guardspeed {
namespace {

TEST(JointProgram, NeverWorseThanFixedAndVerifiedExactly) {
  SolveOptions joint = test::paper_plan();
  joint.joint = true;
  int guards = 0, improved = 0;
  for (const char* file : {"agplib/randsimple-2500-1.pol", "agplib/random-1000-1.pol", "agplib/randsimple-500-1.pol"}) {
    const Polygon poly = test::load(test::data_path(file));
    const Report fixed = solve_polygon(poly, test::paper_plan());
    const Report r = solve_polygon(poly, joint);
    EXPECT_LE(r.speed_ratio, fixed.speed_ratio * (1 + 1e-12)) << file;
    for (std::size_t k = 0; k < r.plans.size(); ++k)
      for (std::size_t i = 0; i < r.mobile[k].size(); ++i) {
        const MobilePlan& m = r.mobile[k][i];
        if (!m.joint) continue;
        ++guards;
        const std::string where = std::string(file) + " piece " + std::to_string(k);
        // The same piece planned without --joint gives the fixed optimum the report starts from.
        EXPECT_NEAR(m.joint->fixed_ratio, fixed.mobile[k][i].closed_form_ratio, 1e-12) << where;
        EXPECT_LE(m.speed.ratio, m.joint->fixed_ratio * (1 + 1e-12)) << where;
        EXPECT_LE(m.joint->ipopt_ratio, m.joint->fixed_ratio * (1 + 1e-12)) << where;
        EXPECT_LE(m.joint->nlopt_ratio, m.joint->fixed_ratio * (1 + 1e-12)) << where;
        improved += m.speed.ratio < m.joint->fixed_ratio * (1 - 1e-9);
        // The moved roadmap is valid exactly.
        const std::vector<int>& cycle = r.plans[k].plan == PlanKind::kSplit ? r.plans[k].parts[m.part].vertices
                                                                            : r.partition.pieces[k].vertices;
        const PieceGeometry& g = r.plans[k].plan == PlanKind::kSplit ? r.plans[k].parts[m.part].geometry
                                                                     : r.plans[k].geometry;
        const auto ring = test::ring_of(poly, cycle);
        EXPECT_GE(locate_in_polygon(ring, m.roadmap.hub), 0) << where;
        for (std::size_t c = 0; c < g.reflex.size(); ++c) {
          const int pos = static_cast<int>(std::find(cycle.begin(), cycle.end(), g.reflex[c]) - cycle.begin());
          const auto star = exact_star_region(poly.vertices, cycle, pos);
          const auto spoke = std::find_if(m.roadmap.spokes.begin(), m.roadmap.spokes.end(),
                                          [&](const Spoke& s) { return s.corner == g.reflex[c]; });
          if (spoke == m.roadmap.spokes.end()) {
            EXPECT_GE(locate_in_polygon(star, m.roadmap.hub), 0) << where << ": a corner lost its view";
          } else {
            EXPECT_GE(locate_in_polygon(star, spoke->path.points.back()), 0) << where;
            EXPECT_TRUE(segment_in_polygon(ring, spoke->path.points.front(), spoke->path.points.back())) << where;
          }
        }
        EXPECT_EQ(solvers::constraint_violation(m.program, m.speed.radii), "") << where;
      }
  }
  EXPECT_GT(guards, 20);
  EXPECT_GE(improved, 1) << "the joint program should lower some piece's speed";
}

}  // namespace
}  // namespace guardspeed
