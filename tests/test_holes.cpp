// Floor plans with holes (docs/holes.md): reading every format, exact validation, the cut
// polygon, pieces that tile the floor, static guards on loops round holes, proofs, simulated
// intruders round holes and across cuts, the report's numbering, and simple plans unchanged.
#include <cmath>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "error.h"
#include "geometry/exact_geometry.h"
#include "geometry/generate_polygon.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "pipeline.h"
#include "report/write_json.h"
#include "strategy/simulate.h"
#include "strategy/strategy.h"
#include "test_support.h"

namespace guardspeed {
namespace {

Polygon parsed(const std::string& text, InputFormat format) {
  return validate_polygon(parse_polygon_text(text, format, "plan"));
}

/// A ring rotated to start at its smallest point (rings compare up to the starting vertex).
std::vector<Point> canonical(std::vector<Point> ring) {
  std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
  return ring;
}

TEST(Holes, EveryFormatReadsTheSameRings) {
  // A 10 x 10 room, a triangular pillar and a square one.
  const std::string wkt = "POLYGON((0 0, 10 0, 10 10, 0 10), (2 2, 4 2, 3 4), (6 6, 8 6, 8 8, 6 8))";
  const std::string geojson =
      R"({"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]],)"
      R"([[2,2],[4,2],[3,4],[2,2]],[[6,6],[8,6],[8,8],[6,8],[6,6]]]}})";
  const std::string csv = "0,0,10,0,10,-10,0,-10\n2,-2,4,-2,3,-4\n6,-6,8,-6,8,-8,6,-8\n";
  const std::string pol = "4 0/1 0/1 10/1 0/1 10/1 10/1 0/1 10/1 2 3 2/1 2/1 4/1 2/1 3/1 4/1 4 6/1 6/1 8/1 6/1 8/1 8/1 6/1 8/1";
  const std::string poly = "4 0 0 10 0 10 10 0 10\n2\n3 2 2 4 2 3 4\n4 6 6 8 6 8 8 6 8\n";
  std::ostringstream graphml;
  graphml << "<graphml><key id=\"x\" for=\"node\" attr.name=\"vertex-coordinate-x\"/>"
             "<key id=\"y\" for=\"node\" attr.name=\"vertex-coordinate-y\"/><graph>";
  const std::vector<std::vector<std::pair<int, int>>> rings{
      {{2, 2}, {4, 2}, {3, 4}}, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{6, 6}, {8, 6}, {8, 8}, {6, 8}}};
  int id = 0;
  for (const auto& r : rings) {
    const int first = id;
    for (const auto& [x, y] : r)
      graphml << "<node id=\"n" << id++ << "\"><data key=\"x\">" << x << "</data><data key=\"y\">" << y << "</data></node>";
    for (int k = first; k < id; ++k)
      graphml << "<edge source=\"n" << k << "\" target=\"n" << (k + 1 < id ? k + 1 : first) << "\"/>";
  }
  graphml << "</graph></graphml>";

  const Polygon reference = parsed(wkt, InputFormat::kWkt);
  ASSERT_EQ(reference.holes.size(), 2u);
  EXPECT_GT(area_sign(reference.vertices), 0) << "outer ring counter-clockwise";
  for (const auto& hole : reference.holes) EXPECT_LT(area_sign(hole), 0) << "holes clockwise";
  const std::vector<std::pair<std::string, InputFormat>> inputs{{geojson, InputFormat::kGeoJson},
                                                                {csv, InputFormat::kCsv},
                                                                {pol, InputFormat::kPol},
                                                                {poly, InputFormat::kPoly},
                                                                {graphml.str(), InputFormat::kGraphml}};
  for (const auto& [text, format] : inputs) {
    const Polygon p = parsed(text, format);
    EXPECT_EQ(canonical(p.vertices), canonical(reference.vertices)) << format_name(format);
    ASSERT_EQ(p.holes.size(), 2u) << format_name(format);
    std::vector<std::vector<Point>> a, b;
    for (const auto& h : p.holes) a.push_back(canonical(h));
    for (const auto& h : reference.holes) b.push_back(canonical(h));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << format_name(format);
  }
}

/// The floor's area (twice): the outer ring's minus the holes'.
Rational twice_floor_area(const CutPolygon& cut) {
  Rational a = twice_signed_area(cut.outer);
  for (const auto& h : cut.holes) a += twice_signed_area(h);  // clockwise: negative
  return a;
}

/// The invariants of a plan with holes.
void expect_sound_holed_plan(const Report& r, const std::string& label) {
  ASSERT_TRUE(r.cut.has_value()) << label;
  const CutPolygon& cut = *r.cut;
  const int n = cut.input_vertices(), h = r.holes;
  EXPECT_EQ(h, static_cast<int>(cut.holes.size())) << label;
  EXPECT_EQ(r.polygon.size(), n + 2 * h) << label << ": the cut polygon has n + 2h vertices";
  EXPECT_EQ(static_cast<int>(cut.cuts.size()), h) << label;
  EXPECT_EQ(r.holes_cut_bound, (n + 2 * h) / 3) << label;
  EXPECT_EQ(r.holes_static_bound, (n + h) / 3) << label;
  // Every input vertex appears in the cut ring; the ends of each cut once more.
  std::vector<int> seen(n, 0);
  for (int v : cut.origin) ++seen[v];
  int twice = 0;
  for (int s : seen) {
    EXPECT_GE(s, 1) << label;
    twice += s - 1;
  }
  EXPECT_EQ(twice, 2 * h) << label;
  // Pieces tile the floor: each triangle once, areas add up to the floor's exactly, and each piece
  // is a simple polygon (no point twice), counter-clockwise.
  std::vector<int> used(r.triangulation.triangles.size(), 0);
  Rational total = 0;
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    const Piece& piece = r.partition.pieces[k];
    for (int t : piece.triangles) ++used[t];
    const Rational a = twice_signed_area(r.polygon.vertices, piece.vertices);
    EXPECT_GT(a, 0) << label << ": piece " << k;
    total += a;
    std::vector<int> o;
    for (int v : piece.vertices) o.push_back(cut.origin[v]);
    std::sort(o.begin(), o.end());
    EXPECT_EQ(std::adjacent_find(o.begin(), o.end()), o.end()) << label << ": piece " << k << " repeats a point";
    // A piece on a loop round a hole has static guards only.
    if (r.loop_pieces[k]) {
      for (const Guard& g : r.plans[k].guards) EXPECT_EQ(g.kind, GuardKind::kStatic) << label << ": piece " << k;
    }
  }
  for (int u : used) EXPECT_EQ(u, 1) << label;
  EXPECT_EQ(total, twice_floor_area(cut)) << label;
  // Cells: simple, static on loops, proved, and the whole plan's hand-over premises hold.
  EXPECT_TRUE(r.proved()) << label << ": " << r.handover;
  EXPECT_EQ(r.handover, "") << label;
  for (const MergedCell& c : r.cells) {
    const bool loop = std::any_of(c.pieces.begin(), c.pieces.end(), [&](int p) { return r.loop_pieces[p] != 0; });
    if (loop) {
      for (const GuardCell& g : c.guards) EXPECT_EQ(g.kind, GuardKind::kStatic) << label;
    }
  }
  EXPECT_LE(r.guards_total, r.partition_guards_total) << label;
}

TEST(Holes, GeneratedPlansTileTheFloorAndAreProved) {
  // Static guards on loops round holes can cost guards; planning both ways to cut the holes open
  // keeps the merged count below floor((n + 2h)/3) on all of these.
  int below = 0, plans = 0, splits = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (int pillars : {1, 3, 7}) {
      const Polygon p = random_pillared_room(pillars, static_cast<int>(seed % 4), seed);
      const Report r = solve_polygon(p, {});
      expect_sound_holed_plan(r, p.source);
      EXPECT_LE(r.guards_total, r.holes_cut_bound) << p.source;
      splits += r.wrap_splits;
      below += r.guards_total < r.holes_cut_bound;
      ++plans;
    }
    for (int pillars : {0, 2}) {
      const Polygon p = random_corridor_loop(static_cast<int>(2 + seed % 3), pillars, seed);
      const Report r = solve_polygon(p, {});
      expect_sound_holed_plan(r, p.source);
      EXPECT_LE(r.partition_guards_total, r.holes_cut_bound) << p.source;
      EXPECT_GT(std::count(r.loop_pieces.begin(), r.loop_pieces.end(), 1), 0) << p.source << ": the corridor is a loop";
      below += r.guards_total < r.holes_cut_bound;
      ++plans;
    }
  }
  EXPECT_EQ(below, plans) << "merged plans below floor((n + 2h)/3): " << below << " of " << plans;
  std::printf("generated plans: %d of %d below floor((n + 2h)/3), %d pieces split going round a hole\n", below,
              plans, splits);
}

TEST(Holes, TheBetterOfBothCutsIsKept) {
  int better = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Polygon p = random_corridor_loop(static_cast<int>(2 + seed % 3), 0, seed);
    SolveOptions shortest, longest;
    shortest.hole_cuts = HoleCuts::kShortest;
    longest.hole_cuts = HoleCuts::kLongest;
    const Report a = solve_polygon(p, shortest), b = solve_polygon(p, longest), best = solve_polygon(p, {});
    EXPECT_EQ(a.cut->choice, HoleCuts::kShortest);
    EXPECT_EQ(b.cut->choice, HoleCuts::kLongest);
    EXPECT_EQ(best.guards_total, std::min(a.guards_total, b.guards_total)) << p.source;
    expect_sound_holed_plan(b, p.source + " (longest cuts)");
    better += b.guards_total < a.guards_total;
  }
  EXPECT_GE(better, 1) << "the longest cuts win somewhere";
}

TEST(Holes, PiecesGoingRoundAHoleAreSplitIntoSimpleOnes) {
  // A small room round one small pillar: the cut polygon has 9 or 10 vertices, so the partition
  // leaves one piece holding both sides of the cut (or touching a cut end from both sides).
  const std::vector<std::string> plans{
      "POLYGON((0 0, 10 0, 10 10, 0 10), (4 4, 6 4, 5 6))",
      "POLYGON((0 0, 12 0, 6 10), (5 3, 7 3, 6 5))",
      "POLYGON((0 0, 10 0, 10 10, 0 10), (4 4, 4 6, 6 6, 6 4))",
      "POLYGON((0 0, 20 0, 20 4, 12 4, 12 12, 8 12, 8 4, 0 4), (9 5, 11 5, 10 7))"};
  int splits = 0;
  for (const std::string& wkt : plans) {
    const Report r = solve_polygon(parsed(wkt, InputFormat::kWkt), {});
    expect_sound_holed_plan(r, wkt);
    splits += r.wrap_splits;
  }
  EXPECT_GE(splits, 2);
}

TEST(Holes, SharedPlansAreSolvedAndProved) {
  for (const char* f : {"with_holes/gB_simple-simple_25_100v-10h_1.pol", "with_holes/gD_ortho-ortho_20-100v-10h_1.pol",
                        "with_holes/spike100n1.pol", "with_holes/general_120_4.graphml.xz",
                        "with_holes/general_400_1.graphml.xz", "with_holes/general_1000_3.graphml.xz"}) {
    const Report r = solve_file(test::data_path(f), {});
    expect_sound_holed_plan(r, f);
    EXPECT_LT(r.guards_total, r.holes_cut_bound) << f;
    EXPECT_LT(r.partition_guards_total, r.holes_cut_bound) << f;
  }
}

TEST(Holes, RingsThatMeetAreRefusedNamingThem) {
  const auto message = [](const std::string& wkt) {
    try {
      solve_polygon(parsed(wkt, InputFormat::kWkt), {});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("POLYGON((0 0, 10 0, 10 10, 0 10), (2 2, 5 2, 5 5, 2 5), (5 5, 8 5, 8 8, 5 8))")
                .find("hole 2 touches hole 1 at (5, 5)"),
            std::string::npos);
  EXPECT_NE(message("POLYGON((0 0, 10 0, 10 10, 0 10), (20 20, 22 20, 22 22))").find("lies outside the outer ring"),
            std::string::npos);
  SolveOptions orthogonal;
  orthogonal.rule = PartitionRule::kOrthogonal;
  try {
    solve_polygon(parsed("POLYGON((0 0, 10 0, 10 10, 0 10), (2 2, 4 2, 4 4, 2 4))", InputFormat::kWkt), orthogonal);
    ADD_FAILURE() << "the orthogonal rule took a hole";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("orthogonal rule does not handle holes"), std::string::npos) << e.what();
  }
}

TEST(Holes, SegmentsAvoidTheHoleInterior) {
  const std::vector<Point> square = test::polygon_from({{"2", "2"}, {"2", "4"}, {"4", "4"}, {"4", "2"}}).vertices;
  const auto P = [](int x, int y) { return Point{Rational(x), Rational(y)}; };
  EXPECT_TRUE(segment_avoids_interior(square, P(0, 2), P(6, 2)));   // along an edge
  EXPECT_TRUE(segment_avoids_interior(square, P(0, 0), P(2, 2)));   // to a corner
  EXPECT_TRUE(segment_avoids_interior(square, P(0, 4), P(4, 0)));   // touches the corner (2, 2)
  EXPECT_TRUE(segment_avoids_interior(square, P(0, 8), P(8, 0)));   // touches the corner (4, 4)
  EXPECT_FALSE(segment_avoids_interior(square, P(1, 1), P(5, 5)));  // through two corners
  EXPECT_FALSE(segment_avoids_interior(square, P(0, 6), P(6, 0)));  // through (2, 4), (3, 3), (4, 2)
  EXPECT_FALSE(segment_avoids_interior(square, P(3, 0), P(3, 3)));  // ends inside
  EXPECT_TRUE(segment_avoids_interior(square, P(3, 0), P(3, 2)));   // ends on the edge
  EXPECT_FALSE(segment_avoids_interior(square, P(0, 3), P(6, 3)));  // crosses
  EXPECT_TRUE(segment_avoids_interior(square, P(5, 5), P(5, 5)));   // a point outside
  EXPECT_FALSE(segment_avoids_interior(square, P(3, 3), P(3, 3)));  // a point inside
  // Against the plain reference on random segments: a segment avoids the open interior exactly
  // when no point of it at 1/64 steps lies strictly inside (the square's corners are on the
  // grid, so on this grid the sampled answer is exact).
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> c(0, 6);
  for (int trial = 0; trial < 400; ++trial) {
    const Point a = P(c(rng), c(rng)), b = P(c(rng), c(rng));
    bool inside = false;
    for (int k = 0; k <= 64 && !inside; ++k) {
      const Rational t(k, 64);
      inside = test::reference_locate(square, Point{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}) > 0;
    }
    EXPECT_EQ(segment_avoids_interior(square, a, b), !inside) << trial;
  }
}

TEST(Holes, IntrudersCircleTheCoreAndCrossEveryCutInSight) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Polygon p = random_corridor_loop(3, seed == 2 ? 2 : 0, seed);
    const Report r = solve_polygon(p, {});
    ASSERT_TRUE(r.proved()) << p.source;
    const PolygonStrategy s = report_strategy(r);
    // Twice round the core along the corridor's middle: corners half a corridor off the core.
    const auto& core = r.cut->holes[0];
    const BoxD box = bounding_box(core);
    const BoxD outer = bounding_box(r.cut->outer);
    const double gap = (box.x0 - std::max(0.0, outer.x0)) / 2;  // the corridor's half width on the left
    SimulationOptions o;
    o.model = IntruderModel::kPath;
    o.steps = 200000;
    const std::vector<PointD> loop{{box.x0 - gap, box.y0 - gap}, {box.x1 + gap, box.y0 - gap},
                                   {box.x1 + gap, box.y1 + gap}, {box.x0 - gap, box.y1 + gap}};
    for (int round = 0; round < 2; ++round) o.path.insert(o.path.end(), loop.begin(), loop.end());
    o.path.push_back(loop[0]);
    // The path crosses the core's cut (every loop round the core must).
    int crossings = 0;
    for (const Diagonal& d : r.cut->cuts) {
      const auto at = [&](int v) {
        int ring = 0, i = v;
        while (ring == 0 ? i >= static_cast<int>(r.cut->outer.size()) : i >= static_cast<int>(r.cut->holes[ring - 1].size())) {
          i -= ring == 0 ? static_cast<int>(r.cut->outer.size()) : static_cast<int>(r.cut->holes[ring - 1].size());
          ++ring;
        }
        return ring == 0 ? r.cut->outer[i] : r.cut->holes[ring - 1][i];
      };
      for (std::size_t k = 0; k + 1 < o.path.size(); ++k) {
        const Point a{Rational(o.path[k].x), Rational(o.path[k].y)}, b{Rational(o.path[k + 1].x), Rational(o.path[k + 1].y)};
        crossings += segments_intersect(a, b, at(d.a), at(d.b));
      }
    }
    EXPECT_GE(crossings, 2) << p.source << ": round the core twice crosses a cut twice";
    const SimulationResult run = simulate(s, 1.0, o);
    EXPECT_FALSE(run.first_loss) << p.source;
    EXPECT_FALSE(run.first_own_loss) << p.source;
    EXPECT_GT(run.steps, 100) << p.source;
    // Random walkers and shadow-seekers among the pillars, at factor 1.
    for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kShadowSeeker, IntruderModel::kWallHugger}) {
      SimulationOptions w;
      w.model = m;
      w.steps = 3000;
      w.seed = static_cast<unsigned>(seed);
      const SimulationResult walk = simulate(s, 1.0, w);
      EXPECT_FALSE(walk.first_loss) << p.source;
    }
  }
}

/// The parts of a report that do not depend on the run: no timings, no path.
nlohmann::json stable(const Report& r) {
  nlohmann::json j = nlohmann::json::parse(report_to_json(r).dump());
  j.erase("timings_ms");
  j["input"].erase("path");
  return j;
}

/// Where two reports differ: "" when equal, except that floating-point values may differ by 1e-12
/// relative (speeds are rounded up from the exact spoke lengths since 0.11, issue 22; a
/// merged cell's zones may be shrunk by as much to meet the cap).
std::string difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& at = "") {
  if (a.is_number_float() || b.is_number_float()) {
    if (!a.is_number() || !b.is_number()) return at + ": " + a.dump() + " vs " + b.dump();
    const double x = a.get<double>(), y = b.get<double>();
    return std::fabs(x - y) <= 1e-12 * std::max(std::fabs(x), std::fabs(y)) ? "" : at + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type()) return at + ": " + a.dump() + " vs " + b.dump();
  if (a.is_object()) {
    if (a.size() != b.size()) return at + ": members differ";
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) return at + "/" + it.key() + ": missing";
      if (std::string d = difference(it.value(), b[it.key()], at + "/" + it.key()); !d.empty()) return d;
    }
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return at + ": lengths differ";
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::string d = difference(a[i], b[i], at + "[" + std::to_string(i) + "]"); !d.empty()) return d;
    return "";
  }
  return a == b ? "" : at + ": " + a.dump() + " vs " + b.dump();
}

TEST(Holes, SimplePlansGiveTheSameReportsAsBeforeHoles) {
  // Reports written by guardspeed 0.3.0 before holes were read (tests/data/reports); a simple
  // plan's report now only gains the empty hole fields.
  const std::vector<std::pair<std::string, std::string>> plans{
      {std::string(GUARDSPEED_EXAMPLES_DIR) + "/office.wkt", "office"},
      {test::data_path("agplib/randsimple-100-1.pol"), "randsimple-100-1"},
      {test::data_path("agplib/min-50-1.pol"), "min-50-1"}};
  for (const auto& [path, name] : plans) {
    std::ifstream in(std::string(GUARDSPEED_TEST_DATA_DIR) + "/reports/" + name + ".json");
    ASSERT_TRUE(in) << name;
    const nlohmann::json before = nlohmann::json::parse(in);
    nlohmann::json now = stable(solve_file(path, {}));
    EXPECT_EQ(now["holes"], nlohmann::json::array()) << name;
    EXPECT_EQ(now["hole_cuts"], nlohmann::json::array()) << name;
    EXPECT_EQ(now["input"]["holes"], 0) << name;
    EXPECT_EQ(now["bounds"]["holes_cut"], now["bounds"]["chvatal"]) << name;
    EXPECT_EQ(now["bounds"]["holes_static"], now["bounds"]["chvatal"]) << name;
    EXPECT_EQ(now["plan_kind"], "cells") << name;  // since the static cover: the delivered plan's kind
    EXPECT_EQ(now["cell_guards_total"], now["guards_total"]) << name;
    now.erase("plan_kind");
    now.erase("cell_guards_total");
    now.erase("holes");
    now.erase("hole_cuts");
    now["input"].erase("holes");
    now["bounds"].erase("holes_cut");
    now["bounds"].erase("holes_static");
    EXPECT_EQ(difference(now, before), "") << name;
  }
}

TEST(Holes, ReportIndexesTheInputRings) {
  const Report r = solve_file(test::data_path("with_holes/gB_simple-simple_25_100v-10h_1.pol"), {});
  const nlohmann::json j = nlohmann::json::parse(report_to_json(r).dump());
  EXPECT_EQ(j["input"]["holes"], 10);
  EXPECT_EQ(j["input"]["n"], 100);
  ASSERT_EQ(j["holes"].size(), 10u);
  EXPECT_EQ(j["hole_cuts"].size(), 10u);
  EXPECT_EQ(j["bounds"]["holes_cut"], 40);
  EXPECT_EQ(j["bounds"]["holes_static"], 36);
  // The input numbering: the outer ring's vertices, then each hole's.
  std::vector<PointD> all;
  for (const auto& p : j["polygon"]) all.push_back({p[0], p[1]});
  for (const auto& h : j["holes"])
    for (const auto& p : h) all.push_back({p[0], p[1]});
  ASSERT_EQ(all.size(), 100u);
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    const auto& v = j["pieces"][k]["vertices"];
    ASSERT_EQ(v.size(), r.partition.pieces[k].vertices.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      const PointD expect = to_double(r.polygon.vertices[r.partition.pieces[k].vertices[i]]);
      const PointD got = all.at(v[i].get<std::size_t>());
      EXPECT_NEAR(got.x, expect.x, 1e-12 * (1 + std::fabs(expect.x)));
      EXPECT_NEAR(got.y, expect.y, 1e-12 * (1 + std::fabs(expect.y)));
    }
  }
}

}  // namespace
}  // namespace guardspeed
