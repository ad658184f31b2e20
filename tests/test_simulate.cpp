#include <algorithm>
// Simulated intruders against the whole-polygon strategy (model §6).
#include <gtest/gtest.h>

#include <iostream>

#include <regex>
#include <set>
#include <sstream>

#include "error.h"
#include "geodesic.h"
#include "geometry/exact_geometry.h"
#include "pipeline.h"
#include "report/write_animation.h"
#include "strategy/prove_strategy.h"
#include "strategy/simulate.h"
#include "strategy/strategy.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using test::polygon_from;

PolygonStrategy strategy_of(const Report& r) { return report_strategy(r); }

SimulationOptions seeded(IntruderModel model, int steps, unsigned seed) {
  SimulationOptions o;
  o.model = model;
  o.steps = steps;
  o.seed = seed;
  return o;
}

/// The largest speed factor k/20 (k = 20 down to 1) at which the guard of the intruder's cell ever
/// loses sight of it; 0 if never.
double break_factor(const PolygonStrategy& s, double ve, SimulationOptions o) {
  for (int k = 20; k >= 1; --k) {
    o.speed_factor = k / 20.0;
    if (simulate(s, ve, o).first_own_loss) return o.speed_factor;
  }
  return 0;
}

TEST(Simulate, HexagonHoldsAtFactorOneAndTheShadowSeekerBreaksItBelow) {
  // H1: two disjoint star regions, V_g* = 2/5 V_e, and a verified plan.
  const Report r = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}}), {});
  ASSERT_EQ(r.verification[0].status, VerifyStatus::kProved);
  const PolygonStrategy s = strategy_of(r);
  for (unsigned seed : {1u, 2u, 3u}) {
    const SimulationResult run = simulate(s, 1.0, seeded(IntruderModel::kShadowSeeker, 1500, seed));
    EXPECT_FALSE(run.first_loss) << "seed " << seed;
    EXPECT_FALSE(run.first_own_loss) << "seed " << seed;
    EXPECT_EQ(run.steps_own_guard, run.steps);
  }
  // Slower guards lose the seeker. On this hexagon it first happens at factor 0.70 (seed 1;
  // 0.85 with seeds 2 and 3).
  const double f = break_factor(s, 1.0, seeded(IntruderModel::kShadowSeeker, 1500, 1));
  EXPECT_GT(f, 0.0);
  EXPECT_LE(f, 0.9);
  // And at a tenth of V_g* the guard cannot keep up at all for long.
  SimulationOptions slow = seeded(IntruderModel::kShadowSeeker, 1500, 1);
  slow.speed_factor = 0.1;
  const SimulationResult lagging = simulate(s, 1.0, slow);
  EXPECT_TRUE(lagging.first_own_loss);
  EXPECT_LT(lagging.share_in_sight(), 1.0);  // one guard: nobody else sees it either
}

TEST(Simulate, IntruderCrossingFromPieceToPieceIsSeenAtEveryStep) {
  // A path through many pieces: along the dual tree, through the midpoints of shared diagonals,
  // on shortest paths inside each piece.
  const Report r = solve_file(test::data_path("agplib/randsimple-500-1.pol"), {});
  const PolygonStrategy s = strategy_of(r);
  // The cell farthest (in hops) from cell 0, and the hops to it.
  std::vector<int> parent(s.size(), -2), order{0};
  parent[0] = -1;
  for (std::size_t q = 0; q < order.size(); ++q)
    for (const auto& nb : s.neighbours(order[q]))
      if (parent[nb.cell] == -2) {
        parent[nb.cell] = order[q];
        order.push_back(nb.cell);
      }
  std::vector<int> hops;
  for (int c = order.back(); c >= 0; c = parent[c]) hops.insert(hops.begin(), c);
  std::vector<PointD> path;
  // The start: the centre of a triangle of cell 0 (its ring's first corners may turn the wrong way).
  const std::array<Point, 3> first = triangulate_ring(s.cell(0).cell().ring).front();
  Point here{(first[0].x + first[1].x + first[2].x) / 3, (first[0].y + first[1].y + first[2].y) / 3};
  path.push_back(to_double(here));
  std::set<int> visited{0};
  for (std::size_t h = 0; h + 1 < hops.size(); ++h) {
    int a = -1, b = -1;
    for (const auto& nb : s.neighbours(hops[h]))
      if (nb.cell == hops[h + 1]) {
        a = nb.a;
        b = nb.b;
      }
    ASSERT_GE(a, 0);
    const Point mid{(r.polygon.vertices[a].x + r.polygon.vertices[b].x) / 2,
                    (r.polygon.vertices[a].y + r.polygon.vertices[b].y) / 2};
    const roadmap::PieceGeodesics geo(s.cell(hops[h]).cell().ring);
    const Path leg = geo.shortest_path(here, mid);
    for (std::size_t i = 1; i < leg.points.size(); ++i) path.push_back(to_double(leg.points[i]));
    here = mid;
    visited.insert(hops[h + 1]);
  }
  ASSERT_GE(visited.size(), 10u);
  SimulationOptions o;
  o.model = IntruderModel::kPath;
  o.path = path;
  o.steps = 1000000;
  const SimulationResult run = simulate(s, 1.0, o);
  EXPECT_FALSE(run.first_loss);
  EXPECT_FALSE(run.first_own_loss);
  EXPECT_GT(run.steps, 100);
  EXPECT_EQ(run.steps_own_guard, run.steps);
}

TEST(Simulate, RunsRepeatForAGivenSeed) {
  const Report r = solve_file(test::data_path("agplib/randsimple-200-1.pol"), {});
  const PolygonStrategy s = strategy_of(r);
  for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kShadowSeeker}) {
    const SimulationResult a = simulate(s, 2.0, seeded(m, 300, 7)), b = simulate(s, 2.0, seeded(m, 300, 7));
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
      EXPECT_EQ(a.frames[i].intruder.x, b.frames[i].intruder.x);
      EXPECT_EQ(a.frames[i].intruder.y, b.frames[i].intruder.y);
    }
  }
}

/// Every shared simple polygon, every intruder model, guards at exactly V_g*: never lost.
/// The shadow-seeker is started in every piece with a mobile guard.
TEST(Simulate, NoSharedPolygonLosesSightAtFactorOne) {
  int runs = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Report r = solve_file(test::data_path(file), {});
    const PolygonStrategy s = strategy_of(r);
    for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kWallHugger}) {
      const SimulationResult run = simulate(s, 1.0, seeded(m, 400, 1));
      ++runs;
      EXPECT_FALSE(run.first_own_loss) << file << " " << intruder_model_name(m) << " at t = "
                                       << (run.first_own_loss ? run.first_own_loss->time : 0);
    }
    for (int i = 0; i < s.size(); ++i) {
      if (s.cell(i).cell().kind != GuardKind::kMobile) continue;
      SimulationOptions o = seeded(IntruderModel::kShadowSeeker, 300, 1);
      o.start_cell = i;
      o.step_length = 0;  // 1/1000 of the polygon's diagonal
      const SimulationResult run = simulate(s, 1.0, o);
      ++runs;
      EXPECT_FALSE(run.first_own_loss) << file << " shadow-seeker from piece " << s.cell(i).cell().piece;
    }
  }
  EXPECT_GT(runs, 200);
}

// Static covers and mixed plans (issue 21): the intruder models never lose sight at factor 1,
// across the mobile cells (their own guards) and the rest (some static guard of the cover), on
// every shared polygon of at most 250 vertices with the plan fewest.
TEST(Simulate, StaticCoversAndMixedPlansNeverLoseSightAtFactorOne) {
  int mixed = 0, covers = 0, runs = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Polygon p = test::load(test::data_path(file));
    if (p.size() > 250) continue;
    SolveOptions o;
    o.plan = PlanChoice::kFewest;
    const Report r = solve_polygon(p, o);
    if (!r.cover_delivered) continue;
    ASSERT_TRUE(r.proved()) << file;
    const PolygonStrategy s = strategy_of(r);
    ASSERT_TRUE(s.has_cover()) << file;
    int mobile = 0;
    for (int i = 0; i < s.size(); ++i) mobile += !s.held(i);
    EXPECT_EQ(mobile, static_cast<int>(r.cover_mobile_cells.size())) << file;
    (mobile ? mixed : covers) += 1;
    for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kWallHugger, IntruderModel::kShadowSeeker}) {
      const SimulationResult run = simulate(s, 1.0, seeded(m, 300, 2));
      ++runs;
      EXPECT_FALSE(run.first_loss) << file << " " << intruder_model_name(m);
      EXPECT_FALSE(run.first_own_loss) << file << " " << intruder_model_name(m);
    }
    for (int i = 0; i < s.size(); ++i) {  // from inside each mobile cell, heading for its shadows
      if (s.held(i)) continue;
      SimulationOptions so = seeded(IntruderModel::kShadowSeeker, 300, 1);
      so.start_cell = i;
      const SimulationResult run = simulate(s, 1.0, so);
      ++runs;
      EXPECT_FALSE(run.first_own_loss) << file << " shadow-seeker from mobile cell " << i;
    }
  }
  EXPECT_GE(mixed, 2);
  EXPECT_GE(covers, 5);
  std::cout << "static covers " << covers << ", mixed plans " << mixed << ", " << runs << " runs\n";
}

// A mixed plan whose mobile cells are not all the merged plan's (the cells formed round them,
// reform_cells): the intruder models never lose sight at factor 1 either.
TEST(Simulate, MixedPlanWithMobileCellsBeyondTheMergedPlanNeverLosesSight) {
  const Polygon p = test::load(test::data_path("agplib/random-1000-1.pol"));
  SolveOptions fewest, cells;
  fewest.plan = PlanChoice::kFewest;
  fewest.cover.patrol_passes = 0;  // mobile cells and static guards only (patrols: their own test)
  cells.plan = PlanChoice::kCells;
  const Report r = solve_polygon(p, fewest), c = solve_polygon(p, cells);
  ASSERT_TRUE(r.cover_delivered && r.proved());
  std::vector<std::vector<int>> merged;
  for (const MergedCell& m : c.cells) merged.push_back(m.pieces);
  std::sort(merged.begin(), merged.end());
  int beyond = 0;
  for (int id : r.cover_mobile_cells) beyond += !std::binary_search(merged.begin(), merged.end(), r.cells.at(id).pieces);
  ASSERT_GT(beyond, 0);
  const PolygonStrategy s = strategy_of(r);
  for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kWallHugger, IntruderModel::kShadowSeeker}) {
    const SimulationResult run = simulate(s, 1.0, seeded(m, 300, 2));
    EXPECT_FALSE(run.first_loss) << intruder_model_name(m);
    EXPECT_FALSE(run.first_own_loss) << intruder_model_name(m);
  }
  int from = 0;
  for (int i = 0; i < s.size(); ++i) {
    if (s.held(i)) continue;
    SimulationOptions so = seeded(IntruderModel::kShadowSeeker, 200, 1);
    so.start_cell = i;
    EXPECT_FALSE(simulate(s, 1.0, so).first_own_loss) << "shadow-seeker from mobile cell " << i;
    ++from;
  }
  EXPECT_EQ(from, static_cast<int>(r.cover_mobile_cells.size()));
}

// A mixed plan with patrols (guards at the intruder's projection on a segment): never out of sight
// at factor 1; without its patrols the same plan loses the intruder (the simulation uses them).
Report fewest_plan(const char* file) {
  SolveOptions fewest;
  fewest.plan = PlanChoice::kFewest;
  return solve_polygon(test::load(test::data_path(file)), fewest);
}

TEST(Simulate, MixedPlanWithPatrolsNeverLosesSight) {
  const Report r = fewest_plan("agplib/random-500-1.pol");
  ASSERT_TRUE(r.cover_delivered && r.proved() && r.cover_patrols() > 0);
  const PolygonStrategy s = strategy_of(r);
  ASSERT_EQ(static_cast<int>(s.patrols().size()), r.cover_patrols());
  for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kWallHugger, IntruderModel::kShadowSeeker})
    for (unsigned seed : {1u, 2u, 3u}) {
      const SimulationResult run = simulate(s, 1.0, seeded(m, 400, seed));
      EXPECT_FALSE(run.first_loss) << intruder_model_name(m) << " seed " << seed;
      EXPECT_FALSE(run.first_own_loss) << intruder_model_name(m) << " seed " << seed;
    }
  PolygonStrategy without = s;
  without.set_patrols({});
  int lost = 0;
  for (IntruderModel m : {IntruderModel::kRandomWalk, IntruderModel::kWallHugger, IntruderModel::kShadowSeeker})
    for (unsigned seed : {1u, 2u, 3u}) lost += simulate(without, 1.0, seeded(m, 400, seed)).first_loss.has_value();
  EXPECT_GT(lost, 0) << "the plan's static guards alone never lost the intruder: the test shows nothing";
}

// The wall-hugger starts on a wall, away from where the other intruders start: the patrols must
// start at its projection there (random-2500-1's first step was out of sight when they did not).
TEST(Simulate, PatrolsStartWhereTheWallHuggerStarts) {
  const Report r = fewest_plan("agplib/random-2500-1.pol");
  ASSERT_TRUE(r.cover_delivered && r.proved() && r.cover_patrols() > 0);
  const PolygonStrategy s = strategy_of(r);
  for (unsigned seed : {1u, 2u}) {
    const SimulationResult run = simulate(s, 1.0, seeded(IntruderModel::kWallHugger, 300, seed));
    EXPECT_FALSE(run.first_loss) << "seed " << seed;
    EXPECT_FALSE(run.first_own_loss) << "seed " << seed;
  }
}

TEST(Simulate, AnimationHasOneMovingMarkPerGuardAndTheIntruder) {
  const Report r = solve_file(GUARDSPEED_EXAMPLES_DIR "/office.wkt", {});
  const PolygonStrategy s = strategy_of(r);
  SimulationOptions o = seeded(IntruderModel::kShadowSeeker, 600, 1);
  o.speed_factor = 0.5;  // slow guards: the colour changes
  o.frames = 120;
  const SimulationResult run = simulate(s, 1.0, o);
  ASSERT_GE(run.frames.size(), 100u);
  std::ostringstream svg;
  write_animation(s, run, svg);
  const std::string text = svg.str();
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  int mobile = 0;
  for (int i = 0; i < s.size(); ++i) mobile += s.cell(i).cell().kind == GuardKind::kMobile;
  const std::regex circle("<circle r="), moving("attributeName=\"cx\" values=\"([^\"]*)\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(text.begin(), text.end(), circle), std::sregex_iterator()),
            s.size() + 1);  // every guard and the intruder
  int animated = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), moving); it != std::sregex_iterator(); ++it) {
    const std::string values = (*it)[1];
    EXPECT_EQ(static_cast<std::size_t>(std::count(values.begin(), values.end(), ';')) + 1, run.frames.size());
    ++animated;
  }
  EXPECT_EQ(animated, mobile + 1);  // mobile guards and the intruder move
}

TEST(Simulate, BadPathsAndOptionsAreRejected) {
  const Report r = solve_polygon(
      polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}}), {});
  const PolygonStrategy s = strategy_of(r);
  SimulationOptions o;
  o.model = IntruderModel::kPath;
  o.path = {{1, 0.5}, {20, 0.5}};
  EXPECT_THROW(simulate(s, 1.0, o), Error);  // leaves the polygon
  o.path = {{1, 0.5}, {5, 3}};               // through the notch's wall
  EXPECT_THROW(simulate(s, 1.0, o), Error);
  SimulationOptions f;
  f.speed_factor = 0;
  EXPECT_THROW(simulate(s, 1.0, f), Error);
  EXPECT_THROW(parse_intruder_model("teleporter"), Error);
}

}  // namespace
}  // namespace guardspeed
