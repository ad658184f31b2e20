// Merging pieces into guard cells (merge_cells): cells tile P along diagonals, every cell's guard
// is proved within the cap, never more guards than the partition, and the optimiser equals the
// exhaustive optimum on small plans.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>
#include <optional>

#include "geometry/exact_geometry.h"
#include "geometry/generate_polygon.h"
#include "merge/guard_front.h"
#include "merge/merge_cells.h"
#include "partition/quadrilateralize.h"
#include "pipeline.h"
#include "strategy/prove_strategy.h"
#include "strategy/strategy.h"
#include "strategy/verify_strategy.h"
#include "test_support.h"

namespace guardspeed {
namespace {

/// The invariants of a merged report, with gtest assertions.
void expect_valid_cells(const Report& r, const std::string& where) {
  ASSERT_FALSE(r.cells.empty()) << where;
  std::set<int> seen;
  Rational area = 0;
  int guards = 0;
  double speed = 0;
  for (const MergedCell& c : r.cells) {
    for (int p : c.pieces) EXPECT_TRUE(seen.insert(p).second) << where << ": piece " << p << " in two cells";
    EXPECT_TRUE(std::is_sorted(c.pieces.begin(), c.pieces.end())) << where;
    // A union of pieces along their diagonals: one boundary cycle, the union's.
    EXPECT_EQ(c.vertices, union_cycle(r.partition, c.pieces)) << where;
    ASSERT_FALSE(c.vertices.empty()) << where;
    Rational pieces_area = 0;
    for (int p : c.pieces) pieces_area += twice_signed_area(r.polygon.vertices, r.partition.pieces[p].vertices);
    EXPECT_EQ(twice_signed_area(r.polygon.vertices, c.vertices), pieces_area) << where;
    area += pieces_area;
    ASSERT_FALSE(c.guards.empty()) << where;
    if (c.merged()) {
      EXPECT_EQ(c.guards.size(), 1u) << where << ": a merged cell has one guard";
    }
    // Each guard proved afresh: static by the kernel test, mobile by the prover; and the sampled
    // oracle finds nothing.
    for (const GuardCell& g : c.guards) {
      const CellStrategy s(g);
      EXPECT_EQ(prove_cell(s, {}).verdict, ProofVerdict::kProved) << where;
      if (c.merged() && g.kind == GuardKind::kMobile) {
        const CellCheck sampled = sample_cell(s, {});
        EXPECT_EQ(sampled.violations, 0) << where;
        EXPECT_TRUE(sampled.lipschitz_ok()) << where;
      }
      speed = std::max(speed, g.speed_ratio);
    }
    EXPECT_LE(c.speed_ratio, r.speed_cap * (1 + 1e-12)) << where;
    guards += static_cast<int>(c.guards.size());
  }
  EXPECT_EQ(static_cast<int>(seen.size()), static_cast<int>(r.partition.pieces.size())) << where;
  EXPECT_EQ(area, twice_signed_area(r.polygon.vertices)) << where;  // the cells tile P
  EXPECT_EQ(guards, r.guards_total) << where;
  EXPECT_DOUBLE_EQ(speed, r.speed_ratio) << where;
  EXPECT_LE(r.guards_total, r.partition_guards_total) << where;
  EXPECT_LE(r.speed_ratio, r.speed_cap * (1 + 1e-12)) << where;
  EXPECT_EQ(r.handover, "") << where;
  EXPECT_TRUE(r.proved()) << where;
}

TEST(Merge, UnionCycleOfAdjacentPiecesIsTheirCommonBoundary) {
  const Report r = solve_file(test::data_path("agplib/randsimple-200-1.pol"), test::paper_plan());
  // Two pieces that share a cut diagonal: the union has m1 + m2 - 2 vertices.
  const Diagonal d = r.partition.cuts.at(0);
  std::vector<int> two;
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    const std::vector<int>& v = r.partition.pieces[k].vertices;
    if (std::find(v.begin(), v.end(), d.a) != v.end() && std::find(v.begin(), v.end(), d.b) != v.end())
      two.push_back(static_cast<int>(k));
  }
  ASSERT_EQ(two.size(), 2u);
  const std::vector<int> u = union_cycle(r.partition, two);
  EXPECT_EQ(u.size(), r.partition.pieces[two[0]].vertices.size() + r.partition.pieces[two[1]].vertices.size() - 2);
  EXPECT_EQ(std::find(u.begin(), u.end(), d.a) != u.end(), true);
  // Two pieces that do not touch along a diagonal are no cell.
  for (std::size_t k = 0; k < r.partition.pieces.size(); ++k) {
    const std::vector<int> pair{two[0], static_cast<int>(k)};
    if (static_cast<int>(k) == two[0] || static_cast<int>(k) == two[1]) continue;
    std::vector<int> sorted = pair;
    std::sort(sorted.begin(), sorted.end());
    const std::vector<int> cycle = union_cycle(r.partition, sorted);
    if (cycle.empty()) return;  // found one
  }
  FAIL() << "every piece touches piece " << two[0];
}

TEST(Merge, FastKernelPointSeesTheWholeUnion) {
  const Report r = solve_file(test::data_path("agplib/randsimple-500-1.pol"), {});
  int static_cells = 0;
  for (const MergedCell& c : r.cells)
    if (c.merged() && c.guards[0].kind == GuardKind::kStatic) {
      ++static_cells;
      for (const Point& v : cycle_points(r.polygon.vertices, c.vertices))
        EXPECT_TRUE(test::reference_segment_inside(cycle_points(r.polygon.vertices, c.vertices), c.guards[0].position, v));
    }
  EXPECT_GT(static_cells, 10);
}

TEST(Merge, OfficeNeedsAtMostElevenProvedGuardsAtTheSameSpeed) {
  const Report none = solve_file(std::string(GUARDSPEED_EXAMPLES_DIR) + "/office.wkt", [] {
    SolveOptions o;
    o.merge = MergeMethod::kNone;
    return o;
  }());
  const Report r = solve_file(std::string(GUARDSPEED_EXAMPLES_DIR) + "/office.wkt", {});
  expect_valid_cells(r, "office");
  EXPECT_LE(r.guards_total, 11);
  EXPECT_EQ(r.partition_guards_total, none.guards_total);
  EXPECT_LE(r.speed_ratio, none.speed_ratio * (1 + 1e-12));
}

TEST(Merge, EverySharedPolygonMergesIntoProvedCellsWithinTheCap) {
  long partition = 0, merged = 0;
  for (const std::string& file : test::shared_simple_polygons()) {
    const Report r = solve_file(test::data_path(file), {});
    expect_valid_cells(r, file);
    EXPECT_LE(r.speed_ratio, r.partition_speed_ratio * (1 + 1e-12)) << file;  // the default cap
    partition += r.partition_guards_total;
    merged += r.guards_total;
  }
  EXPECT_LT(merged, partition * 7 / 10);
}

TEST(Merge, SpeedCapIsNeverExceededAndZeroMeansStaticGuards) {
  const std::string file = test::data_path("agplib/randsimple-200-1.pol");
  for (const double cap : {0.0, 0.3, 0.6, 5.0}) {
    SolveOptions o;
    o.max_speed_ratio = cap;
    o.plan = PlanChoice::kCells;  // the cell plan (at cap 0 solve would deliver the static cover)
    const Report r = solve_file(file, o);
    const std::string where = "cap " + std::to_string(cap);
    expect_valid_cells(r, where);
    EXPECT_LE(r.speed_ratio, cap) << where;
    if (cap == 0) {
      for (const GuardCell& g : guard_cells(r)) EXPECT_EQ(g.kind, GuardKind::kStatic) << where;
    }
  }
}

TEST(Merge, PlanIsTheSameOnOneThreadAsOnSeveral) {
  // The optimiser forms candidate cells on several workers; the plan must not depend on it.
  for (const char* file : {"agplib/randsimple-500-1.pol", "agplib/random-1000-1.pol"}) {
    SolveOptions one, many;
    one.threads = 1;
    many.threads = 4;
    const Report a = solve_file(test::data_path(file), one);
    const Report b = solve_file(test::data_path(file), many);
    ASSERT_EQ(a.cells.size(), b.cells.size()) << file;
    int mobile = 0;
    for (std::size_t i = 0; i < a.cells.size(); ++i) {
      EXPECT_EQ(a.cells[i].pieces, b.cells[i].pieces) << file << " cell " << i;
      EXPECT_EQ(a.cells[i].guards.size(), b.cells[i].guards.size()) << file << " cell " << i;
      EXPECT_EQ(a.cells[i].speed_ratio, b.cells[i].speed_ratio) << file << " cell " << i;
      for (const GuardCell& g : a.cells[i].guards) mobile += g.kind == GuardKind::kMobile && a.cells[i].pieces.size() > 1;
    }
    EXPECT_EQ(a.guards_total, b.guards_total) << file;
    EXPECT_EQ(a.speed_ratio, b.speed_ratio) << file;
    EXPECT_GT(mobile, 0) << file << ": merged mobile cells exercise the parallel proofs";
  }
}

TEST(Merge, BestRuleIsTheFewestGuardsOverEveryRulesMergedPlan) {
  // --partition-rule best: each rule's partition merged, exactly as that rule alone plans it; the
  // proved plan with the fewest guards, then the lowest speed, then the earlier rule, is kept.
  int fewer = 0, slower = 0;
  for (const std::string& path :
       {std::string(GUARDSPEED_EXAMPLES_DIR) + "/office.wkt", test::data_path("agplib/randsimple-200-1.pol"),
        test::data_path("agplib/min-50-1.pol"), test::data_path("agplib/randsimple-100-1.pol"),
        test::data_path("agplib/random-500-1.pol")}) {
    SolveOptions best;
    best.best_rule = true;
    const Report b = solve_file(path, best);
    expect_valid_cells(b, path);
    std::vector<PartitionRule> rules{PartitionRule::kHybrid, PartitionRule::kFewestArcs, PartitionRule::kLeafRooted};
    if (orthogonal_rule_applies(b.polygon.vertices)) rules.push_back(PartitionRule::kOrthogonal);
    ASSERT_EQ(b.rule_trials.size(), rules.size()) << path;
    std::optional<std::tuple<int, double, std::size_t>> winner;
    for (std::size_t i = 0; i < rules.size(); ++i) {
      SolveOptions one;
      one.rule = rules[i];
      const Report r = solve_file(path, one);
      EXPECT_EQ(b.rule_trials[i].rule, rules[i]) << path;
      EXPECT_EQ(b.rule_trials[i].guards_total, r.guards_total) << path;
      EXPECT_EQ(b.rule_trials[i].speed_ratio, r.speed_ratio) << path;
      EXPECT_TRUE(b.rule_trials[i].proved) << path;
      const std::tuple<int, double, std::size_t> key{r.guards_total, r.speed_ratio, i};
      if (!winner || key < *winner) winner = key;
      if (r.rule == PartitionRule::kHybrid) {
        fewer += b.guards_total < r.guards_total;
        slower += b.guards_total == r.guards_total && b.speed_ratio < r.speed_ratio;
      }
    }
    EXPECT_EQ(b.rule, rules[std::get<2>(*winner)]) << path;
    EXPECT_EQ(b.guards_total, std::get<0>(*winner)) << path;
    EXPECT_EQ(b.speed_ratio, std::get<1>(*winner)) << path;
  }
  EXPECT_GT(fewer, 0) << "the best rule saves guards somewhere (min-50-1: the orthogonal rule)";
  EXPECT_GT(slower, 0) << "and lowers the speed somewhere (office: static guards only)";
}

TEST(Merge, OptimalEqualsExhaustiveOnSmallPlansAndBeatsGreedy) {
  int compared = 0, greedy_worse = 0;
  std::vector<Report> reports;
  for (const std::string& file : test::shared_simple_polygons()) {
    Report r = solve_file(test::data_path(file), test::paper_plan());
    if (r.polygon.size() > 60 || r.plans.size() > 14) continue;
    reports.push_back(solve_file(test::data_path(file), [] {
      SolveOptions o;
      o.merge = MergeMethod::kNone;
      return o;
    }()));
  }
  for (int seed = 1; seed <= 12; ++seed) {  // small random star polygons as well
    SolveOptions o;
    o.merge = MergeMethod::kNone;
    reports.push_back(solve_polygon(random_star_polygon(20 + 3 * seed, 500 + seed, 1e3), o));
  }
  for (const Report& base : reports) {
    const std::string where = base.path + " (n = " + std::to_string(base.polygon.size()) + ")";
    int guards[3];
    int i = 0;
    for (const MergeMethod m : {MergeMethod::kGreedy, MergeMethod::kOptimal, MergeMethod::kExhaustive}) {
      Report q = base;
      SolveOptions o;
      o.merge = m;
      o.merge_group = 12;  // no bound on the optimiser's cells here
      merge_report(q, o);
      expect_valid_cells(q, where);
      guards[i++] = q.guards_total;
    }
    EXPECT_EQ(guards[1], guards[2]) << where;  // the optimiser is exact
    EXPECT_LE(guards[1], guards[0]) << where;
    greedy_worse += guards[0] > guards[1];
    ++compared;
  }
  EXPECT_GT(compared, 15);
  RecordProperty("greedy_worse", greedy_worse);
}

}  // namespace
}  // namespace guardspeed

namespace guardspeed {
namespace {

TEST(Front, PointsAreNonDominatedProvedAndReproducedBySolve) {
  const std::string file = test::data_path("agplib/randsimple-200-1.pol");
  SolveOptions partition;
  partition.merge = MergeMethod::kNone;
  const Report r = solve_file(file, partition);
  const std::vector<FrontPoint> front = guard_speed_front(r, {});
  // The static cover (29 guards) beats every cell plan slower than 4.47 here (36 guards all static
  // down to 31 at 0.87), so the front starts at it and goes straight to the uncapped plan.
  ASSERT_GE(front.size(), 2u);
  EXPECT_EQ(front.front().speed_ratio, 0.0);  // all static first
  EXPECT_EQ(front.front().mobile, 0);
  EXPECT_TRUE(front.front().static_cover);
  EXPECT_LT(front.front().guards, r.guards_total);
  for (std::size_t i = 1; i < front.size(); ++i) {
    EXPECT_LT(front[i].guards, front[i - 1].guards);  // each faster point saves guards
    EXPECT_GT(front[i].speed_ratio, front[i - 1].speed_ratio);
  }
  for (const FrontPoint& p : front) {
    EXPECT_TRUE(p.proved);
    EXPECT_LE(p.speed_ratio, p.cap);
    EXPECT_LE(p.guards, r.guards_total + (p.cap < r.speed_ratio ? r.guards_total : 0));
    SolveOptions o;
    o.max_speed_ratio = p.cap;
    if (p.mixed) o.plan = PlanChoice::kFewest;  // a mixed point: solve --plan fewest at its cap
    const Report q = solve_file(file, o);  // the same plan from solve
    EXPECT_EQ(q.guards_total, p.guards) << "cap " << p.cap;
    EXPECT_EQ(q.speed_ratio, p.speed_ratio) << "cap " << p.cap;
  }
  // The partition's own plan is not better than the front at its speed.
  for (const FrontPoint& p : front) {
    if (p.speed_ratio <= r.speed_ratio) {
      EXPECT_LE(p.guards, r.guards_total);
    }
  }
}

}  // namespace
}  // namespace guardspeed
