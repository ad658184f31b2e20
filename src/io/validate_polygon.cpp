#include "io/validate_polygon.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <sstream>

#include "error.h"
#include "geometry/exact_geometry.h"

namespace guardspeed {

namespace {

std::string coords(const Point& p) {
  std::ostringstream s;
  s << "(" << p.x.get_d() << ", " << p.y.get_d() << ")";
  return s.str();
}

}  // namespace

PointD input_coordinates(const Polygon& polygon, const Point& p) {
  return {std::ldexp(p.x.get_d(), -polygon.frame_exponent), std::ldexp(p.y.get_d(), -polygon.frame_exponent)};
}

std::string describe_vertex(const Polygon& polygon, int i) {
  const PointD d = input_coordinates(polygon, polygon.vertices[i]);
  std::ostringstream s;
  s << "(" << d.x << ", " << d.y << ")";
  return "vertex " + std::to_string(polygon.input_index(i)) + " " + s.str();
}

std::string describe_edge(const Polygon& polygon, int i) {
  const int n = polygon.size();
  int a = polygon.input_index(i), b = polygon.input_index((i + 1) % n);
  if (a > b && !(a == n - 1 && b == 0)) std::swap(a, b);
  return "edge " + std::to_string(a) + "-" + std::to_string(b);
}

Polygon validate_polygon(const RawPolygon& raw, int max_coordinate_bits) {
  return validate_polygon(RawPolygon(raw), max_coordinate_bits);
}

int floor_log2(const Rational& positive) {
  // 2^(bits(p) - bits(q) - 1) < p/q < 2^(bits(p) - bits(q) + 1): one exact comparison decides.
  const long e = static_cast<long>(mpz_sizeinbase(positive.get_num_mpz_t(), 2)) -
                 static_cast<long>(mpz_sizeinbase(positive.get_den_mpz_t(), 2));
  Rational power = 1;
  if (e >= 0) mpq_mul_2exp(power.get_mpq_t(), power.get_mpq_t(), static_cast<unsigned long>(e));
  else mpq_div_2exp(power.get_mpq_t(), power.get_mpq_t(), static_cast<unsigned long>(-e));
  return static_cast<int>(positive >= power ? e : e - 1);
}

void scale_by_power_of_two(std::vector<Point>& ring, int k) {
  for (Point& p : ring)
    for (Rational* c : {&p.x, &p.y}) {
      if (k >= 0) mpq_mul_2exp(c->get_mpq_t(), c->get_mpq_t(), static_cast<unsigned long>(k));
      else mpq_div_2exp(c->get_mpq_t(), c->get_mpq_t(), static_cast<unsigned long>(-k));
    }
}

namespace {

/// The checks of one ring: `what` is "" for the outer ring, "hole k: " for a hole (1-based).
/// Drops a repeated closing vertex. Returns the sign of its area (0 for a bow tie).
int check_ring(std::vector<Point>& ring, const std::string& src, const std::string& what, int max_bits) {
  if (ring.size() >= 2 && ring.front() == ring.back()) ring.pop_back();  // closing vertex
  const int n = static_cast<int>(ring.size());
  if (n < 3) throw Error(src + ": " + what + "fewer than 3 vertices (" + std::to_string(n) + ")");
  // Bits first: every later check does exact arithmetic on these numbers.
  for (int i = 0; i < n; ++i)
    for (const Rational* c : {&ring[i].x, &ring[i].y}) {
      const long num = static_cast<long>(mpz_sizeinbase(c->get_num_mpz_t(), 2));
      const long den = static_cast<long>(mpz_sizeinbase(c->get_den_mpz_t(), 2));
      if (num > max_bits || den > max_bits)
        throw Error(src + ": " + what + "vertex " + std::to_string(i) + " has a coordinate whose " +
                    (num > max_bits ? "numerator" : "denominator") + " has " + std::to_string(std::max(num, den)) +
                    " bits (limit " + std::to_string(max_bits) + "; --max-coordinate-bits raises it)");
    }

  std::vector<PointD> approx(n);
  for (int i = 0; i < n; ++i) {
    approx[i] = to_double(ring[i]);
    for (const Rational* c : {&ring[i].x, &ring[i].y})
      if (std::fabs(c->get_d()) >= kMaxCoordinateMagnitude && abs(*c) > kMaxCoordinateMagnitude)
        throw Error(src + ": " + what + "vertex " + std::to_string(i) + " has an absurd coordinate " +
                    coords(ring[i]) + " (limit 1e300)");
  }
  auto orient = [&](int a, int b, int c) {
    const int s = orientation_filter(approx[a], approx[b], approx[c]);
    return s != 2 ? s : orientation(ring[a], ring[b], ring[c]);
  };

  // Sort by doubles first: truncation to double is monotone, so differing doubles order the
  // exact values the same way; equal doubles are compared exactly.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (approx[a].x != approx[b].x) return approx[a].x < approx[b].x;
    if (approx[a].y != approx[b].y) return approx[a].y < approx[b].y;
    return ring[a] < ring[b] || (ring[a] == ring[b] && a < b);
  });
  int distinct = 1;
  for (int k = 1; k < n; ++k) distinct += ring[order[k]] != ring[order[k - 1]];
  if (distinct < 3)
    throw Error(src + ": " + what + "fewer than 3 distinct vertices (" + std::to_string(distinct) + ")");
  for (int i = 0; i < n; ++i)
    if (ring[i] == ring[(i + 1) % n])
      throw Error(src + ": " + what + "consecutive duplicate vertices " + std::to_string(i) + " and " +
                  std::to_string((i + 1) % n) + " at " + coords(ring[i]));
  for (int k = 1; k < n; ++k)
    if (ring[order[k]] == ring[order[k - 1]])
      throw Error(src + ": " + what + "vertex " + std::to_string(order[k]) + " duplicates vertex " +
                  std::to_string(order[k - 1]) + " at " + coords(ring[order[k]]) +
                  ": the boundary touches itself");

  bool all_collinear = true;
  for (int i = 2; i < n && all_collinear; ++i) all_collinear = orient(0, 1, i) == 0;
  if (all_collinear) throw Error(src + ": " + what + "zero area (all vertices are collinear)");

  for (int i = 0; i < n; ++i) {
    const Point& a = ring[(i + n - 1) % n];
    const Point& b = ring[i];
    const Point& c = ring[(i + 1) % n];
    if (orient((i + n - 1) % n, i, (i + 1) % n) == 0 &&
        (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0)
      throw Error(src + ": " + what + "self-touching boundary: edges " + std::to_string((i + n - 1) % n) +
                  "-" + std::to_string(i) + " and " + std::to_string(i) + "-" +
                  std::to_string((i + 1) % n) + " overlap (the boundary doubles back at vertex " +
                  std::to_string(i) + ")");
  }

  return area_sign(ring);
}

}  // namespace

Polygon validate_polygon(RawPolygon&& raw, int max_coordinate_bits) {
  if (max_coordinate_bits < 64 || max_coordinate_bits > 1 << 20)
    throw Error("--max-coordinate-bits must be between 64 and 1048576");
  const std::string src = raw.source;
  std::vector<Point> ring = std::move(raw.ring);
  const int area = check_ring(ring, src, "", max_coordinate_bits);
  // Span and offset: doubles must tell the vertices apart, in the report and in every stage.
  Rational span;
  {
    Rational x0 = ring[0].x, x1 = ring[0].x, y0 = ring[0].y, y1 = ring[0].y, far = 0;
    for (const Point& p : ring) {
      if (p.x < x0) x0 = p.x;
      if (p.x > x1) x1 = p.x;
      if (p.y < y0) y0 = p.y;
      if (p.y > y1) y1 = p.y;
      if (abs(p.x) > far) far = abs(p.x);
      if (abs(p.y) > far) far = abs(p.y);
    }
    span = std::max(Rational(x1 - x0), Rational(y1 - y0));
    if (span < Rational(kMinExtent)) {
      char buf[64];
      if (span.get_d() > 0) std::snprintf(buf, sizeof buf, "only %.3g", span.get_d());
      else std::snprintf(buf, sizeof buf, "less than 1e-300");
      throw Error(src + ": the plan spans " + buf +
                  " units; guardspeed needs a span of at least 1e-300 (give the plan in larger units)");
    }
    if (far > Rational(kMaxOffsetRatio) * span) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.3g units from the origin but spans only %.3g", far.get_d(), span.get_d());
      throw Error(src + ": the plan lies " + buf +
                  " (at most 1e15 times its span; move it nearer the origin)");
    }
  }
  // A zero signed area with non-collinear vertices means the boundary crosses itself (a bow
  // tie); triangulate_polygon names the crossing edges, so keep the input orientation here.
  Polygon polygon;
  polygon.source = src;
  polygon.notes = std::move(raw.notes);
  polygon.sha256 = std::move(raw.sha256);
  polygon.name = std::move(raw.name);
  polygon.crs = std::move(raw.crs);
  polygon.units = std::move(raw.units);
  polygon.reversed = area < 0;
  if (polygon.reversed) std::reverse(ring.begin(), ring.end());
  polygon.vertices = std::move(ring);
  for (std::size_t k = 0; k < raw.holes.size(); ++k) {
    std::vector<Point> hole = std::move(raw.holes[k]);
    const int sign = check_ring(hole, src, "hole " + std::to_string(k + 1) + ": ", max_coordinate_bits);
    // Holes run clockwise (the floor lies to their left). A bow tie keeps its order: the
    // triangulation names the crossing.
    if (sign > 0) std::reverse(hole.begin(), hole.end());
    polygon.holes.push_back(std::move(hole));
    polygon.holes_reversed.push_back(sign > 0);
  }
  // Vertices that differ exactly but not as doubles (in any two rings): the report could not tell
  // them apart.
  {
    struct At {
      PointD p;
      int ring, index;
      const Point* exact;
    };
    std::vector<At> all;
    for (std::size_t i = 0; i < polygon.vertices.size(); ++i)
      all.push_back({to_double(polygon.vertices[i]), 0, static_cast<int>(i), &polygon.vertices[i]});
    for (std::size_t h = 0; h < polygon.holes.size(); ++h)
      for (std::size_t i = 0; i < polygon.holes[h].size(); ++i)
        all.push_back({to_double(polygon.holes[h][i]), static_cast<int>(h + 1), static_cast<int>(i), &polygon.holes[h][i]});
    std::sort(all.begin(), all.end(), [](const At& a, const At& b) {
      return a.p.x != b.p.x ? a.p.x < b.p.x : a.p.y != b.p.y ? a.p.y < b.p.y : a.ring != b.ring ? a.ring < b.ring : a.index < b.index;
    });
    const auto name = [&](const At& a) {
      const std::size_t size = a.ring == 0 ? polygon.vertices.size() : polygon.holes[a.ring - 1].size();
      const bool reversed = a.ring == 0 ? polygon.reversed : polygon.holes_reversed[a.ring - 1];
      const int input = reversed ? static_cast<int>(size) - 1 - a.index : a.index;
      return (a.ring == 0 ? std::string() : "hole " + std::to_string(a.ring) + " ") + "vertex " + std::to_string(input);
    };
    for (std::size_t k = 1; k < all.size(); ++k)
      if (all[k].p.x == all[k - 1].p.x && all[k].p.y == all[k - 1].p.y && *all[k].exact != *all[k - 1].exact) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", all[k].p.x, all[k].p.y);
        throw Error(src + ": " + name(all[k - 1]) + " and " + name(all[k]) + " differ but are the same point as doubles, " +
                    buf + ": a report could not tell them apart (move them apart)");
      }
  }
  // A plan spanning less than 2^-20 or more than 2^40: scaled exactly by 2^k to span [1, 2).
  const int e = floor_log2(span);
  if (e < kMinPlainSpanExponent || e > kMaxPlainSpanExponent) {
    polygon.frame_exponent = -e;
    scale_by_power_of_two(polygon.vertices, -e);
    for (auto& hole : polygon.holes) scale_by_power_of_two(hole, -e);
  }
  return polygon;
}

}  // namespace guardspeed
