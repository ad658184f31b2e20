// Orthogonal polygons (model §7): convex quadrilateralization by diagonals, groups of 2-4
// quadrilaterals, and the pipeline on them, checked on every shared orthogonal polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "error.h"
#include "geometry/exact_geometry.h"
#include "geometry/generate_polygon.h"
#include "partition/group_quadrilaterals.h"
#include "partition/quadrilateralize.h"
#include "pipeline.h"
#include "strategy/plan_guards.h"
#include "test_support.h"

namespace guardspeed {
namespace {

bool has_straight_angle(const std::vector<Point>& ring) {
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k)
    if (orientation(ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]) == 0) return true;
  return false;
}

/// The shared polygons the orthogonal rule takes: orthogonal, a corner at every vertex.
const std::vector<std::string>& orthogonal_files() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> out;
    for (const std::string& f : test::shared_simple_polygons()) {
      const Polygon p = test::load(test::data_path(f));
      if (is_orthogonal(p.vertices) && !has_straight_angle(p.vertices)) out.push_back(f);
    }
    return out;
  }();
  return files;
}

/// Directed sides of the quadrilaterals `ks`.
std::map<std::pair<int, int>, int> directed_sides(const std::vector<std::array<int, 4>>& quads,
                                                  const std::vector<int>& ks) {
  std::map<std::pair<int, int>, int> out;
  for (int k : ks)
    for (int s = 0; s < 4; ++s) ++out[{quads[k][s], quads[k][(s + 1) % 4]}];
  return out;
}

/// The quadrilaterals tile the ring, are convex (at most one straight angle), number (n - 2) / 2,
/// and their dual graph is a tree of degree at most 4.
void expect_valid_quadrilaterals(const std::string& f, const std::vector<Point>& ring,
                                 const std::vector<std::array<int, 4>>& quads) {
  const int n = static_cast<int>(ring.size());
  ASSERT_EQ(static_cast<int>(quads.size()), (n - 2) / 2) << f;  // n = 2q + 2
  const FilteredRing piece(ring);
  const auto& d = piece.points_d();
  Rational area = 0;
  std::vector<int> all(quads.size());
  for (std::size_t k = 0; k < quads.size(); ++k) {
    all[k] = static_cast<int>(k);
    const auto& qd = quads[k];
    int zeros = 0;
    for (int s = 0; s < 4; ++s) {
      const int o = orientation(ring[qd[s]], ring[qd[(s + 1) % 4]], ring[qd[(s + 2) % 4]]);
      EXPECT_GE(o, 0) << f << ": quadrilateral " << k << " is not convex";
      zeros += o == 0;
      const int u = qd[s], v = qd[(s + 1) % 4];
      const bool edge = (v - u + n) % n == 1;
      if (!edge) {
        EXPECT_TRUE(piece.contains_segment(ring[u], d[u], ring[v], d[v])) << f << ": side " << u << "-" << v;
      }
    }
    EXPECT_LE(zeros, 1) << f << ": quadrilateral " << k << " is degenerate";
    area += twice_signed_area(ring, std::vector<int>(qd.begin(), qd.end()));
  }
  EXPECT_EQ(area, twice_signed_area(ring)) << f << ": the quadrilaterals do not cover the polygon";
  // Each polygon edge is a side of one quadrilateral, each other side of two, once each way.
  const auto sides = directed_sides(quads, all);
  for (const auto& [side, c] : sides) {
    EXPECT_EQ(c, 1) << f;
    const bool edge = side.second == (side.first + 1) % n;
    EXPECT_EQ(sides.count({side.second, side.first}), edge ? 0u : 1u) << f;
  }
  EXPECT_EQ(sides.size(), 4 * quads.size()) << f;
  // The dual graph is a tree of degree at most 4.
  const auto adj = quadrilateral_dual_tree(n, quads);
  std::size_t edges = 0;
  for (const auto& a : adj) {
    EXPECT_LE(a.size(), 4u) << f;
    edges += a.size();
  }
  EXPECT_EQ(edges, 2 * (quads.size() - 1)) << f;
  std::vector<char> seen(quads.size(), 0);
  std::vector<int> st = {0};
  seen[0] = 1;
  std::size_t reached = 1;
  while (!st.empty()) {
    const int v = st.back();
    st.pop_back();
    for (int w : adj[v])
      if (!seen[w]) {
        seen[w] = 1;
        ++reached;
        st.push_back(w);
      }
  }
  EXPECT_EQ(reached, quads.size()) << f << ": the dual graph is not connected";
}

/// The groups hold 2-4 quadrilaterals (at most one leftover of 1), each exactly once, their
/// cycles are their quadrilaterals' boundaries, the guard-count identity of model §7 holds, and a
/// path is cut in threes. Returns whether n_g < floor(n/4).
bool expect_valid_groups(const std::string& f, int n, const std::vector<std::array<int, 4>>& quads) {
  const Partition p = group_quadrilaterals(n, quads);
  std::vector<int> used(quads.size(), 0);
  int sizes[5] = {0, 0, 0, 0, 0};
  for (const Piece& piece : p.pieces) {
    EXPECT_EQ(piece.triangles.size() % 2, 0u) << f;
    std::vector<int> ks;
    for (std::size_t t = 0; t + 1 < piece.triangles.size(); t += 2) {
      EXPECT_EQ(piece.triangles[t + 1], piece.triangles[t] + 1) << f << ": a quadrilateral split between pieces";
      ks.push_back(piece.triangles[t] / 2);
      ++used[ks.back()];
    }
    const int size = static_cast<int>(ks.size());
    EXPECT_TRUE(size >= 1 && size <= 4) << f << ": a group of " << size;
    if (size < 1 || size > 4) return false;
    ++sizes[size];
    EXPECT_EQ(piece.leftover, size == 1) << f;
    EXPECT_EQ(static_cast<int>(piece.vertices.size()), 2 * size + 2) << f;
    // The piece's cycle is the boundary of its quadrilaterals.
    const auto sides = directed_sides(quads, ks);
    std::set<std::pair<int, int>> boundary, cycle;
    for (const auto& [e, c] : sides)
      if (!sides.count({e.second, e.first})) boundary.insert(e);
    const int m = static_cast<int>(piece.vertices.size());
    for (int k = 0; k < m; ++k) cycle.insert({piece.vertices[k], piece.vertices[(k + 1) % m]});
    EXPECT_EQ(boundary, cycle) << f;
  }
  for (std::size_t k = 0; k < used.size(); ++k) EXPECT_EQ(used[k], 1) << f << ": quadrilateral " << k;
  EXPECT_LE(sizes[1], 1) << f << ": more than one leftover";
  EXPECT_EQ(p.cuts.size(), p.pieces.size() - 1) << f;
  // model §7: n_g < floor(n/4) exactly when n_3 + 2 n_4 >= k' + 1 (one guard per group).
  const int ng = static_cast<int>(p.pieces.size());
  EXPECT_EQ(ng < n / 4, sizes[3] + 2 * sizes[4] >= sizes[1] + 1) << f;
  // A path of quadrilaterals is cut in threes.
  const auto adj = quadrilateral_dual_tree(n, quads);
  const bool path = std::all_of(adj.begin(), adj.end(), [](const std::vector<int>& a) { return a.size() <= 2; });
  if (path && quads.size() > 4) {
    EXPECT_GE(sizes[3], static_cast<int>(quads.size() - 4) / 3) << f;
  }
  return ng < n / 4;
}

TEST(Quadrilateralize, TilesEveryOrthogonalPolygonWithConvexQuadrilaterals) {
  ASSERT_GE(orthogonal_files().size(), 25u);
  for (const std::string& f : orthogonal_files()) {
    const Polygon poly = test::load(test::data_path(f));
    expect_valid_quadrilaterals(f, poly.vertices, quadrilateralize(poly.vertices));
  }
}

TEST(Quadrilateralize, GroupsHoldTwoToFourQuadrilateralsAndTileThePolygon) {
  int below_quarter = 0;
  for (const std::string& f : orthogonal_files()) {
    const Polygon poly = test::load(test::data_path(f));
    below_quarter += expect_valid_groups(f, poly.size(), quadrilateralize(poly.vertices));
  }
  EXPECT_GT(below_quarter, 0);
}

TEST(Quadrilateralize, SeededRandomCombs) {
  // Combs line their gaps up on one line: quadrilaterals with a straight angle where needed.
  for (int teeth : {2, 3, 5, 8, 13, 40})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Polygon comb = random_comb_polygon(teeth, seed);
      const std::string label = "comb " + std::to_string(teeth) + " seed " + std::to_string(seed);
      const auto quads = quadrilateralize(comb.vertices);
      expect_valid_quadrilaterals(label, comb.vertices, quads);
      expect_valid_groups(label, comb.size(), quads);
    }
}

TEST(Quadrilateralize, DiagonalsMatchTheCubicTest) {
  // The grid-pruned visibility step against plan_guards' plain O(n^3) diagonal test, on every
  // shared polygon of at most 150 vertices (orthogonal or not) and on seeded combs.
  int rings = 0;
  auto check = [&](const std::string& label, const std::vector<Point>& ring) {
    ++rings;
    std::vector<int> all(ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k) all[k] = static_cast<int>(k);
    EXPECT_EQ(ring_diagonals(ring), piece_diagonals(ring, all)) << label;
  };
  for (const std::string& f : test::shared_simple_polygons()) {
    const Polygon p = test::load(test::data_path(f));
    if (p.size() <= 150) check(f, p.vertices);
  }
  for (int teeth : {3, 10, 40})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) check("comb", random_comb_polygon(teeth, seed).vertices);
  EXPECT_GE(rings, 30);
}

TEST(Quadrilateralize, SmallCasesAndBadInput) {
  // A rectangle is one quadrilateral, the leftover; an L is two, one group.
  const Polygon rect = test::polygon_from({{"0", "0"}, {"4", "0"}, {"4", "2"}, {"0", "2"}});
  const auto q1 = quadrilateralize(rect.vertices);
  ASSERT_EQ(q1.size(), 1u);
  const Partition p1 = group_quadrilaterals(4, q1);
  ASSERT_EQ(p1.pieces.size(), 1u);
  EXPECT_TRUE(p1.pieces[0].leftover);
  const Polygon l = test::polygon_from({{"0", "0"}, {"10", "0"}, {"10", "2"}, {"2", "2"}, {"2", "10"}, {"0", "10"}});
  const auto q2 = quadrilateralize(l.vertices);
  ASSERT_EQ(q2.size(), 2u);
  const Partition p2 = group_quadrilaterals(6, q2);
  ASSERT_EQ(p2.pieces.size(), 1u);
  EXPECT_FALSE(p2.pieces[0].leftover);
  EXPECT_EQ(p2.pieces[0].vertices.size(), 6u);
  // Not orthogonal; a straight angle.
  const Polygon tri = test::polygon_from({{"0", "0"}, {"4", "0"}, {"0", "3"}});
  EXPECT_THROW(quadrilateralize(tri.vertices), Error);
  const Polygon straight = test::polygon_from({{"0", "0"}, {"2", "0"}, {"4", "0"}, {"4", "2"}, {"0", "2"}});
  EXPECT_THROW(quadrilateralize(straight.vertices), Error);
  EXPECT_TRUE(orthogonal_rule_applies(l.vertices));
  EXPECT_TRUE(orthogonal_rule_applies(rect.vertices));
  EXPECT_FALSE(orthogonal_rule_applies(tri.vertices));
  EXPECT_FALSE(orthogonal_rule_applies(straight.vertices));
}

TEST(Quadrilateralize, PipelineVerifiesEveryOrthogonalPolygon) {
  SolveOptions o;
  o.rule = PartitionRule::kOrthogonal;
  int polygons = 0;
  for (const std::string& f : orthogonal_files()) {
    const Report r = solve_file(test::data_path(f), o);
    ++polygons;
    EXPECT_EQ(r.quadrilaterals.size(), static_cast<std::size_t>(r.polygon.size() - 2) / 2) << f;
    EXPECT_EQ(r.orthogonal_bound, r.polygon.size() / 4) << f;
    EXPECT_EQ(r.count(VerifyStatus::kFailed), 0) << f;
    EXPECT_EQ(r.plans.size(), r.partition.pieces.size()) << f;
    EXPECT_GE(r.partition_guards_total, static_cast<int>(r.partition.pieces.size())) << f;
    EXPECT_LE(r.guards_total, r.partition_guards_total) << f;  // merged cells never need more
  }
  EXPECT_GE(polygons, 25);
}

}  // namespace
}  // namespace guardspeed
