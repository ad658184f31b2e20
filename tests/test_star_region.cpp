// Star regions and kernels on the worked cases of docs/model.md (§2).
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "kernel_identity.h"
#include "merge/merge_cells.h"
#include "pipeline.h"
#include "test_support.h"

namespace guardspeed {
namespace {

using test::iota_cycle;
using test::polygon_from;

/// True when b is a cyclic rotation of a.
bool same_ring(const std::vector<Point>& a, const std::vector<Point>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t s = 0; s < a.size(); ++s) {
    bool ok = true;
    for (std::size_t k = 0; k < a.size() && ok; ++k) ok = a[(s + k) % a.size()] == b[k];
    if (ok) return true;
  }
  return false;
}

std::vector<Point> pts(const std::vector<std::pair<Rational, Rational>>& xy) {
  std::vector<Point> out;
  for (const auto& [x, y] : xy) out.push_back({x, y});
  return out;
}

const Polygon& h1() {
  static const Polygon p = polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "1"}, {"3", "1"}, {"0", "4"}});
  return p;
}
const Polygon& h2() {
  static const Polygon p = polygon_from({{"0", "0"}, {"10", "0"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}});
  return p;
}

TEST(StarRegion, H1TwoDisjointStarRegionsExactly) {
  const auto& p = h1();
  const PieceGeometry g = analyse_piece(p.vertices, iota_cycle(6));
  EXPECT_EQ(g.reflex, (std::vector<int>{3, 4}));
  const auto s1 = exact_star_region(p.vertices, iota_cycle(6), 3);
  const auto s2 = exact_star_region(p.vertices, iota_cycle(6), 4);
  EXPECT_TRUE(same_ring(s1, pts({{Rational(26, 5), 0}, {10, 0}, {10, 1}, {6, 1}})));
  EXPECT_TRUE(same_ring(s2, pts({{0, 0}, {4, 0}, {3, 1}, {0, 1}})));
  EXPECT_EQ(test::exact_area(s1), Rational(22, 5));
  EXPECT_EQ(test::exact_area(s2), Rational(7, 2));
  EXPECT_NEAR(g.star_regions[0].area, 22.0 / 5, 1e-12);
  EXPECT_TRUE(g.kernel_empty());
  EXPECT_TRUE(exact_kernel(p.vertices, iota_cycle(6)).empty());
}

TEST(StarRegion, H2StarRegionsMeetInTheKernel) {
  const auto& p = h2();
  const PieceGeometry g = analyse_piece(p.vertices, iota_cycle(6));
  EXPECT_TRUE(same_ring(exact_star_region(p.vertices, iota_cycle(6), 3),
                        pts({{4, 0}, {10, 0}, {10, 2}, {6, 2}})));
  EXPECT_TRUE(same_ring(exact_star_region(p.vertices, iota_cycle(6), 4),
                        pts({{0, 0}, {6, 0}, {4, 2}, {0, 2}})));
  const auto kernel = exact_kernel(p.vertices, iota_cycle(6));
  EXPECT_TRUE(same_ring(kernel, pts({{4, 0}, {6, 0}, {5, 1}})));
  EXPECT_NEAR(g.kernel_area, 1.0, 1e-12);
  ASSERT_FALSE(g.kernel_empty());
  // The guard point is strictly inside the kernel triangle.
  const Point& k = *g.kernel_point;
  EXPECT_EQ(locate_in_polygon(kernel, k), 1);
  EXPECT_NEAR(k.x.get_d(), 5.0, 1e-9);
  EXPECT_NEAR(k.y.get_d(), 1.0 / 3, 1e-9);
}

TEST(StarRegion, StarRegionIsNotConvex) {
  const Polygon p = polygon_from({{"0", "0"}, {"1", "0"}, {"3/2", "3/2"}, {"2", "0"}, {"8", "0"},
                                  {"8", "3"}, {"3", "3"}, {"3", "8"}, {"0", "8"}});
  const auto s = exact_star_region(p.vertices, iota_cycle(9), 6);  // O = (3, 3)
  EXPECT_GE(locate_in_polygon(s, {0, Rational(1, 2)}), 0);
  EXPECT_GE(locate_in_polygon(s, {Rational(5, 2), Rational(1, 4)}), 0);
  EXPECT_EQ(locate_in_polygon(s, {Rational(5, 4), Rational(3, 8)}), -1);
  EXPECT_EQ(test::kernel_identity_failure(p.vertices, iota_cycle(9)), "");
}

TEST(StarRegion, ConvexPolygonIsItsOwnKernel) {
  const Polygon p = polygon_from({{"0", "0"}, {"4", "0"}, {"5", "2"}, {"2", "5"}, {"-1", "3"}});
  const PieceGeometry g = analyse_piece(p.vertices, iota_cycle(5));
  EXPECT_TRUE(g.reflex.empty());
  EXPECT_TRUE(same_ring(exact_kernel(p.vertices, iota_cycle(5)), p.vertices));
  ASSERT_FALSE(g.kernel_empty());
  EXPECT_EQ(locate_in_polygon(p.vertices, *g.kernel_point), 1);
}

TEST(StarRegion, DegenerateKernelIsASinglePoint) {
  // H2 with its floor raised to y = 1: the two edge extensions meet exactly on the floor, so the
  // closed kernel is the single point (5, 1) and the piece still gets a static guard there.
  const Polygon p = polygon_from({{"0", "1"}, {"10", "1"}, {"10", "6"}, {"6", "2"}, {"4", "2"}, {"0", "6"}});
  const PieceGeometry g = analyse_piece(p.vertices, iota_cycle(6));
  ASSERT_FALSE(g.kernel_empty());
  EXPECT_EQ(*g.kernel_point, (Point{5, 1}));
  EXPECT_EQ(g.kernel_area, 0.0);
  EXPECT_EQ(test::kernel_identity_failure(p.vertices, iota_cycle(6)), "");
}

TEST(StarRegion, OrthogonalKernels) {
  const Polygon t = polygon_from({{"0", "0"}, {"6", "0"}, {"6", "2"}, {"4", "2"}, {"4", "4"},
                                  {"2", "4"}, {"2", "2"}, {"0", "2"}});  // a T
  EXPECT_EQ(test::exact_area(exact_kernel(t.vertices, iota_cycle(8))), 4);  // [2,4] x [0,2]
  EXPECT_EQ(test::kernel_identity_failure(t.vertices, iota_cycle(8)), "");
  const Polygon plus = polygon_from({{"0", "0"}, {"2", "0"}, {"2", "-2"}, {"3", "-2"}, {"3", "0"},
                                     {"5", "0"}, {"5", "1"}, {"3", "1"}, {"3", "3"}, {"2", "3"},
                                     {"2", "1"}, {"0", "1"}});
  EXPECT_EQ(test::exact_area(exact_kernel(plus.vertices, iota_cycle(12))), 1);  // central square
  EXPECT_EQ(test::kernel_identity_failure(plus.vertices, iota_cycle(12)), "");
}

TEST(StarRegion, GrazingRaysAndCollinearVertices) {
  // Orthogonal comb: many vertices lie exactly on edge extensions.
  const Polygon p = polygon_from({{"0", "0"}, {"9", "0"}, {"9", "3"}, {"7", "3"}, {"7", "1"},
                                  {"5", "1"}, {"5", "3"}, {"3", "3"}, {"3", "1"}, {"1", "1"},
                                  {"1", "3"}, {"0", "3"}});
  EXPECT_EQ(test::kernel_identity_failure(p.vertices, iota_cycle(12)), "");
  const PieceGeometry g = analyse_piece(p.vertices, iota_cycle(12));
  for (const StarRegion& s : g.star_regions) EXPECT_GT(s.area, 0);
  // A collinear vertex on the boundary stays a vertex and is not reflex.
  const Polygon c = polygon_from({{"0", "0"}, {"2", "0"}, {"4", "0"}, {"4", "4"}, {"2", "1"}, {"0", "4"}});
  const PieceGeometry gc = analyse_piece(c.vertices, iota_cycle(6));
  EXPECT_EQ(gc.reflex, (std::vector<int>{4}));
  EXPECT_EQ(test::kernel_identity_failure(c.vertices, iota_cycle(6)), "");
}

TEST(StarRegion, AnalysedPieceKeepsTheSameGeometryAndRendersTheSameExactRegions) {
  // Every piece of two shared plans (and the unions of neighbouring pieces a merge plans):
  // AnalysedPiece's geometry is analyse_piece's, and its exact regions exact_star_regions'.
  int regions = 0;
  for (const char* file : {"agplib/randsimple-500-1.pol", "ipa_csv/skimage-horse.csv"}) {
    const Polygon poly = test::load(test::data_path(file));
    SolveOptions o;
    o.verify = false;
    const Report r = solve_polygon(poly, o);
    std::vector<std::vector<int>> cycles;
    for (const Piece& piece : r.partition.pieces) cycles.push_back(piece.vertices);
    for (int p = 0; p + 1 < static_cast<int>(r.partition.pieces.size()); ++p)
      for (int q = p + 1; q < static_cast<int>(r.partition.pieces.size()) && q < p + 8; ++q)
        if (std::vector<int> u = union_cycle(r.partition, {p, q}); !u.empty()) cycles.push_back(std::move(u));
    for (const std::vector<int>& cycle : cycles) {
      const PieceGeometry g = analyse_piece(r.polygon.vertices, cycle);
      const AnalysedPiece a(r.polygon.vertices, cycle);
      EXPECT_EQ(a.geometry().reflex, g.reflex) << file;
      ASSERT_EQ(a.geometry().star_regions.size(), g.star_regions.size()) << file;
      for (std::size_t k = 0; k < g.star_regions.size(); ++k) {
        EXPECT_EQ(a.geometry().star_regions[k].boundary.size(), g.star_regions[k].boundary.size()) << file;
        EXPECT_EQ(a.geometry().star_regions[k].area, g.star_regions[k].area) << file;
      }
      EXPECT_EQ(a.geometry().kernel.size(), g.kernel.size()) << file;
      EXPECT_EQ(a.geometry().kernel_point.has_value(), g.kernel_point.has_value()) << file;
      if (g.kernel_point) {
        EXPECT_TRUE(*a.geometry().kernel_point == *g.kernel_point) << file;
      }
      std::vector<int> positions;
      for (int corner : g.reflex)
        positions.push_back(static_cast<int>(std::find(cycle.begin(), cycle.end(), corner) - cycle.begin()));
      const std::vector<std::vector<Point>> exact = exact_star_regions(r.polygon.vertices, cycle, positions);
      const std::vector<std::vector<Point>> kept = a.exact_star_regions();
      ASSERT_EQ(kept.size(), exact.size()) << file;
      for (std::size_t k = 0; k < exact.size(); ++k) {
        EXPECT_TRUE(kept[k] == exact[k]) << file;
        ++regions;
      }
    }
  }
  EXPECT_GT(regions, 100);
}

}  // namespace
}  // namespace guardspeed
