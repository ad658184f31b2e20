#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "geometry/generate_polygon.h"
#include "geometry/triangulate.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"

namespace guardspeed::test {

SolveOptions paper_plan() {
  SolveOptions o;
  o.verify = false;
  return o;
}

int reference_orientation(const Point& a, const Point& b, const Point& c) {
  return sgn(Rational((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)));
}

bool reference_on_segment(const Point& a, const Point& b, const Point& p) {
  return reference_orientation(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

/// +1 inside, 0 on the boundary, -1 outside: crossing number with exact arithmetic only.
int reference_locate(const std::vector<Point>& ring, const Point& p) {
  bool in = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point &a = ring[i], &b = ring[(i + 1) % ring.size()];
    if (reference_on_segment(a, b, p)) return 0;
    if ((a.y > p.y) != (b.y > p.y)) {
      const Rational x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in ? 1 : -1;
}

/// The closed segment lies in the closed polygon: both ends do, and so does the midpoint of every
/// piece between consecutive boundary contacts.
bool reference_segment_inside(const std::vector<Point>& ring, const Point& p, const Point& q) {
  if (reference_locate(ring, p) < 0 || reference_locate(ring, q) < 0) return false;
  std::vector<Rational> ts{0, 1};
  const Rational dx = q.x - p.x, dy = q.y - p.y, len2 = dx * dx + dy * dy;
  if (len2 == 0) return true;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point &a = ring[i], &b = ring[(i + 1) % ring.size()];
    for (const Point* v : {&a, &b})  // vertices on the segment
      if (reference_on_segment(p, q, *v)) ts.push_back(((v->x - p.x) * dx + (v->y - p.y) * dy) / len2);
    const Rational ex = b.x - a.x, ey = b.y - a.y, den = dx * ey - dy * ex;
    if (den == 0) continue;
    const Rational t = ((a.x - p.x) * ey - (a.y - p.y) * ex) / den;
    const Rational u = ((a.x - p.x) * dy - (a.y - p.y) * dx) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    if (ts[k] == ts[k + 1]) continue;
    const Rational m = (ts[k] + ts[k + 1]) / 2;
    if (reference_locate(ring, Point{p.x + m * dx, p.y + m * dy}) < 0) return false;
  }
  return true;
}


bool separated(const std::vector<Point>& a, const std::vector<Point>& b) {
  // Two convex polygons (counter-clockwise) have disjoint interiors exactly when some edge line
  // of one has the other wholly on its outer side (or on it).
  for (const auto* pair : {&a, &b}) {
    const std::vector<Point>& p = *pair;
    const std::vector<Point>& q = pair == &a ? b : a;
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool all_out = true;
      for (const Point& v : q) all_out = all_out && reference_orientation(p[i], p[(i + 1) % p.size()], v) <= 0;
      if (all_out) return true;
    }
  }
  return false;
}

bool in_hull(const std::vector<Point>& set, const Point& x) {
  // x is a convex combination of at most three points of the set (Caratheodory), or on a
  // segment between two, or one of them.
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set[i] == x) return true;
    for (std::size_t j = i + 1; j < set.size(); ++j) {
      if (reference_on_segment(set[i], set[j], x)) return true;
      for (std::size_t k = j + 1; k < set.size(); ++k) {
        const int o = reference_orientation(set[i], set[j], set[k]);
        if (o == 0) continue;
        const int s1 = reference_orientation(set[i], set[j], x), s2 = reference_orientation(set[j], set[k], x),
                  s3 = reference_orientation(set[k], set[i], x);
        if (s1 * o >= 0 && s2 * o >= 0 && s3 * o >= 0) return true;
      }
    }
  }
  return false;
}

std::string data_path(const std::string& relative) {
  return std::string(GUARDSPEED_DATA_DIR) + "/" + relative;
}

std::vector<std::string> shared_simple_polygons() {
  return {
      "agplib/min-8-1.pol", "agplib/min-10-1.pol", "agplib/min-20-1.pol", "agplib/min-50-1.pol",
      "agplib/min-100-1.pol", "agplib/min-200-1.pol", "agplib/random-20-1.pol",
      "agplib/random-20-2.pol", "agplib/random-40-1.pol", "agplib/random-100-1.pol",
      "agplib/random-200-1.pol", "agplib/random-500-1.pol", "agplib/random-1000-1.pol",
      "agplib/random-2500-1.pol", "agplib/randsimple-20-1.pol", "agplib/randsimple-20-2.pol",
      "agplib/randsimple-40-1.pol", "agplib/randsimple-60-1.pol", "agplib/randsimple-100-1.pol",
      "agplib/randsimple-200-1.pol", "agplib/randsimple-500-1.pol", "agplib/randsimple-1000-1.pol",
      "agplib/randsimple-2500-1.pol", "agplib/randvon-20-1.pol", "agplib/randvon-100-1.pol",
      "agplib/randvon-500-1.pol", "agplib/randvon-2000-1.pol", "agplib/vonkoch-20-1.pol",
      "agplib/vonkoch-100-1.pol", "agplib/vonkoch-500-1.pol", "agplib/StSerninH.pol",
      "ipa_csv/mapbox-building.csv", "ipa_csv/elgindy-1.csv", "ipa_csv/seidel-3.csv",
      "ipa_csv/meisters-3.csv", "ipa_csv/held-12.csv", "ipa_csv/held-7a.csv",
      "ipa_csv/skimage-horse.csv", "ipa_csv/mei-5.csv", "office_like/simple_40_1.graphml.xz",
      "office_like/simple_200_1.graphml.xz", "office_like/simple_600_1.graphml.xz",
      "office_like/simple_1600_1.graphml.xz", "sbd_cgal_poly/srpg_octa0000015.poly",
      "sbd_cgal_poly/srpg_iso0000017.poly", "sbd_cgal_poly/srpg_iso0000059.poly",
      "sbd_cgal_poly/srpg_octa0000117.poly", "sbd_cgal_poly/srpg_iso0000143.poly",
      "sbd_cgal_poly/srpg_iso0000245.poly"};
}

Polygon load(const std::string& path) { return validate_polygon(read_polygon(path)); }

Polygon polygon_from(const std::vector<std::pair<std::string, std::string>>& coords) {
  RawPolygon raw;
  raw.source = "test";
  for (const auto& [x, y] : coords) {
    Rational rx(x), ry(y);
    rx.canonicalize();
    ry.canonicalize();
    raw.ring.push_back({rx, ry});
  }
  return validate_polygon(raw);
}

std::vector<Triangulation> all_convex_triangulations(int n) {
  // Triangulations of the chain i..j (j - i >= 2): choose the apex k of the triangle on (i, j).
  std::function<std::vector<std::vector<std::array<int, 3>>>(int, int)> chain =
      [&](int i, int j) -> std::vector<std::vector<std::array<int, 3>>> {
    if (j - i < 2) return {{}};
    std::vector<std::vector<std::array<int, 3>>> out;
    for (int k = i + 1; k < j; ++k)
      for (const auto& left : chain(i, k))
        for (const auto& right : chain(k, j)) {
          auto t = left;
          t.insert(t.end(), right.begin(), right.end());
          t.push_back({i, k, j});
          out.push_back(std::move(t));
        }
    return out;
  };
  std::vector<Triangulation> result;
  for (auto& t : chain(0, n - 1)) result.push_back(Triangulation{std::move(t)});
  return result;
}

Triangulation fan_triangulation(int n) {
  Triangulation t;
  for (int i = 1; i + 1 < n; ++i) t.triangles.push_back({0, i, i + 1});
  return t;
}

std::vector<int> iota_cycle(int n) {
  std::vector<int> c(n);
  for (int i = 0; i < n; ++i) c[i] = i;
  return c;
}

std::vector<Point> ring_of(const Polygon& polygon, const std::vector<int>& cycle) {
  std::vector<Point> out;
  for (int i : cycle) out.push_back(polygon.vertices[i]);
  return out;
}

}  // namespace guardspeed::test

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace guardspeed::test {

void expect_valid_partition(int n, const Triangulation& tri, const Partition& partition,
                            const std::string& label) {
  std::vector<int> used(tri.triangles.size(), 0);
  int leftovers = 0, sum = 0;
  std::map<std::pair<int, int>, int> directed;  // directed piece edges
  for (const Piece& piece : partition.pieces) {
    const int m = static_cast<int>(piece.vertices.size());
    sum += m - 2;
    EXPECT_EQ(static_cast<int>(piece.triangles.size()), m - 2) << label;
    for (int t : piece.triangles) ++used[t];
    if (piece.leftover) {
      ++leftovers;
      EXPECT_TRUE(m >= 3 && m <= 5) << label << ": leftover with " << m << " edges";
    } else {
      EXPECT_TRUE(m >= 6 && m <= 9) << label << ": piece with " << m << " edges";
    }
    // The cycle is the boundary of the piece's triangles: every triangle edge is either on the
    // cycle (once) or interior (twice, opposite directions).
    std::map<std::pair<int, int>, int> count;
    for (int t : piece.triangles)
      for (int k = 0; k < 3; ++k) ++count[{tri.triangles[t][k], tri.triangles[t][(k + 1) % 3]}];
    std::set<std::pair<int, int>> boundary;
    for (const auto& [e, c] : count)
      if (!count.count({e.second, e.first})) boundary.insert(e);
    std::set<std::pair<int, int>> cycle;
    for (int k = 0; k < m; ++k) cycle.insert({piece.vertices[k], piece.vertices[(k + 1) % m]});
    EXPECT_EQ(boundary, cycle) << label;
    for (const auto& e : cycle) ++directed[e];
  }
  for (std::size_t t = 0; t < used.size(); ++t) EXPECT_EQ(used[t], 1) << label << ": triangle " << t;
  EXPECT_EQ(sum, n - 2) << label;
  EXPECT_LE(leftovers, 1) << label;
  if (n <= 5) {
    EXPECT_EQ(leftovers, 1) << label;
  }
  if (n >= 6 && n <= 9) {
    EXPECT_EQ(partition.pieces.size(), 1u) << label;
  }
  // Every piece edge is a polygon edge (i, i+1) or a cut diagonal, crossed in both directions.
  std::set<std::pair<int, int>> cuts;
  for (const Diagonal& d : partition.cuts) cuts.insert({d.a, d.b});
  EXPECT_EQ(cuts.size(), partition.pieces.size() - 1) << label;
  for (const auto& [e, c] : directed) {
    EXPECT_EQ(c, 1) << label;
    const bool polygon_edge = e.second == (e.first + 1) % n;
    const std::pair<int, int> key{std::min(e.first, e.second), std::max(e.first, e.second)};
    if (!polygon_edge) {
      EXPECT_TRUE(cuts.count(key)) << label << ": edge " << e.first << "-" << e.second;
      EXPECT_TRUE(directed.count({e.second, e.first})) << label;
    }
  }
}

}  // namespace guardspeed::test
