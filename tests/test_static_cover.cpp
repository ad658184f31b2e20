#include <algorithm>
// The static cover (src/cover/): exact sight tests, visibility polygons, the cover and its proof.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cover/floor_index.h"
#include "cover/set_cover.h"
#include "cover/static_cover.h"
#include "cover/visibility_polygon.h"
#include "geometry/exact_geometry.h"
#include "geometry/triangulate.h"
#include "test_support.h"

using namespace guardspeed;
using namespace guardspeed::cover;
using guardspeed::test::load;

namespace {

const std::string kData = GUARDSPEED_DATA_DIR;

Point centre(const Polygon& p, const Triangulation& t, int k) {
  const FloorIndex f(p);
  Rational x = 0, y = 0;
  for (int v : t.triangles[k]) x += f.vertices()[v].x, y += f.vertices()[v].y;
  return {x / 3, y / 3};
}

}  // namespace

// Two exact answers that share no code: the floor's segment test, and membership in CGAL's
// visibility polygon (triangular expansion), for every vertex against many interior points.
TEST(StaticCover, SightTestAgreesWithVisibilityPolygons) {
  for (const std::string name : {"agplib/random-100-1.pol", "agplib/randsimple-100-1.pol", "agplib/randvon-100-1.pol",
                                  "with_holes/gB_simple-simple_25_100v-10h_1.pol", "with_holes/gD_ortho-ortho_20-100v-10h_1.pol"}) {
    const Polygon polygon = load(kData + "/" + name);
    const Triangulation tri = triangulate_polygon(polygon);
    const FloorIndex floor(polygon);
    const VisibilityOracle oracle(polygon);
    int checked = 0;
    for (std::size_t k = 0; k < tri.triangles.size(); k += 3) {
      const Point w = centre(polygon, tri, static_cast<int>(k));
      const VisibilityPolygon vis = oracle.visibility(w);
      for (int v = 0; v < floor.size(); ++v) {
        const bool in_polygon = locate_in_polygon(vis.ring, floor.vertices()[v]) >= 0;
        ASSERT_EQ(floor.sees(floor.vertices()[v], w), in_polygon)
            << name << ": vertex " << v << " (" << floor.vertices_d()[v].x << ", " << floor.vertices_d()[v].y
            << ") against the centre of triangle " << k;
        ++checked;
      }
    }
    EXPECT_GT(checked, 1000) << name;
  }
}

namespace {

using guardspeed::test::polygon_from;

StaticCover cover_of(const Polygon& p) {
  StaticCoverOptions o;
  o.threads = 2;
  return solve_static_cover(p, triangulate_polygon(p), o);
}

/// A comb: a base 1 high and k teeth 1 wide and `depth` high, gaps 1 wide between them.
Polygon comb(int k, int depth) {
  std::vector<std::pair<std::string, std::string>> c{{"0", "0"}, {std::to_string(2 * k - 1), "0"}};
  for (int i = k - 1; i >= 0; --i) {
    c.emplace_back(std::to_string(2 * i + 1), std::to_string(1 + depth));
    c.emplace_back(std::to_string(2 * i), std::to_string(1 + depth));
    if (i > 0) {
      c.emplace_back(std::to_string(2 * i), "1");
      c.emplace_back(std::to_string(2 * i - 1), "1");
    }
  }
  return polygon_from(c);
}

/// Exact, with code the cover does not use: the closed segment [p, q] in the closed floor.
bool floor_segment(const Polygon& p, const Point& a, const Point& b) {
  if (!guardspeed::test::reference_segment_inside(p.vertices, a, b)) return false;
  for (const auto& hole : p.holes)
    if (!segment_avoids_interior(hole, a, b)) return false;
  return true;
}

/// The points of a k x k grid over the polygon's box that lie in its floor (not strictly in a hole).
std::vector<Point> floor_grid(const Polygon& p, int k) {
  const BoxD box = bounding_box(p.vertices);
  std::vector<Point> out;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const Point x(Rational(box.x0) + (Rational(box.x1) - Rational(box.x0)) * Rational(2 * i + 1, 2 * k + 1),
                    Rational(box.y0) + (Rational(box.y1) - Rational(box.y0)) * Rational(2 * j + 1, 2 * k));
      if (guardspeed::test::reference_locate(p.vertices, x) < 0) continue;
      bool in_hole = false;
      for (const auto& h : p.holes) in_hole = in_hole || guardspeed::test::reference_locate(h, x) > 0;
      if (!in_hole) out.push_back(x);
    }
  return out;
}

/// The checks every delivered cover must pass, with assertions.
void expect_sound(const Polygon& p, const StaticCover& c, const std::string& label) {
  ASSERT_EQ(c.verdict, CoverVerdict::kProved) << label << ": " << c.reason;
  EXPECT_EQ(check_cover_proof(p, triangulate_polygon(p), c), "") << label;
  EXPECT_GE(static_cast<int>(c.guards.size()), c.lower_bound()) << label;
  ASSERT_EQ(c.private_witness.size(), c.guards.size()) << label;
  // Sampled, with code the cover does not use: every grid point of the floor is seen by a guard.
  const std::vector<Point> samples = floor_grid(p, 20);
  for (const Point& x : samples) {
    bool seen = false;
    for (const Point& g : c.guards) seen = seen || floor_segment(p, g, x);
    EXPECT_TRUE(seen) << label << ": (" << x.x.get_d() << ", " << x.y.get_d() << ") is seen by no guard";
  }
  EXPECT_GT(samples.size(), 20u) << label;
  // Irredundant: each guard's private witness is seen by it and by no other guard.
  for (std::size_t i = 0; i < c.guards.size(); ++i) {
    EXPECT_TRUE(floor_segment(p, c.guards[i], c.private_witness[i])) << label << ": guard " << i;
    for (std::size_t j = 0; j < c.guards.size(); ++j) {
      if (j != i) {
        EXPECT_FALSE(floor_segment(p, c.guards[j], c.private_witness[i])) << label << ": guards " << i << ", " << j;
      }
    }
  }
}

}  // namespace

TEST(StaticCover, CombWithKTeethNeedsK) {
  for (int k : {1, 2, 5, 9}) {
    const Polygon p = comb(k, 10);
    const StaticCover c = cover_of(p);
    expect_sound(p, c, "comb " + std::to_string(k));
    EXPECT_EQ(static_cast<int>(c.guards.size()), k) << "comb with " << k << " teeth";
    EXPECT_EQ(c.lower_bound(), k) << "comb with " << k << " teeth: the teeth's tips are pairwise invisible";
  }
}

namespace {

/// The point of ab nearest to x (the projection, clamped to the segment): where a patrol stands.
Point nearest_on_ab(const Point& a, const Point& b, const Point& x) {
  const Rational ux = b.x - a.x, uy = b.y - a.y;
  Rational t = ((x.x - a.x) * ux + (x.y - a.y) * uy) / (ux * ux + uy * uy);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  return {a.x + t * ux, a.y + t * uy};
}

/// What a mixed plan with patrols must satisfy, with code the cover does not use: every sampled
/// point of the floor is seen by a static guard or by a patrol standing where the intruder there
/// puts it, and each patrol's private witness is seen by it alone.
void expect_patrols_sound(const Polygon& p, const StaticCover& c, const std::string& label) {
  ASSERT_EQ(c.verdict, CoverVerdict::kProved) << label;
  EXPECT_EQ(check_cover_proof(p, triangulate_polygon(p), c), "") << label;
  const auto seen_by = [&](const Point& x, int skip_guard, int skip_patrol) {
    for (std::size_t g = 0; g < c.guards.size(); ++g)
      if (static_cast<int>(g) != skip_guard && floor_segment(p, c.guards[g], x)) return true;
    for (std::size_t k = 0; k < c.patrols.size(); ++k)
      if (static_cast<int>(k) != skip_patrol && floor_segment(p, nearest_on_ab(c.patrols[k].a, c.patrols[k].b, x), x))
        return true;
    return false;
  };
  for (const Point& x : floor_grid(p, 24))
    EXPECT_TRUE(seen_by(x, -1, -1)) << label << ": (" << x.x.get_d() << ", " << x.y.get_d() << ") is seen by no guard";
  for (std::size_t k = 0; k < c.patrols.size(); ++k) {
    const Patrol& q = c.patrols[k];
    EXPECT_TRUE(floor_segment(p, q.a, q.b)) << label << ": patrol " << k << "'s segment";
    EXPECT_EQ(q.speed_ratio, 1.0) << label;
    const Point& w = q.private_witness;
    EXPECT_TRUE(floor_segment(p, nearest_on_ab(q.a, q.b, w), w)) << label << ": patrol " << k << " misses its witness";
    EXPECT_FALSE(seen_by(w, -1, static_cast<int>(k))) << label << ": patrol " << k << "'s witness is not its own";
  }
  for (std::size_t g = 0; g < c.guards.size(); ++g)
    EXPECT_FALSE(seen_by(c.private_witness[g], static_cast<int>(g), -1)) << label << ": guard " << g << "'s witness";
}

}  // namespace

// A patrol on the comb's base sees up every tooth from the foot of the perpendicular: one guard
// at the intruder's speed where static guards need one per tooth.
TEST(StaticCover, PatrolsHoldWhatSeveralStaticGuardsNeed) {
  const Polygon p = comb(5, 10);
  StaticCoverOptions o;
  o.threads = 2;
  o.patrol_speed_cap = 1;
  const StaticCover c = solve_static_cover(p, triangulate_polygon(p), o);
  expect_patrols_sound(p, c, "comb 5");
  ASSERT_FALSE(c.patrols.empty());
  EXPECT_LT(c.total_guards(), 5);
  // Tampered certificates fail the check: a piece claimed from the wrong end, a segment moved out.
  StaticCover wrong = c;
  bool changed = false;
  for (CoverPiece& piece : wrong.pieces)
    if (piece.patrol >= 0 && piece.end == 3 && !changed) piece.end = 0, changed = true;
  ASSERT_TRUE(changed);
  EXPECT_NE(check_cover_proof(p, triangulate_polygon(p), wrong), "");
  wrong = c;
  wrong.patrols[0].b = Point(wrong.patrols[0].b.x, Rational(-1));
  EXPECT_NE(check_cover_proof(p, triangulate_polygon(p), wrong), "");
  wrong = c;
  wrong.patrols[0].speed_ratio = 0.5;
  EXPECT_NE(check_cover_proof(p, triangulate_polygon(p), wrong), "");
  // A cap below the intruder's speed allows none.
  o.patrol_speed_cap = 0.99;
  EXPECT_TRUE(solve_static_cover(p, triangulate_polygon(p), o).patrols.empty());
}

// The shared plans without holes where patrols pay: mixed plans re-checked with independent code.
TEST(StaticCover, MixedPlansWithPatrolsAreSound) {
  for (const std::string name : {"agplib/random-200-1.pol", "agplib/random-500-1.pol", "agplib/randvon-100-1.pol"}) {
    const Polygon p = load(kData + "/" + name);
    StaticCoverOptions o;
    o.threads = 2;
    o.patrol_speed_cap = 1;
    const StaticCover c = solve_static_cover(p, triangulate_polygon(p), o);
    expect_patrols_sound(p, c, name);
    const StaticCover alone = cover_of(p);
    EXPECT_LE(c.total_guards(), static_cast<int>(alone.guards.size())) << name;
    if (name == "agplib/random-500-1.pol") {
      EXPECT_LT(c.total_guards(), static_cast<int>(alone.guards.size())) << name;
    }
  }
}

TEST(StaticCover, StarShapedPolygonNeedsOne) {
  // A five-pointed star (its kernel is the inner pentagon) and the office-like hexagon H2.
  const Polygon star = polygon_from({{"0", "-10"}, {"3", "-4"}, {"10", "-3"}, {"5", "1"}, {"6", "8"}, {"0", "4"},
                                     {"-6", "8"}, {"-5", "1"}, {"-10", "-3"}, {"-3", "-4"}});
  const Polygon h2 = polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}});
  for (const Polygon* p : {&star, &h2}) {
    const StaticCover c = cover_of(*p);
    expect_sound(*p, c, "star-shaped");
    EXPECT_EQ(c.guards.size(), 1u);
  }
}

TEST(StaticCover, FindsAnOptimumThatNeedsAGuardOffTheVertices) {
  // A pinwheel: four arms round a 4 x 4 square, each off-centre. Only the centre (2, 2) sees
  // all four arms' ends, and it is no vertex: every vertex guard plan needs 2 or more.
  const Polygon p = polygon_from({{"0", "-4"}, {"2", "-4"}, {"2", "0"}, {"8", "0"}, {"8", "2"}, {"4", "2"}, {"4", "8"},
                                  {"2", "8"}, {"2", "4"}, {"-4", "4"}, {"-4", "2"}, {"0", "2"}});
  const StaticCover c = cover_of(p);
  expect_sound(p, c, "pinwheel");
  ASSERT_EQ(c.guards.size(), 1u);
  EXPECT_TRUE(c.guards[0] == Point(2, 2)) << c.guards[0].x << ", " << c.guards[0].y;
  for (const Point& v : p.vertices) EXPECT_FALSE(c.guards[0] == v);
  // No single vertex sees everything (so a vertex-only solver would need 2).
  const FloorIndex floor(p);
  for (const Point& v : p.vertices) {
    bool all = true;
    for (const Point& w : p.vertices) all = all && floor.sees(v, w);
    EXPECT_FALSE(all);
  }
}

TEST(StaticCover, SharedPlansAreProvedIrredundantAndAboveTheirLowerBound) {
  for (const std::string name :
       {"agplib/randsimple-20-1.pol", "agplib/random-40-1.pol", "agplib/randvon-100-1.pol", "agplib/vonkoch-100-1.pol",
        "agplib/min-50-1.pol", "ipa_csv/skimage-horse.csv", "ipa_csv/held-7a.csv", "sbd_cgal_poly/srpg_iso0000059.poly",
        "with_holes/gB_simple-simple_25_100v-10h_1.pol", "with_holes/gD_ortho-ortho_20-100v-10h_1.pol",
        "with_holes/spike100n1.pol", "with_holes/general_120_4.graphml.xz"}) {
    const Polygon p = load(kData + "/" + name);
    expect_sound(p, cover_of(p), name);
  }
}

// The lower bound's witnesses, against visibility polygons of another CGAL algorithm (rotational
// sweep) and plain exact predicates: no two of them have a common point in sight.
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Rotational_sweep_visibility_2.h>

#include "geometry/cgal_exact.h"

TEST(StaticCover, LowerBoundWitnessesShareNoPointInSight) {
  using K = CGAL::Epeck;
  using Arr = CGAL::Arrangement_2<CGAL::Arr_segment_traits_2<K>>;
  const auto exact = [](const K::Point_2& q) { return cgal::to_exact(q); };
  const auto point = [](const Point& p) { return cgal::to_point(p); };
  for (const std::string name : {"agplib/randsimple-60-1.pol", "agplib/random-100-1.pol", "with_holes/gB_simple-simple_25_100v-10h_1.pol"}) {
    const Polygon p = load(kData + "/" + name);
    const StaticCover c = cover_of(p);
    ASSERT_EQ(c.verdict, CoverVerdict::kProved) << name;
    ASSERT_GE(c.lower_bound(), 2) << name;
    Arr env;
    std::vector<Arr::X_monotone_curve_2> segs;
    const auto add = [&](const std::vector<Point>& r) {
      for (std::size_t i = 0; i < r.size(); ++i) segs.emplace_back(point(r[i]), point(r[(i + 1) % r.size()]));
    };
    add(p.vertices);
    for (const auto& h : p.holes) add(h);
    CGAL::insert_non_intersecting_curves(env, segs.begin(), segs.end());
    Arr::Face_const_handle floor;
    for (auto e = env.halfedges_begin(); e != env.halfedges_end(); ++e)
      if (e->source()->point() == point(p.vertices[0]) && e->target()->point() == point(p.vertices[1])) floor = e->face();
    CGAL::Rotational_sweep_visibility_2<Arr> sweep(env);
    std::vector<std::vector<Point>> vis;
    for (const Point& w : c.lower_bound_witnesses) {
      Arr out;
      const auto f = sweep.compute_visibility(point(w), floor, out);
      std::vector<Point> ring;
      auto e = f->outer_ccb();
      const auto first = e;
      do ring.push_back(exact(e->source()->point()));
      while (++e != first);
      vis.push_back(ring);
    }
    for (std::size_t a = 0; a < vis.size(); ++a)
      for (std::size_t b = a + 1; b < vis.size(); ++b) {
        bool meet = locate_in_polygon(vis[a], vis[b][0]) >= 0 || locate_in_polygon(vis[b], vis[a][0]) >= 0;
        for (std::size_t i = 0; i < vis[a].size() && !meet; ++i)
          for (std::size_t j = 0; j < vis[b].size() && !meet; ++j)
            meet = segments_intersect(vis[a][i], vis[a][(i + 1) % vis[a].size()], vis[b][j], vis[b][(j + 1) % vis[b].size()]);
        EXPECT_FALSE(meet) << name << ": lower-bound witnesses " << a << " and " << b << " see a common point";
      }
  }
}

#include "report/write_certificate.h"

// The certificate's static cover re-checked from its JSON alone, with the tests' own predicates:
// the pieces fill the floor's triangles (areas, containment), and each guard sees its pieces'
// corners (the hull's boundary then lies in the simply connected floor).
TEST(StaticCover, CertificateRechecksIndependently) {
  SolveOptions o;
  o.plan = PlanChoice::kCover;
  const Report r = solve_file(std::string(GUARDSPEED_EXAMPLES_DIR) + "/office.wkt", o);
  ASSERT_TRUE(r.cover_delivered);
  const auto cert = certificate_to_json(r, {});
  const auto& c = cert.at("static_cover");
  const auto point = [](const nlohmann::ordered_json& j) {
    return Point(Rational(j.at(0).get<std::string>()), Rational(j.at(1).get<std::string>()));
  };
  std::vector<Point> ring, guards;
  for (const auto& p : cert.at("polygon")) ring.push_back(point(p));
  for (const auto& g : c.at("guards")) guards.push_back(point(g));
  const auto twice_area = [](const std::vector<Point>& v) {
    Rational a = 0;
    for (std::size_t i = 0; i < v.size(); ++i) a += v[i].x * v[(i + 1) % v.size()].y - v[(i + 1) % v.size()].x * v[i].y;
    return a;
  };
  std::vector<Rational> filled(c.at("triangles").size(), 0);
  int corners = 0;
  for (const auto& piece : c.at("pieces")) {
    std::vector<Point> poly;
    for (const auto& p : piece.at("polygon")) poly.push_back(point(p));
    const int t = piece.at("triangle").get<int>();
    std::vector<Point> tri;
    for (const auto& v : c.at("triangles").at(t)) tri.push_back(ring.at(v.get<int>()));
    for (const Point& q : poly) {
      EXPECT_GE(guardspeed::test::reference_locate(tri, q), 0) << "a piece leaves its triangle";
      EXPECT_TRUE(guardspeed::test::reference_segment_inside(ring, guards.at(piece.at("guard").get<int>()), q))
          << "a guard does not see its piece's corner";
      ++corners;
    }
    EXPECT_GT(twice_area(poly), 0);
    filled[t] += twice_area(poly);
  }
  Rational floor_area = 0;
  for (std::size_t t = 0; t < filled.size(); ++t) {
    std::vector<Point> tri;
    for (const auto& v : c.at("triangles").at(t)) tri.push_back(ring.at(v.get<int>()));
    EXPECT_EQ(filled[t], twice_area(tri)) << "triangle " << t;
    floor_area += twice_area(tri);
  }
  EXPECT_EQ(floor_area, twice_area(ring));
  EXPECT_GT(corners, 100);
  // Disjoint interiors within a triangle (so the equal areas mean they fill it).
  for (std::size_t a = 0; a < c.at("pieces").size(); ++a)
    for (std::size_t b = a + 1; b < c.at("pieces").size(); ++b) {
      const auto &pa = c.at("pieces").at(a), &pb = c.at("pieces").at(b);
      if (pa.at("triangle") != pb.at("triangle")) continue;
      std::vector<Point> A, B;
      for (const auto& p : pa.at("polygon")) A.push_back(point(p));
      for (const auto& p : pb.at("polygon")) B.push_back(point(p));
      EXPECT_TRUE(guardspeed::test::separated(A, B)) << "pieces " << a << " and " << b << " overlap";
    }
}

// Mixed plans: static guards that share what they see, plus some of the cell plan's proved mobile
// cells. Fewer guards than the static cover on these two and better than the cell plan, every point of the floor in a chosen
// mobile cell or seen by a static guard (sampled, with the tests' own predicates), speed within
// the cell plan's.
TEST(StaticCover, MixedPlansUseMobileCellsToGoBelowTheStaticCover) {
  for (const std::string name : {"agplib/random-40-1.pol", "agplib/random-100-1.pol"}) {
    const std::string path = kData + "/" + name;
    SolveOptions fewest, cover, cells;
    fewest.plan = PlanChoice::kFewest;
    cover.plan = PlanChoice::kCover;
    cells.plan = PlanChoice::kCells;
    const Report r = solve_file(path, fewest), s = solve_file(path, cover), c = solve_file(path, cells);
    ASSERT_TRUE(r.cover_delivered) << name;
    ASSERT_FALSE(r.cover_mobile_cells.empty()) << name;
    EXPECT_TRUE(r.proved()) << name;
    EXPECT_EQ(r.cover_check, "") << name;
    EXPECT_EQ(r.guards_total, static_cast<int>(r.static_cover->guards.size() + r.cover_mobile_cells.size())) << name;
    EXPECT_LT(r.guards_total, s.guards_total) << name << ": below the static cover";
    // Better than the cell plan: fewer guards, or as many at a lower speed.
    EXPECT_TRUE(r.guards_total < c.guards_total || (r.guards_total == c.guards_total && r.speed_ratio < c.speed_ratio))
        << name << ": " << r.guards_total << " at " << r.speed_ratio << " against the cells' " << c.guards_total << " at "
        << c.speed_ratio;
    EXPECT_LE(r.speed_ratio, c.speed_ratio) << name;
    std::vector<std::vector<Point>> rings;
    for (int id : r.cover_mobile_cells) {
      const MergedCell& m = r.cells.at(id);
      ASSERT_EQ(m.guards.size(), 1u);
      EXPECT_EQ(m.guards[0].kind, GuardKind::kMobile);
      EXPECT_TRUE(m.check.ok());
      EXPECT_LE(m.speed_ratio, r.speed_ratio);
      rings.push_back(cycle_points(r.polygon.vertices, m.vertices));
    }
    const Polygon& p = r.polygon;
    int in_cells = 0, by_static = 0;
    for (const Point& x : floor_grid(p, 30)) {
      bool held = false;
      for (const auto& ring : rings) held = held || guardspeed::test::reference_locate(ring, x) >= 0;
      if (held) {
        ++in_cells;
        continue;
      }
      bool seen = false;
      for (const Point& g : r.static_cover->guards) seen = seen || guardspeed::test::reference_segment_inside(p.vertices, g, x);
      EXPECT_TRUE(seen) << name << ": (" << x.x.get_d() << ", " << x.y.get_d() << ") in no mobile cell and seen by no static guard";
      by_static += seen;
    }
    EXPECT_GT(in_cells, 0) << name;
    EXPECT_GT(by_static, 0) << name;
  }
}

// Offered mobile cells may overlap; the program chooses at most one of a packing group, and a
// column of a group is never used to drop another as dominated (that swap could break the group).
TEST(SetCover, PackingGroupsAreKeptAndNeverDominate) {
  using guardspeed::cover::solve_set_cover;
  // Rows 0 and 1; columns 0 and 1 (one each, cost 1, packed together), column 2 both (cost 3).
  const std::vector<std::vector<int>> rows{{0, 2}, {1, 2}};
  EXPECT_EQ(solve_set_cover(3, rows, {}, 10, {1, 1, 3}).chosen, (std::vector<int>{0, 1}));
  EXPECT_EQ(solve_set_cover(3, rows, {}, 10, {1, 1, 3}, {{0, 1}}).chosen, (std::vector<int>{2}));
  // Column 0 (free) sees row 0 only, a subset of packed column 1's rows at the same cost: were it
  // dropped for column 1, rows 0 and 2 would need both packed columns.
  const std::vector<std::vector<int>> rows2{{0, 1}, {1, 2}, {2}};
  EXPECT_EQ(solve_set_cover(3, rows2, {}, 10, {}, {{1, 2}}).chosen, (std::vector<int>{0, 2}));
  // A start that breaks a group is not handed to CBC (and never returned).
  EXPECT_EQ(solve_set_cover(3, rows, {0, 1}, 10, {1, 1, 3}, {{0, 1}}).chosen, (std::vector<int>{2}));
}

// Mixed plans choose among every proved mobile cell the merge can form (they overlap), not only
// the merged plan's own. Where a chosen one is not a cell of the merged plan, the cells are
// formed round it: every piece in exactly one proved cell, the hand-over premises holding, the
// chosen cells mobile and within the cap, the certificate's cells those of the new plan.
TEST(StaticCover, MixedPlansMayUseMobileCellsBeyondTheMergedPlan) {
  const std::string path = kData + "/agplib/random-1000-1.pol";
  SolveOptions fewest, cells;
  fewest.plan = PlanChoice::kFewest;
  fewest.cover.patrol_passes = 0;  // mobile cells and static guards only: the cells are what this is about
  cells.plan = PlanChoice::kCells;
  const Report r = solve_file(path, fewest), c = solve_file(path, cells);
  ASSERT_TRUE(r.cover_delivered);
  ASSERT_TRUE(r.proved());
  EXPECT_EQ(r.handover, "");
  EXPECT_TRUE(r.mobile_candidates.empty());
  EXPECT_EQ(r.cell_guards_total, c.guards_total);
  EXPECT_LE(r.speed_ratio, c.speed_ratio);
  std::vector<int> owner(r.partition.pieces.size(), -1);
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    EXPECT_TRUE(r.cells[i].check.ok()) << "cell " << i;
    for (int p : r.cells[i].pieces) {
      EXPECT_EQ(owner.at(p), -1) << "piece " << p << " in two cells";
      owner.at(p) = static_cast<int>(i);
    }
  }
  EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0) << "a piece in no cell";
  std::vector<std::vector<int>> merged;
  for (const MergedCell& m : c.cells) merged.push_back(m.pieces);
  std::sort(merged.begin(), merged.end());
  int beyond = 0;
  for (int id : r.cover_mobile_cells) {
    const MergedCell& m = r.cells.at(id);
    ASSERT_EQ(m.guards.size(), 1u);
    EXPECT_EQ(m.guards[0].kind, GuardKind::kMobile);
    EXPECT_LE(m.speed_ratio, r.speed_cap);
    beyond += !std::binary_search(merged.begin(), merged.end(), m.pieces);
  }
  EXPECT_GT(beyond, 0) << "every chosen mobile cell is one of the merged plan's";
  // Fewer guards than the merged plan's own mobile cells alone give the same program.
  const guardspeed::CoverOutcome own =
      guardspeed::compute_static_cover(guardspeed::report_floor(c), fewest, {}, guardspeed::mobile_cell_offers(c), &c.triangulation);
  ASSERT_TRUE(own.ok());
  EXPECT_LT(r.guards_total, static_cast<int>(own.cover->guards.size() + own.cover->mobile_cells.size()));
}
