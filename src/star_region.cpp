// The sole translation unit with exact geometric constructions (CGAL Epeck).
#include "star_region.h"

#include "cgal_exact.h"

#include <algorithm>

#include "exact_geometry.h"

namespace guardspeed {

namespace {

using K = CGAL::Epeck;
using P2 = K::Point_2;
using V2 = K::Vector_2;
using FT = K::FT;

using cgal::to_exact;
using cgal::to_rational;
P2 to_cgal(const Point& p) { return cgal::to_point(p); }

FT cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A direction from the apex O, kept as `sign * (target - O)` so that comparisons are
/// orientation predicates on input points.
struct Direction {
  P2 target;
  int sign;
};

int turn(const P2& o, const Direction& a, const Direction& b) {
  return a.sign * b.sign * static_cast<int>(CGAL::orientation(o, a.target, b.target));
}

V2 vec(const P2& o, const Direction& d) { return d.sign > 0 ? d.target - o : o - d.target; }

/// Removes repeated points and vertices in the middle of a straight run (cyclically).
std::vector<P2> clean_ring(std::vector<P2> ring) {
  bool changed = true;
  while (changed && ring.size() >= 2) {
    changed = false;
    std::vector<P2> out;
    for (std::size_t k = 0; k < ring.size(); ++k)
      if (ring[k] != ring[(k + 1) % ring.size()]) out.push_back(ring[k]);
    if (out.empty()) out.push_back(ring.front());
    changed |= out.size() != ring.size();
    ring.swap(out);
    if (ring.size() < 3) break;
    out.clear();
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const P2& a = ring[(k + ring.size() - 1) % ring.size()];
      const P2& b = ring[k];
      const P2& c = ring[(k + 1) % ring.size()];
      if (CGAL::collinear(a, b, c) && CGAL::collinear_are_ordered_along_line(a, b, c)) {
        changed = true;
        continue;
      }
      out.push_back(b);
    }
    ring.swap(out);
  }
  return ring;
}

FT twice_area(const std::vector<P2>& ring) {
  FT s = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const P2& a = ring[k];
    const P2& b = ring[(k + 1) % ring.size()];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return s;
}

std::vector<Point> to_exact(const std::vector<P2>& ring) {
  std::vector<Point> out;
  out.reserve(ring.size());
  for (const P2& p : ring) out.push_back(to_exact(p));
  return out;
}

/// Angular sweep of the cone at reflex vertex q[i] between the extensions of its edges.
std::vector<P2> star_region_ring(const std::vector<P2>& q, int i) {
  const int m = static_cast<int>(q.size());
  const P2& o = q[i];
  const Direction start{q[(i + m - 1) % m], -1};  // extension of e-: away from prev
  const Direction end{q[(i + 1) % m], -1};        // extension of e+: away from next
  std::vector<Direction> inner;
  for (int j = 0; j < m; ++j) {
    if (j == i) continue;
    const Direction d{q[j], +1};
    if (turn(o, start, d) > 0 && turn(o, d, end) > 0) inner.push_back(d);
  }
  std::sort(inner.begin(), inner.end(),
            [&](const Direction& a, const Direction& b) { return turn(o, a, b) > 0; });
  std::vector<Direction> rays{start};
  for (const Direction& d : inner)
    if (turn(o, rays.back(), d) != 0) rays.push_back(d);
  rays.push_back(end);

  std::vector<P2> ring{o};
  for (std::size_t r = 0; r + 1 < rays.size(); ++r) {
    const V2 da = vec(o, rays[r]), db = vec(o, rays[r + 1]);
    const V2 mid = da + db;  // strictly between: the cone is narrower than pi
    int nearest = -1;
    FT best_t = 0;
    for (int j = 0; j < m; ++j) {
      const int j1 = (j + 1) % m;
      if (j == i || j1 == i) continue;
      const V2 e = q[j1] - q[j];
      const FT den = cross(mid, e);
      if (CGAL::is_zero(den)) continue;
      const V2 w = q[j] - o;
      const FT t = cross(w, e) / den;
      if (!CGAL::is_positive(t)) continue;
      const FT u = cross(w, mid) / den;
      if (CGAL::is_negative(u) || u > 1) continue;
      if (nearest < 0 || t < best_t) {
        nearest = j;
        best_t = t;
      }
    }
    // A closed polygon always blocks a ray from inside it.
    const P2& a = q[nearest];
    const V2 e = q[(nearest + 1) % m] - a;
    const V2 w = a - o;
    ring.push_back(o + da * (cross(w, e) / cross(da, e)));
    ring.push_back(o + db * (cross(w, e) / cross(db, e)));
  }
  return clean_ring(std::move(ring));
}

std::vector<P2> kernel_ring(const std::vector<P2>& q) {
  FT xmin = q[0].x(), xmax = xmin, ymin = q[0].y(), ymax = ymin;
  for (const P2& p : q) {
    xmin = CGAL::min(xmin, p.x());
    xmax = CGAL::max(xmax, p.x());
    ymin = CGAL::min(ymin, p.y());
    ymax = CGAL::max(ymax, p.y());
  }
  std::vector<P2> poly{{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}};
  const std::size_t m = q.size();
  for (std::size_t j = 0; j < m && !poly.empty(); ++j) {
    const P2& a = q[j];
    const P2& b = q[(j + 1) % m];
    std::vector<P2> out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const P2& p = poly[k];
      const P2& r = poly[(k + 1) % poly.size()];
      const auto op = CGAL::orientation(a, b, p), orr = CGAL::orientation(a, b, r);
      if (op != CGAL::RIGHT_TURN) out.push_back(p);
      if ((op == CGAL::LEFT_TURN && orr == CGAL::RIGHT_TURN) ||
          (op == CGAL::RIGHT_TURN && orr == CGAL::LEFT_TURN)) {
        const V2 ab = b - a;
        const FT fp = cross(ab, p - a), fr = cross(ab, r - a);
        out.push_back(p + (r - p) * (fp / (fp - fr)));
      }
    }
    poly = out.size() >= 1 ? clean_ring(std::move(out)) : std::move(out);
  }
  return poly;
}

std::vector<P2> to_cgal_cycle(const std::vector<Point>& points, const std::vector<int>& cycle) {
  std::vector<P2> q;
  q.reserve(cycle.size());
  for (int v : cycle) q.push_back(to_cgal(points[v]));
  return q;
}

bool is_reflex(const std::vector<P2>& q, int i) {
  const int m = static_cast<int>(q.size());
  return CGAL::orientation(q[(i + m - 1) % m], q[i], q[(i + 1) % m]) == CGAL::RIGHT_TURN;
}

StarRegion make_star_region(const std::vector<P2>& q, const std::vector<int>& cycle, int i) {
  const std::vector<P2> ring = star_region_ring(q, i);
  StarRegion s;
  s.reflex = cycle[i];
  s.boundary = to_exact(ring);
  s.area = to_rational(twice_area(ring)) / 2;
  return s;
}

}  // namespace

StarRegion star_region(const std::vector<Point>& points, const std::vector<int>& cycle, int i) {
  return make_star_region(to_cgal_cycle(points, cycle), cycle, i);
}

PieceGeometry analyse_piece(const std::vector<Point>& points, const std::vector<int>& cycle) {
  const std::vector<P2> q = to_cgal_cycle(points, cycle);
  const int m = static_cast<int>(q.size());
  PieceGeometry g;
  for (int i = 0; i < m; ++i) {
    if (!is_reflex(q, i)) continue;
    g.reflex.push_back(cycle[i]);
    g.star_regions.push_back(make_star_region(q, cycle, i));
  }
  const std::vector<P2> kernel = g.reflex.empty() ? clean_ring(q) : kernel_ring(q);
  g.kernel = to_exact(kernel);
  g.kernel_area = kernel.size() >= 3 ? Rational(to_rational(twice_area(kernel)) / 2) : Rational(0);
  return g;
}

Point convex_centroid(const std::vector<Point>& convex) {
  Rational a2 = twice_signed_area(convex);
  if (a2 == 0) {
    Rational sx = 0, sy = 0;
    for (const Point& p : convex) {
      sx += p.x;
      sy += p.y;
    }
    const Rational k(static_cast<long>(convex.size()));
    return {sx / k, sy / k};
  }
  Rational cx = 0, cy = 0;
  for (std::size_t k = 0; k < convex.size(); ++k) {
    const Point& p = convex[k];
    const Point& r = convex[(k + 1) % convex.size()];
    const Rational c = p.x * r.y - r.x * p.y;
    cx += (p.x + r.x) * c;
    cy += (p.y + r.y) * c;
  }
  return {cx / (3 * a2), cy / (3 * a2)};
}

}  // namespace guardspeed
