#include "geometry/exact_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>

namespace guardspeed {

namespace {

int sign(const Rational& v) { return sgn(v); }

Rational cross(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by) {
  return ax * by - ay * bx;
}

/// Parameter t of point x on the line p + t (q - p); x must lie on that line.
Rational parameter_on(const Point& p, const Point& q, const Point& x) {
  Rational dx = q.x - p.x, dy = q.y - p.y;
  return ((x.x - p.x) * dx + (x.y - p.y) * dy) / (dx * dx + dy * dy);
}

/// The exact sign of (b - a) x (c - a) in integers: with every coordinate n/d (d > 0), each
/// difference is (n1 d2 - n2 d1) / (d1 d2), so the sign is that of N1 D2 - N2 D1 for the two
/// products N1/D1, N2/D2. No gcd, no canonicalisation, and scratch integers reused per thread,
/// so it allocates only while they grow.
int exact_orientation(const Point& a, const Point& b, const Point& c) {
  thread_local mpz_class ux, uy, vx, vy, dux, duy, dvx, dvy, t;
  const auto diff = [](mpz_class& num, mpz_class& den, const Rational& p, const Rational& q) {  // p - q
    mpz_mul(num.get_mpz_t(), p.get_num_mpz_t(), q.get_den_mpz_t());
    mpz_submul(num.get_mpz_t(), q.get_num_mpz_t(), p.get_den_mpz_t());
    mpz_mul(den.get_mpz_t(), p.get_den_mpz_t(), q.get_den_mpz_t());
  };
  diff(ux, dux, b.x, a.x);
  diff(uy, duy, b.y, a.y);
  diff(vx, dvx, c.x, a.x);
  diff(vy, dvy, c.y, a.y);
  // ux/dux * vy/dvy - uy/duy * vx/dvx: compare ux vy duy dvx with uy vx dux dvy.
  mpz_mul(ux.get_mpz_t(), ux.get_mpz_t(), vy.get_mpz_t());
  mpz_mul(ux.get_mpz_t(), ux.get_mpz_t(), duy.get_mpz_t());
  mpz_mul(ux.get_mpz_t(), ux.get_mpz_t(), dvx.get_mpz_t());
  mpz_mul(t.get_mpz_t(), uy.get_mpz_t(), vx.get_mpz_t());
  mpz_mul(t.get_mpz_t(), t.get_mpz_t(), dux.get_mpz_t());
  mpz_mul(t.get_mpz_t(), t.get_mpz_t(), dvy.get_mpz_t());
  const int cmp = mpz_cmp(ux.get_mpz_t(), t.get_mpz_t());
  return cmp > 0 ? 1 : cmp < 0 ? -1 : 0;
}

}  // namespace

int orientation_filter(const PointD& a, const PointD& b, const PointD& c) {
  const double m = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y),
                             std::fabs(c.x), std::fabs(c.y)});
  if (!(m > 1e-100 && m < 1e100)) return 2;
  const double det = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double bound = 128 * 0x1p-52 * m * m;
  return det > bound ? 1 : det < -bound ? -1 : 2;
}

int dot_sign_filter(const PointD& a, const PointD& b, const PointD& c) {
  const double m = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y),
                             std::fabs(c.x), std::fabs(c.y)});
  if (!(m > 1e-100 && m < 1e100)) return 2;
  const double dot = (b.x - a.x) * (c.x - a.x) + (b.y - a.y) * (c.y - a.y);
  const double bound = 128 * 0x1p-52 * m * m;
  return dot > bound ? 1 : dot < -bound ? -1 : 2;
}

int orientation(const Point& a, const Point& b, const Point& c) {
  // Floating-point filter. Each coordinate's double differs from it by at most 2^-52 of its
  // magnitude (GMP truncates); with M the largest magnitude, the computed determinant is within
  // 48 * 2^-52 * M^2 of the true one (first-order bound; 128 leaves ample margin). Outside the
  // normal range, or when the bound is not cleared, decide exactly.
  const double ax = to_double(a.x), ay = to_double(a.y), bx = to_double(b.x), by = to_double(b.y);
  const double cx = to_double(c.x), cy = to_double(c.y);
  const double m = std::max({std::fabs(ax), std::fabs(ay), std::fabs(bx), std::fabs(by),
                             std::fabs(cx), std::fabs(cy)});
  if (m > 1e-100 && m < 1e100) {
    const double det = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    const double bound = 128 * 0x1p-52 * m * m;
    if (det > bound) return 1;
    if (det < -bound) return -1;
  }
  return exact_orientation(a, b, c);
}

namespace {

/// area_sign with the ring's doubles given.
int area_sign_cached(const std::vector<Point>& ring, const std::vector<PointD>& ringd) {
  // Filter as in orientation(): each term x_i y_{i+1} - x_{i+1} y_i is within 8 * 2^-52 * M^2
  // of its true value, and summing n terms adds at most n * 2^-52 * (sum of |terms|).
  const std::size_t n = ring.size();
  double sum = 0, magnitude = 0, m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = ringd[i].x, ay = ringd[i].y;
    const double bx = ringd[(i + 1) % n].x, by = ringd[(i + 1) % n].y;
    const double term = ax * by - ay * bx;
    sum += term;
    magnitude += std::fabs(ax * by) + std::fabs(ay * bx);
    m = std::max({m, std::fabs(ax), std::fabs(ay)});
  }
  if (m > 1e-100 && m < 1e100) {
    const double bound = 4 * (static_cast<double>(n) + 16) * 0x1p-52 * (magnitude + m * m);
    if (sum > bound) return 1;
    if (sum < -bound) return -1;
  }
  return sign(twice_signed_area(ring));
}

}  // namespace

int area_sign(const std::vector<Point>& ring) {
  std::vector<PointD> ringd;
  ringd.reserve(ring.size());
  for (const Point& v : ring) ringd.push_back(to_double(v));
  return area_sign_cached(ring, ringd);
}

Rational twice_signed_area(const std::vector<Point>& ring) {
  Rational s = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % n];
    s += a.x * b.y - a.y * b.x;
  }
  return s;
}

Rational twice_signed_area(const std::vector<Point>& pts, const std::vector<int>& cycle) {
  Rational s = 0;
  const std::size_t n = cycle.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = pts[cycle[i]];
    const Point& b = pts[cycle[(i + 1) % n]];
    s += a.x * b.y - a.y * b.x;
  }
  return s;
}

PointD frame_double(const Point& p, const Point& origin) {
  return {to_double(Rational(p.x - origin.x)), to_double(Rational(p.y - origin.y))};
}

namespace {

/// p in the closed box of a and b (for p on their line: on the closed segment).
bool in_box(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

}  // namespace

bool on_segment(const Point& a, const Point& b, const Point& p) { return orientation(a, b, p) == 0 && in_box(a, b, p); }

bool on_segment(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& p, const PointD& pd) {
  return orientation(a, ad, b, bd, p, pd) == 0 && in_box(a, b, p);
}

bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  return segments_intersect(a, to_double(a), b, to_double(b), c, to_double(c), d, to_double(d));
}

bool segments_intersect(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& c,
                        const PointD& cd, const Point& d, const PointD& dd) {
  // Boxes apart by more than the doubles' error (each within 2^-52 of the largest magnitude, in
  // the normal range) cannot meet.
  const double m = std::max({std::fabs(ad.x), std::fabs(ad.y), std::fabs(bd.x), std::fabs(bd.y), std::fabs(cd.x),
                             std::fabs(cd.y), std::fabs(dd.x), std::fabs(dd.y)});
  const double tol = 0x1p-50 * m;
  if (m > 1e-100 && m < 1e100 && (std::max(ad.x, bd.x) + tol < std::min(cd.x, dd.x) ||
                           std::max(cd.x, dd.x) + tol < std::min(ad.x, bd.x) ||
                           std::max(ad.y, bd.y) + tol < std::min(cd.y, dd.y) ||
                           std::max(cd.y, dd.y) + tol < std::min(ad.y, bd.y)))
    return false;
  const int o1 = orientation(a, ad, b, bd, c, cd), o2 = orientation(a, ad, b, bd, d, dd);
  if (o1 * o2 > 0) return false;
  const int o3 = orientation(c, cd, d, dd, a, ad), o4 = orientation(c, cd, d, dd, b, bd);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && in_box(a, b, c)) || (o2 == 0 && in_box(a, b, d)) || (o3 == 0 && in_box(c, d, a)) ||
         (o4 == 0 && in_box(c, d, b));
}

int locate_in_polygon(const std::vector<Point>& ring, const Point& p) {
  const std::size_t n = ring.size();
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = ring[i];
    const Point& b = ring[(i + 1) % n];
    if (on_segment(a, b, p)) return 0;
    // Half-open rule on y: count edges that straddle the horizontal line through p.
    if ((a.y > p.y) != (b.y > p.y)) {
      // x-coordinate of the crossing compared with p.x, without division.
      const int o = orientation(a, b, p);
      const bool upward = b.y > a.y;
      if ((upward && o > 0) || (!upward && o < 0)) inside = !inside;
    }
  }
  return inside ? 1 : -1;
}

namespace {

/// segment_in_polygon decided by certified floating-point orientations alone: -1 when the
/// segment properly crosses an edge (it leaves the polygon there), 2 when it meets no edge at
/// all, 0 when a contact (touching, collinear, or undecided) needs the exact test.
int segment_in_polygon_filtered(const std::vector<PointD>& ring, const PointD& pd, const PointD& qd) {
  const std::size_t n = ring.size();
  // Edges whose box is clear of the segment's by more than the doubles' error (2^-52 of the
  // largest magnitude each; in the normal range) cannot touch it: skipped without orientations.
  double m = std::max({std::fabs(pd.x), std::fabs(pd.y), std::fabs(qd.x), std::fabs(qd.y)});
  for (const PointD& v : ring) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
  const bool boxes = m > 1e-100 && m < 1e100;
  const double tol = 0x1p-50 * m;
  const double x0 = std::min(pd.x, qd.x) - tol, x1 = std::max(pd.x, qd.x) + tol;
  const double y0 = std::min(pd.y, qd.y) - tol, y1 = std::max(pd.y, qd.y) + tol;
  PointD a = ring[n - 1];
  for (std::size_t i = 0; i < n; ++i) {
    const PointD& b = ring[i];
    if (boxes && ((a.x < x0 && b.x < x0) || (a.x > x1 && b.x > x1) || (a.y < y0 && b.y < y0) ||
                  (a.y > y1 && b.y > y1))) {
      a = b;
      continue;
    }
    const int o1 = orientation_filter(pd, qd, a), o2 = orientation_filter(pd, qd, b);
    if (o1 == 2 || o2 == 2 || o1 == 0 || o2 == 0) return 0;
    if (o1 != o2) {  // the edge's line meets the segment's line between a and b
      const int o3 = orientation_filter(a, b, pd), o4 = orientation_filter(a, b, qd);
      if (o3 == 2 || o4 == 2 || o3 == 0 || o4 == 0) return 0;
      if (o3 != o4) return -1;  // a proper crossing: the segment leaves the polygon there
    }
    a = b;
  }
  return 2;  // no contact with the boundary at all
}

/// x > y for rationals with doubles xd, yd (GMP-truncated), deciding in floating point when it can.
bool greater(const Rational& x, double xd, const Rational& y, double yd) {
  const double tol = 0x1p-50 * std::max(std::fabs(xd), std::fabs(yd));
  if (xd > yd + tol) return true;
  if (xd < yd - tol) return false;
  return x > y;
}

/// locate_in_polygon with the ring's doubles given: filters first, exact where they cannot decide.
int locate_cached(const std::vector<Point>& ring, const std::vector<PointD>& ringd, const Point& p,
                  const PointD& pd) {
  const std::size_t n = ring.size();
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Point &a = ring[i], &b = ring[j];
    const PointD &ad = ringd[i], &bd = ringd[j];
    const bool a_above = greater(a.y, ad.y, p.y, pd.y), b_above = greater(b.y, bd.y, p.y, pd.y);
    // An edge wholly above or wholly below p's horizontal neither holds p nor crosses its ray:
    // no orientation needed (most edges, and often the collinear ones the filter cannot settle).
    if (a_above == b_above && (a_above || (greater(p.y, pd.y, a.y, ad.y) && greater(p.y, pd.y, b.y, bd.y)))) continue;
    int o = orientation_filter(ad, bd, pd);
    if (o == 2) o = exact_orientation(a, b, p);
    if (o == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
        p.y <= std::max(a.y, b.y))
      return 0;
    if (a_above != b_above) {
      const bool upward = b_above;  // b above the line through p, a not
      if ((upward && o > 0) || (!upward && o < 0)) inside = !inside;
    }
  }
  return inside ? 1 : -1;
}

/// orientation(a, b, c) with the doubles given: the filter, exact only where it cannot decide.
int orient_cached(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& c, const PointD& cd) {
  const int o = orientation_filter(ad, bd, cd);
  if (o != 2) return o;
  // Two of the points the same (a segment's end against itself, the commonest case the filter
  // leaves open): 0, from an equality test instead of the exact determinant.
  const auto same = [](const Point& p, const PointD& pd, const Point& q, const PointD& qd) {
    return pd.x == qd.x && pd.y == qd.y && p == q;
  };
  if (same(c, cd, a, ad) || same(c, cd, b, bd) || same(a, ad, b, bd)) return 0;
  return exact_orientation(a, b, c);
}

}  // namespace

int orientation(const Point& a, const PointD& ad, const Point& b, const PointD& bd, const Point& c, const PointD& cd) {
  return orient_cached(a, ad, b, bd, c, cd);
}

namespace {

/// The index of the ring vertex equal to x, or -1 (equal points have equal doubles).
int vertex_at(const std::vector<Point>& ring, const std::vector<PointD>& ringd, const Point& x, const PointD& xd) {
  for (std::size_t v = 0; v < ring.size(); ++v)
    if (ringd[v].x == xd.x && ringd[v].y == xd.y && ring[v] == x) return static_cast<int>(v);
  return -1;
}

constexpr int kSignNotYet = 2;

/// The ring's orientation for segment_contacts, or 0 when the contact tests do not apply: fewer
/// than 3 vertices, zero area, or a repeated vertex (equal points have equal doubles; a double
/// tie between distinct points is treated the same, conservatively).
int contact_sign(const std::vector<Point>& ring, const std::vector<PointD>& ringd) {
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  for (std::size_t k = 0; k < n; ++k)
    if (ringd[k].x == ringd[(k + 1) % n].x && ringd[k].y == ringd[(k + 1) % n].y) return 0;
  return area_sign_cached(ring, ringd);
}

/// segment_in_polygon for a segment that touches the boundary only where the commonest
/// contacts are: an end at a vertex, entering the polygon strictly inside its angle, or an end
/// inside an edge, reaching it from the inner side. Exact orientations, no constructions.
/// 1 inside, 0 not, 2 when another kind of contact (through a vertex, along an edge) needs the
/// full exact test, 3 when nothing touches at all (inside exactly when p is).
/// `s` is contact_sign(ring, ringd).
int segment_contacts(const std::vector<Point>& ring, const std::vector<PointD>& ringd, int s, const Point& p,
                     const PointD& pd, const Point& q, const PointD& qd) {
  const int n = static_cast<int>(ring.size());
  if (s == 0) return 2;  // not a proper ring (see contact_sign): the full test
  const auto orient = [&](int a, const Point& c, const PointD& cd, int b) {  // orientation(ring[a], ring[b], c)
    return s * orient_cached(ring[a], ringd[a], ring[b], ringd[b], c, cd);
  };
  // Does the segment leave end vertex v strictly into the polygon, toward t? In the frame where
  // the ring turns counter-clockwise (orientations times s): inside the interior angle at a
  // convex or straight vertex, outside the exterior angle at a reflex one.
  const auto enters = [&](int v, const Point& t, const PointD& td) {
    const int prev = (v + n - 1) % n, next = (v + 1) % n;
    const int on = orient(v, t, td, next), op = orient(v, t, td, prev);
    if (on == 0 || op == 0) return 2;  // along an edge at v
    const int turn = orient(prev, ring[next], ringd[next], v);
    if (turn >= 0) return on > 0 && op < 0 ? 1 : 0;
    return op > 0 && on < 0 ? 0 : 1;
  };
  const int pv = vertex_at(ring, ringd, p, pd), qv = vertex_at(ring, ringd, q, qd);
  bool anchored = false;  // an end touches the boundary and enters from the inner side
  for (const auto& [v, t, td] : {std::tuple{pv, &q, &qd}, std::tuple{qv, &p, &pd}}) {
    if (v < 0) continue;
    const int e = enters(v, *t, *td);
    if (e != 1) return e;
    anchored = true;
  }
  const auto between = [](const Point& a, const Point& b, const Point& x) {  // x on line ab, strictly inside [a, b]?
    if (a.x != b.x) return (a.x < x.x && x.x < b.x) || (b.x < x.x && x.x < a.x);
    return (a.y < x.y && x.y < b.y) || (b.y < x.y && x.y < a.y);
  };
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    if ((pv >= 0 && (k == pv || l == pv)) || (qv >= 0 && (k == qv || l == qv))) continue;  // meet only at the end
    const int o1 = orient_cached(p, pd, q, qd, ring[k], ringd[k]), o2 = orient_cached(p, pd, q, qd, ring[l], ringd[l]);
    if (o1 == o2 && o1 != 0) continue;  // the edge is on one side of the segment's line
    if (o1 == 0 || o2 == 0) {
      if (o1 == 0 && o2 == 0) return 2;  // the edge is along the segment's line
      // A vertex on the segment's line (not an end): through the segment -> full test; beyond it,
      // the edge misses the segment.
      if (between(p, q, o1 == 0 ? ring[k] : ring[l])) return 2;
      continue;
    }
    const int o3 = orient(k, p, pd, l), o4 = orient(k, q, qd, l);
    if (o3 * o4 > 0) continue;   // the segment is on one side of the edge's line
    if (o3 * o4 < 0) return 0;   // a proper crossing: it leaves the polygon there
    // One end lies inside this edge (o1, o2 differ, so the lines differ): the segment must reach
    // it from the inner side.
    if ((o3 == 0 ? o4 : o3) < 0) return 0;
    anchored = true;
  }
  return anchored ? 1 : 3;
}

/// segment_in_polygon for any contact, on a proper ring (`s` = contact_sign, not 0), by exact
/// orientations alone. Walking from p to q, the segment changes sides only where it meets the
/// boundary, so it lies in the closed polygon exactly when p does, no edge crosses it properly,
/// and at every other contact the open piece that follows starts inside: at a vertex v on
/// [p, q), the direction d = q - p lies in the closed interior angle at v; where p lies inside
/// an edge, d points to the edge's inner side or along it. (The pieces before each contact were
/// settled by the contact before; the contacts are on the boundary.) Because v lies on the line
/// pq, the sign of (w - v) x d for a neighbour w is that of orientation(p, q, w) flipped, and
/// (v - u) x d that of orientation(p, q, u): the sides of the ring's vertices against the line
/// settle every direction, and nothing is constructed.
bool segment_inside_predicates(const std::vector<Point>& ring, const std::vector<PointD>& ringd, int s,
                               const Point& p, const PointD& pd, const Point& q, const PointD& qd) {
  if (locate_cached(ring, ringd, p, pd) < 0) return false;
  const int n = static_cast<int>(ring.size());
  thread_local std::vector<int> side;  // s * orientation(p, q, ring[k])
  side.resize(n);
  for (int k = 0; k < n; ++k) side[k] = s * orient_cached(p, pd, q, qd, ring[k], ringd[k]);
  // The closed interior angle at v (neighbours u, w; turn = s * orientation(u, v, w)) holds d,
  // with su, sw the sides of u and w: both half-planes at a convex or straight vertex, either at
  // a reflex one.
  const auto in_angle = [](int turn, int su, int sw) { return turn >= 0 ? (su >= 0 && sw <= 0) : (su >= 0 || sw <= 0); };
  const auto on_closed_segment = [&](const Point& x) {  // x on the line pq: between p and q?
    if (p.x != q.x) return std::min(p.x, q.x) <= x.x && x.x <= std::max(p.x, q.x);
    return std::min(p.y, q.y) <= x.y && x.y <= std::max(p.y, q.y);
  };
  for (int k = 0; k < n; ++k) {
    const int l = (k + 1) % n;
    // A vertex on [p, q): the segment leaves it into the angle.
    if (side[k] == 0 && on_closed_segment(ring[k]) && ring[k] != q) {
      const int u = (k + n - 1) % n;
      const int turn = s * orient_cached(ring[u], ringd[u], ring[k], ringd[k], ring[l], ringd[l]);
      if (!in_angle(turn, side[u], side[l])) return false;
    }
    if (side[k] * side[l] >= 0) continue;  // the edge does not cross the line between its ends
    const int o3 = s * orient_cached(ring[k], ringd[k], ring[l], ringd[l], p, pd);
    const int o4 = s * orient_cached(ring[k], ringd[k], ring[l], ringd[l], q, qd);
    if (o3 * o4 < 0) return false;  // a proper crossing: the segment leaves the polygon there
    // p inside this edge: d x (b - a) has the sign of side[l] here, and the inner side needs
    // (b - a) x d >= 0.
    if (o3 == 0 && side[l] > 0) return false;
  }
  return true;
}

/// segment_in_polygon with the ring's doubles given, and its contact_sign `s`, or kSignNotYet
/// to work it out only if the contact tests are reached.
bool segment_inside_cached(const std::vector<Point>& ring, const std::vector<PointD>& ringd, int s, const Point& p,
                           const PointD& pd, const Point& q, const PointD& qd) {
  const auto locate = [&](const Point& x, const PointD& xd) { return locate_cached(ring, ringd, x, xd); };
  if (p == q) return locate(p, pd) >= 0;
  const int f = segment_in_polygon_filtered(ringd, pd, qd);
  if (f == -1) return false;
  if (f == 2) return locate(p, pd) > 0;
  if (s == kSignNotYet) s = contact_sign(ring, ringd);
  const int c = segment_contacts(ring, ringd, s, p, pd, q, qd);
  if (c == 0 || c == 1) return c == 1;
  if (c == 3) return locate(p, pd) > 0;
  if (s != 0) return segment_inside_predicates(ring, ringd, s, p, pd, q, qd);
  // Not a proper ring (a repeated vertex, zero area): the full exact test, with the cached doubles in every orientation filter.
  if (locate(p, pd) < 0 || locate(q, qd) < 0) return false;
  const auto orient = orient_cached;
  std::vector<Rational> ts{Rational(0), Rational(1)};
  const std::size_t n = ring.size();
  const Rational dx = q.x - p.x, dy = q.y - p.y;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Point &a = ring[i], &b = ring[j];
    const int oa = orient(p, pd, q, qd, a, ringd[i]), ob = orient(p, pd, q, qd, b, ringd[j]);
    if (oa == 0 && ob == 0) {
      for (const Point* x : {&a, &b}) {
        Rational t = parameter_on(p, q, *x);
        if (t > 0 && t < 1) ts.push_back(t);
      }
      continue;
    }
    if (oa * ob > 0) continue;
    const int oc = orient(a, ringd[i], b, ringd[j], p, pd), od = orient(a, ringd[i], b, ringd[j], q, qd);
    if (oc * od > 0) continue;
    const Rational ex = b.x - a.x, ey = b.y - a.y;
    const Rational den = cross(dx, dy, ex, ey);
    if (den == 0) continue;
    const Rational t = cross(a.x - p.x, a.y - p.y, ex, ey) / den;
    if (t > 0 && t < 1) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const Rational tm = (ts[k] + ts[k + 1]) / 2;
    const Point m{p.x + tm * dx, p.y + tm * dy};
    if (locate(m, to_double(m)) < 0) return false;
  }
  return true;
}

}  // namespace

int locate_in_polygon(const std::vector<Point>& ring, const std::vector<PointD>& ring_d, const Point& p,
                      const PointD& pd) {
  return locate_cached(ring, ring_d, p, pd);
}

bool segment_in_polygon(const std::vector<Point>& ring, const Point& p, const Point& q) {
  std::vector<PointD> ring_d;
  ring_d.reserve(ring.size());
  for (const Point& v : ring) ring_d.push_back(to_double(v));
  return segment_inside_cached(ring, ring_d, kSignNotYet, p, to_double(p), q, to_double(q));
}

Point nearest_on_segment(const Point& a, const Point& b, const Point& x) {
  const Rational dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  if (len2 == 0) return a;
  const Rational dot = (x.x - a.x) * dx + (x.y - a.y) * dy;  // t = dot / len2, divided only inside
  if (dot <= 0) return a;
  if (dot >= len2) return b;
  const Rational t = dot / len2;
  return Point{a.x + t * dx, a.y + t * dy};
}

Rational squared_distance_to_segment(const Point& a, const Point& b, const Point& x) {
  const Rational dx = b.x - a.x, dy = b.y - a.y, ux = x.x - a.x, uy = x.y - a.y;
  const Rational len2 = dx * dx + dy * dy, dot = ux * dx + uy * dy;
  if (len2 == 0 || dot <= 0) return ux * ux + uy * uy;
  if (dot >= len2) {
    const Rational vx = x.x - b.x, vy = x.y - b.y;
    return vx * vx + vy * vy;
  }
  const Rational c = ux * dy - uy * dx;  // the foot lies inside: |cross|^2 / |b - a|^2, no foot built
  return c * c / len2;
}

double segment_length(const Point& a, const PointD& ad, const Point& b, const PointD& bd) {
  const double dx = bd.x - ad.x, dy = bd.y - ad.y, len = std::hypot(dx, dy);
  const double err = 0x1p-51 * (std::fabs(ad.x) + std::fabs(bd.x) + std::fabs(ad.y) + std::fabs(bd.y));
  if (std::isfinite(len) && err <= 0x1p-40 * len) return len;
  return std::hypot(to_double(Rational(b.x - a.x)), to_double(Rational(b.y - a.y)));
}

double segment_length_up(const Point& a, const Point& b) {
  const Rational dx = b.x - a.x, dy = b.y - a.y;
  const Rational squared = dx * dx + dy * dy;
  if (squared == 0) return 0;
  double s = std::sqrt(squared.get_d());  // get_d truncates and sqrt rounds: a few ulps off
  const auto below = [&](double v) {
    const Rational r(v);
    return r * r < squared;
  };
  for (int step = 0; step < 8 && below(s); ++step) s = std::nextafter(s, HUGE_VAL);
  while (below(s)) s = s > 0 ? 2 * s : 0x1p-1022;  // (the square underflowed: never in a plan's frame)
  return s;
}

double path_length_up(const std::vector<Point>& points) {
  double total = 0;
  for (std::size_t i = 1; i < points.size(); ++i) total = add_up(total, segment_length_up(points[i - 1], points[i]));
  return total;
}

namespace {

/// floor(sqrt(q) * 2^k) / 2^k and that plus 2^-k: rationals around sqrt(q) (q >= 0).
std::pair<Rational, Rational> root_bounds(const Rational& q, unsigned long k) {
  mpz_class scaled;
  mpz_class num = q.get_num(), den = q.get_den();
  mpz_mul_2exp(num.get_mpz_t(), num.get_mpz_t(), 2 * k);
  mpz_tdiv_q(scaled.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
  mpz_class root;
  mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
  Rational lo(root), hi(root + 1);
  mpq_div_2exp(lo.get_mpq_t(), lo.get_mpq_t(), k);
  mpq_div_2exp(hi.get_mpq_t(), hi.get_mpq_t(), k);
  return {lo, hi};
}

}  // namespace

PathLengthBounds::PathLengthBounds(const std::vector<Point>& points) : upper_(path_length_up(points)) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Rational dx = points[i].x - points[i - 1].x, dy = points[i].y - points[i - 1].y;
    squares_.push_back(dx * dx + dy * dy);
  }
  if (squares_.size() < 2) return;
  // k bits below the unit of the largest leg's magnitude: 2^-200 relative, about.
  long top = 0;
  for (const Rational& q : squares_)
    top = std::max(top, static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
                            static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2)));
  const unsigned long k = static_cast<unsigned long>(std::max(0L, 200 - top / 2));
  for (const Rational& q : squares_) {
    const auto [a, b] = root_bounds(q, k);
    lo_ += a, hi_ += b;
  }
}

int PathLengthBounds::length_at_most(const Rational& bound) const {
  if (bound < 0) return 0;
  if (squares_.size() == 1) return squares_[0] <= bound * bound ? 1 : 0;
  if (hi_ <= bound) return 1;
  if (lo_ > bound) return 0;
  return -1;
}

double PathLengthBounds::least_ratio_bound(double r) const {
  if (squares_.empty()) return 0;
  const double start = div_up(upper_, r);
  const Rational radius(r);
  double q = start;
  // `start` is a bound (a few ulps high at most): step down while the next double down is one too.
  for (int step = 0; step < 16 && q > 0; ++step) {
    const double lower = std::nextafter(q, 0.0);
    if (length_at_most(Rational(lower) * radius) != 1) break;
    q = lower;
  }
  return q;
}

double least_ratio_bound(const std::vector<Point>& points, double r) {
  return PathLengthBounds(points).least_ratio_bound(r);
}

double add_up(double a, double b) {
  const double s = a + b;
  // TwoSum: s + e == a + b exactly.
  const double bb = s - a;
  const double e = (a - (s - bb)) + (b - bb);
  return e > 0 ? std::nextafter(s, HUGE_VAL) : s;
}

double mul_up(double a, double b) {
  const double p = a * b;
  return std::fma(a, b, -p) > 0 ? std::nextafter(p, HUGE_VAL) : p;  // the fma is the exact error
}

double div_up(double a, double b) {
  const double q = a / b;
  return std::fma(-q, b, a) > 0 ? std::nextafter(q, HUGE_VAL) : q;  // a - q b, exact
}

double nearest_double(const Rational& q) {
  const double t = q.get_d();  // truncated toward zero
  if (!std::isfinite(t) || Rational(t) == q) return t;
  const double away = std::nextafter(t, q > 0 ? HUGE_VAL : -HUGE_VAL);
  if (!std::isfinite(away)) return t;
  // Compare |q - t| with |away - q| exactly: q against the midpoint.
  const Rational mid = (Rational(t) + Rational(away)) / 2;
  const int c = cmp(abs(Rational(q)), abs(mid));
  if (c < 0) return t;
  if (c > 0) return away;
  std::int64_t bits = 0;  // a tie: the even one
  std::memcpy(&bits, &t, sizeof bits);
  return (bits & 1) ? away : t;
}

PointD nearest_double(const Point& p) { return {nearest_double(p.x), nearest_double(p.y)}; }

double distance(const PointD& a, const PointD& b) { return std::hypot(a.x - b.x, a.y - b.y); }

double distance_to_segment(const PointD& a, const PointD& b, const PointD& x) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((x.x - a.x) * dx + (x.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x.x - (a.x + t * dx), x.y - (a.y + t * dy));
}

FilteredRing::FilteredRing(std::vector<Point> ring) : ring_(std::move(ring)) {
  ring_d_.reserve(ring_.size());
  for (const Point& v : ring_) ring_d_.push_back(to_double(v));
  sign_ = contact_sign(ring_, ring_d_);
}

int FilteredRing::locate(const Point& p, const PointD& pd) const { return locate_cached(ring_, ring_d_, p, pd); }

bool FilteredRing::contains_segment(const Point& p, const PointD& pd, const Point& q, const PointD& qd) const {
  return segment_inside_cached(ring_, ring_d_, sign_, p, pd, q, qd);
}

BoxD bounding_box(const std::vector<Point>& ring) {
  BoxD b{1e300, 1e300, -1e300, -1e300};
  for (const Point& p : ring) {
    const double x = to_double(p.x), y = to_double(p.y);
    b.x0 = std::min(b.x0, x);
    b.y0 = std::min(b.y0, y);
    b.x1 = std::max(b.x1, x);
    b.y1 = std::max(b.y1, y);
  }
  return b;
}

std::vector<Point> cycle_points(const std::vector<Point>& pts, const std::vector<int>& cycle) {
  std::vector<Point> out;
  out.reserve(cycle.size());
  for (int i : cycle) out.push_back(pts[i]);
  return out;
}

bool segment_avoids_interior(const std::vector<Point>& ring, const Point& p, const Point& q) {
  const std::size_t m = ring.size();
  // A proper crossing of an edge enters the interior at once.
  for (std::size_t e = 0; e < m; ++e) {
    const Point& a = ring[e];
    const Point& b = ring[(e + 1) % m];
    if (orientation(p, q, a) * orientation(p, q, b) < 0 && orientation(a, b, p) * orientation(a, b, q) < 0) return false;
  }
  // Otherwise the segment meets the ring only at vertices on it, at its own ends, and along
  // edges it overlaps: between consecutive such contacts it lies wholly inside, outside or on
  // the ring, which its midpoint tells.
  const Point d{Rational(q.x - p.x), Rational(q.y - p.y)};
  const Rational len2 = d.x * d.x + d.y * d.y;
  if (len2 == 0) return locate_in_polygon(ring, p) <= 0;
  std::vector<Rational> at{Rational(0), Rational(1)};
  for (const Point& v : ring)
    if (on_segment(p, q, v)) at.push_back(((v.x - p.x) * d.x + (v.y - p.y) * d.y) / len2);
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  for (std::size_t k = 0; k + 1 < at.size(); ++k) {
    const Rational t = (at[k] + at[k + 1]) / 2;
    if (locate_in_polygon(ring, Point{p.x + t * d.x, p.y + t * d.y}) > 0) return false;
  }
  return true;
}

}  // namespace guardspeed
