// Invariants of the whole pipeline on every shared simple polygon and on random polygons:
// the triangulation and the pieces tile P, edge counts hold, static guards see their pieces,
// the kernel is the intersection of the star regions, n_g < floor(n/3), output is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "geometry/exact_geometry.h"
#include "geometry/generate_polygon.h"
#include "kernel_identity.h"
#include "partition/partition.h"
#include "pipeline.h"
#include "report/write_json.h"
#include "strategy/plan_guards.h"
#include "test_support.h"

namespace guardspeed {
namespace {

void expect_triangulation_tiles(const Polygon& p, const Triangulation& tri, const std::string& label) {
  const int n = p.size();
  ASSERT_EQ(static_cast<int>(tri.triangles.size()), n - 2) << label;
  // Positively oriented triangles whose boundary chain is the polygon's boundary cover every
  // point of P exactly once (the sum of their winding numbers is P's winding number).
  std::map<std::pair<int, int>, int> chain;
  for (const auto& t : tri.triangles) {
    ASSERT_EQ(orientation(p.vertices[t[0]], p.vertices[t[1]], p.vertices[t[2]]), 1) << label;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (chain.count({b, a})) {
        if (--chain[{b, a}] == 0) chain.erase({b, a});
      } else {
        ++chain[{a, b}];
      }
    }
  }
  ASSERT_EQ(static_cast<int>(chain.size()), n) << label;
  for (int i = 0; i < n; ++i) EXPECT_EQ(chain.count({i, (i + 1) % n}), 1u) << label << " edge " << i;
}

void expect_static_guard_sees_part(const Polygon& p, const std::vector<int>& cycle, const Guard& g,
                                   const std::string& label) {
  ASSERT_TRUE(g.position.has_value()) << label;
  const auto ring = test::ring_of(p, cycle);
  for (const Point& v : ring) EXPECT_TRUE(segment_in_polygon(ring, *g.position, v)) << label;
}

/// Checks everything for one polygon. `identity_budget` caps the number of pieces whose
/// kernel identity is checked with Boolean operations (the costliest check).
void check_polygon(const Polygon& polygon, const std::string& label, int identity_budget) {
  const Report r = solve_polygon(polygon, test::paper_plan());
  const int n = polygon.size();
  expect_triangulation_tiles(polygon, r.triangulation, label);
  test::expect_valid_partition(n, r.triangulation, r.partition, label);
  Rational area_sum = 0;
  int identity_checked = 0;
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    const Piece& piece = r.partition.pieces[k];
    const PiecePlan& plan = r.plans[k];
    const std::string where = label + " piece " + std::to_string(k);
    const Rational a = twice_signed_area(test::ring_of(polygon, piece.vertices));
    EXPECT_GT(a, 0) << where;
    area_sum += a;
    EXPECT_EQ(plan.geometry.reflex.size(), plan.geometry.star_regions.size()) << where;
    if (piece.leftover) {
      EXPECT_EQ(plan.plan, PlanKind::kStatic) << where;
    }
    if (plan.plan == PlanKind::kSplit) {
      EXPECT_EQ(piece.vertices.size(), 9u) << where;
    }
    if (plan.plan == PlanKind::kStatic) {
      ASSERT_EQ(plan.guards.size(), 1u) << where;
      expect_static_guard_sees_part(polygon, piece.vertices, plan.guards[0], where);
    }
    if (plan.plan == PlanKind::kSplit) {
      ASSERT_EQ(plan.parts.size(), 2u) << where;
      Rational parts = 0;
      for (int s = 0; s < 2; ++s) {
        parts += twice_signed_area(test::ring_of(polygon, plan.parts[s].vertices));
        if (plan.parts[s].plan == PlanKind::kStatic)
          expect_static_guard_sees_part(polygon, plan.parts[s].vertices, plan.guards[s], where);
      }
      EXPECT_EQ(parts, a) << where;
      EXPECT_EQ(plan.parts[0].plan, PlanKind::kStatic) << where;
    }
    if (!plan.geometry.reflex.empty() && identity_checked < identity_budget) {
      ++identity_checked;
      EXPECT_EQ(test::kernel_identity_failure(polygon.vertices, piece.vertices), "") << where;
    }
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_EQ(area_sum, twice_signed_area(polygon.vertices)) << label;
  const int combinatorial = combinatorial_guard_count(r.partition);
  EXPECT_LE(r.guards_total, combinatorial) << label;
  if (n >= 6) {
    EXPECT_LT(combinatorial, n / 3) << label;
  }
}

TEST(Invariants, HoldOnEverySharedSimplePolygon) {
  for (const std::string& file : test::shared_simple_polygons()) {
    check_polygon(test::load(test::data_path(file)), file, 400);
    if (HasFailure()) return;
  }
}

TEST(Invariants, HoldOnRandomStarShapedPolygons) {
  std::mt19937 rng(20261213);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 6 + static_cast<int>(rng() % 300);
    check_polygon(random_star_polygon(n, 1000 + trial, 1e4), "random star #" + std::to_string(trial), 1000);
    if (HasFailure()) return;
  }
}

TEST(Invariants, HoldOnRandomOrthogonalCombs) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int teeth = 2 + static_cast<int>(rng() % 60);
    check_polygon(random_comb_polygon(teeth, 2000 + trial), "random comb #" + std::to_string(trial), 1000);
    if (HasFailure()) return;
  }
}

TEST(Invariants, OutputIsDeterministic) {
  for (const char* file : {"agplib/randsimple-200-1.pol", "office_like/simple_200_1.graphml.xz"}) {
    auto strip = [](nlohmann::ordered_json j) {
      j.erase("timings_ms");
      return j.dump();
    };
    const std::string a = strip(report_to_json(solve_file(test::data_path(file), {})));
    const std::string b = strip(report_to_json(solve_file(test::data_path(file), {})));
    EXPECT_EQ(a, b) << file;
  }
}

TEST(Invariants, ReportHasTheSchemaFields) {
  const auto j = report_to_json(solve_file(test::data_path("agplib/randsimple-60-1.pol"), {}));
  EXPECT_EQ(j["schema"], "guardspeed-report/1");
  for (const char* key : {"input", "polygon", "evader_speed", "pieces", "guards_total", "bounds", "timings_ms"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["input"]["n"], 60);
  EXPECT_EQ(j["bounds"]["chvatal"], 20);
  int guards = 0;
  for (const auto& piece : j["pieces"]) {
    for (const char* key : {"id", "vertices", "leftover", "reflex", "star_regions", "kernel", "plan", "guards"})
      EXPECT_TRUE(piece.contains(key)) << key;
    guards += static_cast<int>(piece["guards"].size());
    if (piece["plan"] == "split") {
      EXPECT_TRUE(piece.contains("split_diagonal"));
    }
  }
  EXPECT_EQ(j["partition_guards_total"], guards);
  // The delivered cells: every piece in one, their guards the total.
  int cell_guards = 0;
  std::vector<int> covered;
  for (const auto& cell : j["cells"]) {
    for (const char* key : {"id", "pieces", "vertices", "plan", "guards", "speed_ratio", "verification"})
      EXPECT_TRUE(cell.contains(key)) << key;
    EXPECT_EQ(cell["verification"]["status"], "proved");
    cell_guards += static_cast<int>(cell["guards"].size());
    for (const auto& p : cell["pieces"]) covered.push_back(p.get<int>());
  }
  std::sort(covered.begin(), covered.end());
  EXPECT_EQ(covered.size(), j["pieces"].size());
  for (std::size_t i = 0; i < covered.size(); ++i) EXPECT_EQ(covered[i], static_cast<int>(i));
  EXPECT_EQ(j["guards_total"], cell_guards);
  EXPECT_LE(cell_guards, guards);
}

TEST(Invariants, ReportCarriesVerificationAndReplanning) {
  // randsimple-200-1: two pieces fail at the paper's speed and are re-planned with smaller zones.
  const auto j = report_to_json(solve_file(test::data_path("agplib/randsimple-200-1.pol"), {}));
  const auto& counts = j["verification"];
  EXPECT_EQ(counts["proved"].get<int>() + counts["unproved"].get<int>() + counts["failed"].get<int>() +
                counts["skipped"].get<int>(),
            static_cast<int>(j["pieces"].size()));
  EXPECT_EQ(counts["proved"], static_cast<int>(j["pieces"].size()));
  EXPECT_EQ(counts["handover"], "proved");
  EXPECT_EQ(counts["failed"], 0);
  EXPECT_EQ(counts["replanned"], 2);
  EXPECT_GT(j["speed_ratio"].get<double>(), j["paper_speed_ratio"].get<double>());
  EXPECT_EQ(j["paper_guards_total"], j["partition_guards_total"]);
  EXPECT_LT(j["guards_total"].get<int>(), j["partition_guards_total"].get<int>());
  EXPECT_TRUE(j["timings_ms"].contains("verify"));
  int replanned = 0;
  for (const auto& piece : j["pieces"]) {
    const auto& v = piece["verification"];
    for (const char* key : {"status", "replanned", "certificate", "lipschitz_ratio", "counterexample"})
      EXPECT_TRUE(v.contains(key)) << key;
    EXPECT_EQ(v["status"], "proved");
    EXPECT_GT(v["certificate"]["subcells"].get<int>(), 0);
    EXPECT_FALSE(v.contains("sampled"));  // the sampled check runs only where a proof gives up
    if (!v["replanned"].is_null()) {
      ++replanned;
      EXPECT_TRUE(v["counterexample"].is_null());
      EXPECT_GT(piece["speed_ratio"].get<double>(), piece["paper_speed_ratio"].get<double>());
      EXPECT_EQ(piece["replan"], "smaller zones");
      EXPECT_LT(piece["radius_scale"].get<double>(), 1.0);
      EXPECT_EQ(piece["paper_verification"]["status"], "failed");
      EXPECT_EQ(piece["paper_verification"]["counterexample"].size(), 2u);
      // The reported radii are the shrunk ones: max_j d_j / r_j is the verified ratio.
      double worst = 0;
      for (const auto& g : piece["guards"])
        if (g["kind"] == "mobile")
          for (const auto& spoke : g["spokes"])
            worst = std::max(worst, spoke["length"].get<double>() / spoke["radius"].get<double>());
      EXPECT_NEAR(worst, piece["speed_ratio"].get<double>(), 1e-9 * piece["speed_ratio"].get<double>());
    } else {
      EXPECT_FALSE(piece.contains("paper_speed_ratio"));
    }
  }
  EXPECT_EQ(replanned, 2);
  // --no-verify says so.
  SolveOptions skip;
  skip.verify = false;
  const auto k = report_to_json(solve_file(test::data_path("agplib/randsimple-200-1.pol"), skip));
  EXPECT_EQ(k["verification"]["skipped"].get<int>(), static_cast<int>(k["pieces"].size()));
  EXPECT_EQ(k["speed_ratio"], k["paper_speed_ratio"]);
}

}  // namespace
}  // namespace guardspeed

namespace guardspeed {
namespace {

TEST(Pipeline, ProgressIsReportedForLargePolygonsOrWhenAsked) {
  std::vector<std::string> messages;
  const ProgressFn collect = [&](const std::string& m) { messages.push_back(m); };
  const Polygon small = random_comb_polygon(10, 5);
  solve_polygon(small, test::paper_plan(), collect);
  EXPECT_TRUE(messages.empty());
  SolveOptions always = test::paper_plan();
  always.progress_min_vertices = 0;
  solve_polygon(small, always, collect);
  EXPECT_GE(messages.size(), 4u);
  messages.clear();
  solve_polygon(random_comb_polygon(5000, 5), test::paper_plan(), collect);  // 20,000 vertices
  EXPECT_GE(messages.size(), 4u);
}

}  // namespace
}  // namespace guardspeed
