// Star regions and kernels with a hand-made arithmetic filter: every predicate is evaluated in
// interval arithmetic on the input coordinates and, only when its sign is uncertain, again with
// exact rationals. Constructed points are kept symbolically (which lines they lie on), so their
// exact coordinates are computed only when a predicate needs them. The results are exact; no
// heap-allocated expression DAGs are built (CGAL's Epeck does the same filtering, but its lazy
// nodes dominated the running time here).
#include "geometry/star_region.h"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "geometry/exact_geometry.h"

namespace guardspeed {

namespace {

// Unprotected intervals: every entry point below sets the rounding mode once with
// CGAL::Protect_FPU_rounding (upward), as interval arithmetic needs.
using I = CGAL::Interval_nt<false>;
using RoundingGuard = CGAL::Protect_FPU_rounding<true>;

/// An interval enclosing an exact rational.
I enclose(const Rational& r) {
  const double d = r.get_d();  // truncates toward zero: |error| < 1 ulp
  if (mpz_cmp_ui(r.get_den_mpz_t(), 1) == 0 && mpz_sizeinbase(r.get_num_mpz_t(), 2) <= 53) return I(d);
  return I(std::nextafter(d, -HUGE_VAL), std::nextafter(d, HUGE_VAL));
}

/// The sign of an interval when certain, or 2.
int certain_sign(const I& v) {
  if (v.inf() > 0) return 1;
  if (v.sup() < 0) return -1;
  if (v.inf() == 0 && v.sup() == 0) return 0;
  return 2;
}

int exact_sign(const Rational& r) { return sgn(r); }

/// A piece: exact input points (by reference), their enclosing intervals and doubles.
struct Frame {
  std::vector<const Point*> exact;
  std::vector<I> x, y;
  std::vector<PointD> d;
  int size() const { return static_cast<int>(exact.size()); }
  const Point& p(int i) const { return *exact[i]; }
};

Frame make_frame(const std::vector<Point>& points, const std::vector<int>& cycle) {
  Frame f;
  for (int v : cycle) {
    const Point& p = points[v];
    f.exact.push_back(&p);
    f.x.push_back(enclose(p.x));
    f.y.push_back(enclose(p.y));
    f.d.push_back(to_double(p));
  }
  return f;
}

/// Orientation of three piece vertices: +1 left turn, -1 right, 0 collinear.
int orient(const Frame& f, int a, int b, int c) {
  const I v = (f.x[b] - f.x[a]) * (f.y[c] - f.y[a]) - (f.y[b] - f.y[a]) * (f.x[c] - f.x[a]);
  const int s = certain_sign(v);
  return s != 2 ? s : orientation(f.p(a), f.p(b), f.p(c));
}

// ---------------------------------------------------------------------------------------------
// Star regions
// ---------------------------------------------------------------------------------------------

/// A ray from the apex O with direction sign * (q[target] - O); `on_ray` lists the piece
/// positions that lie exactly on it.
struct Ray {
  int target;
  int sign;
  std::vector<int> on_ray;
};

/// A boundary vertex of a star region: a piece vertex (`vertex` >= 0), or the intersection of
/// ray `ray` with the line of edge `edge` (edge k joins positions k and k+1).
struct RingVertex {
  int vertex = -1, ray = -1, edge = -1;
  bool operator==(const RingVertex& o) const {
    return vertex == o.vertex && ray == o.ray && edge == o.edge;
  }
};

struct SymbolicRing {
  int apex;
  std::vector<Ray> rays;
  std::vector<RingVertex> vertices;
};

int turn(const Frame& f, int o, const Ray& a, const Ray& b) {
  return a.sign * b.sign * orient(f, o, a.target, b.target);
}

/// True when o, p, q are collinear with o strictly between p and q.
bool strictly_between(const Frame& f, int p, int o, int q) {
  if (orient(f, p, o, q) != 0) return false;
  const Point &a = f.p(p), &b = f.p(o), &c = f.p(q);
  return (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) > 0;
}

/// Exact direction vector of a ray.
std::pair<Rational, Rational> exact_dir(const Frame& f, int o, const Ray& r) {
  return {r.sign * (f.p(r.target).x - f.p(o).x), r.sign * (f.p(r.target).y - f.p(o).y)};
}

/// The interval direction of a ray.
std::pair<I, I> interval_dir(const Frame& f, int o, const Ray& r) {
  const I dx = f.x[r.target] - f.x[o], dy = f.y[r.target] - f.y[o];
  return r.sign > 0 ? std::make_pair(dx, dy) : std::make_pair(-dx, -dy);
}

/// Sign of cross(mid, q[j] - O) with mid = dir(ra) + dir(rb): which side of the middle ray q[j] is.
int side_of_mid(const Frame& f, int o, const Ray& ra, const Ray& rb, int j) {
  const auto [ax, ay] = interval_dir(f, o, ra);
  const auto [bx, by] = interval_dir(f, o, rb);
  const I wx = f.x[j] - f.x[o], wy = f.y[j] - f.y[o];
  const int s = certain_sign((ax + bx) * wy - (ay + by) * wx);
  if (s != 2) return s;
  const auto [ex, ey] = exact_dir(f, o, ra);
  const auto [fx, fy] = exact_dir(f, o, rb);
  const Rational vx = f.p(j).x - f.p(o).x, vy = f.p(j).y - f.p(o).y;
  return exact_sign((ex + fx) * vy - (ey + fy) * vx);
}

/// Where the middle ray meets the line of edge j, as t along mid (interval, then exact).
struct MidHit {
  I t;
  int edge;
};

Rational exact_t(const Frame& f, int o, const Ray& ra, const Ray& rb, int j) {
  const int m = f.size();
  const auto [ex, ey] = exact_dir(f, o, ra);
  const auto [fx, fy] = exact_dir(f, o, rb);
  const Point &a = f.p(j), &b = f.p((j + 1) % m), &q = f.p(o);
  const Rational sx = b.x - a.x, sy = b.y - a.y, wx = a.x - q.x, wy = a.y - q.y;
  return (wx * sy - wy * sx) / ((ex + fx) * sy - (ey + fy) * sx);
}

I interval_t(const Frame& f, int o, const Ray& ra, const Ray& rb, int j) {
  const int m = f.size(), j1 = (j + 1) % m;
  const auto [ax, ay] = interval_dir(f, o, ra);
  const auto [bx, by] = interval_dir(f, o, rb);
  const I sx = f.x[j1] - f.x[j], sy = f.y[j1] - f.y[j], wx = f.x[j] - f.x[o], wy = f.y[j] - f.y[o];
  const I den = (ax + bx) * sy - (ay + by) * sx;
  if (certain_sign(den) == 2) return I::largest();
  return (wx * sy - wy * sx) / den;
}

RingVertex hit(const SymbolicRing& ring, int ray, int edge, int m) {
  const auto& on = ring.rays[ray].on_ray;
  for (int end : {edge, (edge + 1) % m})
    if (std::find(on.begin(), on.end(), end) != on.end()) return {end, -1, -1};
  return {-1, ray, edge};
}

SymbolicRing symbolic_star_region(const Frame& f, int i) {
  const int m = f.size();
  const int prev = (i + m - 1) % m, next = (i + 1) % m;
  SymbolicRing ring{i, {}, {}};
  Ray start{prev, -1, {}}, end{next, -1, {}};
  std::vector<Ray> inner;
  for (int j = 0; j < m; ++j) {
    if (j == i) continue;
    if (j != prev && strictly_between(f, prev, i, j)) start.on_ray.push_back(j);
    if (j != next && strictly_between(f, next, i, j)) end.on_ray.push_back(j);
    const Ray d{j, +1, {j}};
    if (turn(f, i, start, d) > 0 && turn(f, i, d, end) > 0) inner.push_back(d);
  }
  std::sort(inner.begin(), inner.end(),
            [&](const Ray& a, const Ray& b) { return turn(f, i, a, b) > 0; });
  ring.rays.push_back(start);
  for (const Ray& d : inner) {
    if (ring.rays.size() > 1 && turn(f, i, ring.rays.back(), d) == 0)
      ring.rays.back().on_ray.push_back(d.target);  // same direction: one ray
    else
      ring.rays.push_back(d);
  }
  ring.rays.push_back(end);

  // For each angular interval, the nearest edge along the middle ray. No vertex lies strictly
  // inside the interval, so that edge spans it and bounds the visible region there.
  std::vector<RingVertex> pts{{i, -1, -1}};
  std::vector<std::pair<int, int>> edges_at{{-1, -1}};  // edges on which each point lies
  for (std::size_t r = 0; r + 1 < ring.rays.size(); ++r) {
    const Ray &ra = ring.rays[r], &rb = ring.rays[r + 1];
    int nearest = -1;
    I best_t(0);
    for (int j = 0; j < m; ++j) {
      const int j1 = (j + 1) % m;
      if (j == i || j1 == i) continue;
      const int oa = side_of_mid(f, i, ra, rb, j), ob = side_of_mid(f, i, ra, rb, j1);
      if (oa * ob >= 0) continue;                   // does not cross the middle ray's line
      if (orient(f, i, j, j1) * ob <= 0) continue;  // crosses behind O
      const I t = interval_t(f, i, ra, rb, j);
      bool closer;
      if (nearest < 0) {
        closer = true;
      } else if (t.sup() < best_t.inf()) {
        closer = true;
      } else if (t.inf() > best_t.sup()) {
        closer = false;
      } else {
        closer = exact_t(f, i, ra, rb, j) < exact_t(f, i, ra, rb, nearest);
      }
      if (closer) {
        nearest = j;
        best_t = t;
      }
    }
    for (int ray : {static_cast<int>(r), static_cast<int>(r + 1)}) {
      const RingVertex v = hit(ring, ray, nearest, m);
      if (v == pts.back()) {
        edges_at.back().second = nearest;
      } else {
        pts.push_back(v);
        edges_at.emplace_back(nearest, -1);
      }
    }
  }
  // Drop points in the middle of a straight run: the same edge on both sides, or a piece vertex
  // whose two edges are collinear.
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const auto [e1, e2] = edges_at[k];
    if (e2 >= 0) {
      if (e1 == e2) continue;
      const int v = pts[k].vertex;
      if (v >= 0 && orient(f, (v + m - 1) % m, v, (v + 1) % m) == 0) continue;
    }
    ring.vertices.push_back(pts[k]);
  }
  return ring;
}

PointD render(const Frame& f, const SymbolicRing& ring, const RingVertex& v) {
  if (v.vertex >= 0) return f.d[v.vertex];
  const int m = f.size();
  const Ray& r = ring.rays[v.ray];
  const PointD o = f.d[ring.apex], t = f.d[r.target];
  const double dx = r.sign * (t.x - o.x), dy = r.sign * (t.y - o.y);
  const PointD a = f.d[v.edge], b = f.d[(v.edge + 1) % m];
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double s = ((a.x - o.x) * ey - (a.y - o.y) * ex) / (dx * ey - dy * ex);
  return {o.x + s * dx, o.y + s * dy};
}

Point exact_point(const Frame& f, const SymbolicRing& ring, const RingVertex& v) {
  if (v.vertex >= 0) return f.p(v.vertex);
  const int m = f.size();
  const auto [dx, dy] = exact_dir(f, ring.apex, ring.rays[v.ray]);
  const Point& o = f.p(ring.apex);
  const Point& a = f.p(v.edge);
  const Point& b = f.p((v.edge + 1) % m);
  const Rational ex = b.x - a.x, ey = b.y - a.y;
  const Rational s = ((a.x - o.x) * ey - (a.y - o.y) * ex) / (dx * ey - dy * ex);
  return {o.x + s * dx, o.y + s * dy};
}

double area_of(const std::vector<PointD>& ring) {
  double s = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const PointD& a = ring[k];
    const PointD& b = ring[(k + 1) % ring.size()];
    s += a.x * b.y - a.y * b.x;
  }
  return s / 2;
}

// ---------------------------------------------------------------------------------------------
// Kernel
// ---------------------------------------------------------------------------------------------

/// Lines of the kernel computation: edge k (k >= 0) or a side of the bounding box (-1..-4).

/// A vertex of the kernel being clipped: the intersection of `in_line` and `out_line` (the lines
/// it arrives and leaves by), or the piece vertex `input`. Exact coordinates are made on demand.
struct ClipVertex {
  int in_line = 0, out_line = 0;  // bookkeeping of the clip; updated as the polygon changes
  int line1 = 0, line2 = 0;       // the two lines that define a constructed vertex; fixed
  int input = -1;
  int exact = -1;  // index into KernelClipper's table of exact points, once made
  I x, y;
};

class KernelClipper {
 public:
  explicit KernelClipper(const Frame& f) : f_(f), m_(f.size()) {
    int lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
    for (int k = 1; k < m_; ++k) {
      const Point& p = f.p(k);
      if (p.x < f.p(lo_x).x) lo_x = k;
      if (p.x > f.p(hi_x).x) hi_x = k;
      if (p.y < f.p(lo_y).y) lo_y = k;
      if (p.y > f.p(hi_y).y) hi_y = k;
    }
    extreme_ = {lo_y, hi_x, hi_y, lo_x};  // side s: 0 bottom, 1 right, 2 top, 3 left
    // Corner s joins sides s-1 and s: (x of corner, y of corner) taken from extreme vertices.
    const int cx[4] = {lo_x, hi_x, hi_x, lo_x}, cy[4] = {lo_y, lo_y, hi_y, hi_y};
    for (int s = 0; s < 4; ++s) {
      corner_x_[s] = cx[s];
      corner_y_[s] = cy[s];
      corner_i_[s] = {f.x[cx[s]], f.y[cy[s]]};
    }
  }

  /// The kernel as clip vertices; empty when the kernel is empty.
  std::vector<ClipVertex> run() {
    std::vector<ClipVertex> poly;
    for (int s = 0; s < 4; ++s) {
      ClipVertex v;
      v.in_line = v.line1 = -((s + 3) % 4) - 1;
      v.out_line = v.line2 = -s - 1;
      v.x = corner_i_[s].first;
      v.y = corner_i_[s].second;
      v.exact = -2 - s;  // a box corner: made exact on demand
      poly.push_back(v);
    }
    std::vector<ClipVertex> out;
    std::vector<int> side;
    for (int j = 0; j < m_ && !poly.empty(); ++j) {
      const int j1 = (j + 1) % m_;
      side.resize(poly.size());
      for (std::size_t k = 0; k < poly.size(); ++k) {
        ClipVertex& v = poly[k];
        const bool on = v.in_line == j || v.out_line == j || v.input == j || v.input == j1;
        side[k] = on ? 0 : side_of(j, v);
      }
      out.clear();
      const std::size_t s = poly.size();
      for (std::size_t k = 0; k < s; ++k) {
        const ClipVertex& p = poly[k];
        const int sp = side[k], sr = side[(k + 1) % s];
        const int edge_line = p.out_line;  // the line from p to the next vertex
        if (sp >= 0) {
          ClipVertex kept = p;
          if (sp == 0 && sr < 0) kept.out_line = j;  // continue along the clip line
          out.push_back(kept);
        }
        if (sp * sr < 0) out.push_back(crossing(j, edge_line, sp > 0));
      }
      // Keep in/out lines consistent, then drop vertices in the middle of a straight run.
      poly.clear();
      const std::size_t t = out.size();
      for (std::size_t k = 0; k < t; ++k) out[(k + 1) % t].in_line = out[k].out_line;
      for (std::size_t k = 0; k < t; ++k)
        if (t < 3 || out[k].in_line != out[k].out_line) poly.push_back(out[k]);
    }
    return poly;
  }

  const Point& exact(ClipVertex& v) {
    if (v.input >= 0) return f_.p(v.input);
    if (v.exact <= -2) v.exact = store(corner(-2 - v.exact));
    if (v.exact < 0) v.exact = store(intersect_exact(v.line1, v.line2));
    return exact_points_[v.exact];
  }

 private:
  Point corner(int s) const { return {f_.p(corner_x_[s]).x, f_.p(corner_y_[s]).y}; }

  /// Two interval points on line `id`.
  std::array<I, 4> line(int id) const {
    if (id >= 0) {
      const int k1 = (id + 1) % m_;
      return {f_.x[id], f_.y[id], f_.x[k1], f_.y[k1]};
    }
    const int s = -id - 1, s1 = (s + 1) % 4;
    return {corner_i_[s].first, corner_i_[s].second, corner_i_[s1].first, corner_i_[s1].second};
  }

  /// Two exact points on line `id`.
  std::pair<Point, Point> exact_line(int id) const {
    if (id >= 0) return {f_.p(id), f_.p((id + 1) % m_)};
    const int s = -id - 1;
    return {corner(s), corner((s + 1) % 4)};
  }

  /// Side of v relative to edge j (+1 inside, 0 on, -1 outside).
  int side_of(int j, ClipVertex& v) {
    const int j1 = (j + 1) % m_;
    const I w = (f_.x[j1] - f_.x[j]) * (v.y - f_.y[j]) - (f_.y[j1] - f_.y[j]) * (v.x - f_.x[j]);
    const int s = certain_sign(w);
    if (s != 2) return s;
    return orientation(f_.p(j), f_.p(j1), exact(v));
  }

  /// The vertex where clip line j crosses the kernel edge on `edge_line`.
  ClipVertex crossing(int j, int edge_line, bool leaving) {
    ClipVertex x;
    x.in_line = leaving ? edge_line : j;
    x.out_line = leaving ? j : edge_line;
    x.line1 = j;
    x.line2 = edge_line;
    // Adjacent edges meet at their shared vertex; an edge meets the box at its extreme vertex.
    int shared = -1;
    if (edge_line >= 0 && (edge_line + 1) % m_ == j) shared = j;
    if (edge_line >= 0 && (j + 1) % m_ == edge_line) shared = edge_line;
    if (edge_line < 0) shared = endpoint_on_box_side(j, -edge_line - 1);
    if (shared >= 0) {
      x.input = shared;
      x.x = f_.x[shared];
      x.y = f_.y[shared];
      return x;
    }
    const auto [aax, aay, abx, aby] = line(j);
    const auto [bax, bay, bbx, bby] = line(edge_line);
    const I ex = abx - aax, ey = aby - aay, gx = bbx - bax, gy = bby - bay;
    const I den = ex * gy - ey * gx;
    if (certain_sign(den) == 2) {
      x.exact = store(intersect_exact(j, edge_line));
      x.x = enclose(exact_points_[x.exact].x);
      x.y = enclose(exact_points_[x.exact].y);
    } else {
      const I t = ((bax - aax) * gy - (bay - aay) * gx) / den;
      x.x = aax + t * ex;
      x.y = aay + t * ey;
    }
    return x;
  }

  int endpoint_on_box_side(int edge, int s) const {
    const Point& ext = f_.p(extreme_[s]);
    for (int e : {edge, (edge + 1) % m_}) {
      const Point& p = f_.p(e);
      if (((s == 0 || s == 2) && p.y == ext.y) || ((s == 1 || s == 3) && p.x == ext.x)) return e;
    }
    return -1;
  }

  Point intersect_exact(int l1, int l2) const {
    const auto [a0, a1] = exact_line(l1);
    const auto [b0, b1] = exact_line(l2);
    const Rational ex = a1.x - a0.x, ey = a1.y - a0.y, gx = b1.x - b0.x, gy = b1.y - b0.y;
    const Rational t = ((b0.x - a0.x) * gy - (b0.y - a0.y) * gx) / (ex * gy - ey * gx);
    return {a0.x + t * ex, a0.y + t * ey};
  }

  int store(Point p) {
    exact_points_.push_back(std::move(p));
    return static_cast<int>(exact_points_.size()) - 1;
  }

  const Frame& f_;
  int m_;
  std::deque<Point> exact_points_;  // stable references
  std::array<int, 4> extreme_{};
  std::array<int, 4> corner_x_{}, corner_y_{};  // vertices giving each corner's x and y
  std::array<std::pair<I, I>, 4> corner_i_;
};

bool is_reflex(const Frame& f, int i) {
  const int m = f.size();
  return orient(f, (i + m - 1) % m, i, (i + 1) % m) < 0;
}

/// True when g lies strictly inside every inner half-plane of the piece.
bool strictly_in_kernel(const Frame& f, const Point& g) {
  const int m = f.size();
  const I gx = enclose(g.x), gy = enclose(g.y);
  for (int j = 0; j < m; ++j) {
    const int j1 = (j + 1) % m;
    const I w = (f.x[j1] - f.x[j]) * (gy - f.y[j]) - (f.y[j1] - f.y[j]) * (gx - f.x[j]);
    int s = certain_sign(w);
    if (s == 2) s = orientation(f.p(j), f.p(j1), g);
    if (s <= 0) return false;
  }
  return true;
}

/// The exact boundary of a star region held symbolically.
std::vector<Point> exact_ring(const Frame& f, const SymbolicRing& ring) {
  std::vector<Point> out;
  for (const RingVertex& v : ring.vertices) out.push_back(exact_point(f, ring, v));
  return out;
}

/// analyse_piece on a frame; with `rings`, also the symbolic star regions of its reflex
/// vertices, in order.
PieceGeometry analyse_frame(const Frame& f, const std::vector<int>& cycle, std::vector<SymbolicRing>* rings) {
  const int m = f.size();
  PieceGeometry g;
  for (int i = 0; i < m; ++i) {
    if (!is_reflex(f, i)) continue;
    SymbolicRing ring = symbolic_star_region(f, i);
    StarRegion s;
    s.reflex = cycle[i];
    for (const RingVertex& v : ring.vertices) s.boundary.push_back(render(f, ring, v));
    s.area = area_of(s.boundary);
    g.reflex.push_back(cycle[i]);
    g.star_regions.push_back(std::move(s));
    if (rings) rings->push_back(std::move(ring));
  }
  std::vector<ClipVertex> kernel;
  KernelClipper clipper(f);
  if (g.reflex.empty()) {
    g.kernel = f.d;
  } else {
    kernel = clipper.run();
    for (const ClipVertex& v : kernel) g.kernel.push_back({CGAL::to_double(v.x), CGAL::to_double(v.y)});
  }
  if (g.kernel.empty()) return g;
  g.kernel_area = g.kernel.size() >= 3 ? area_of(g.kernel) : 0.0;
  // The guard point: the floating-point centroid when it is provably strictly inside the
  // kernel, otherwise the exact centroid of the exact kernel.
  double a = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < g.kernel.size(); ++k) {
    const PointD& p = g.kernel[k];
    const PointD& r = g.kernel[(k + 1) % g.kernel.size()];
    const double c = p.x * r.y - r.x * p.y;
    a += c;
    cx += (p.x + r.x) * c;
    cy += (p.y + r.y) * c;
  }
  if (g.kernel.size() >= 3 && a > 0 && std::isfinite(cx / (3 * a)) && std::isfinite(cy / (3 * a))) {
    const Point candidate{Rational(cx / (3 * a)), Rational(cy / (3 * a))};
    if (strictly_in_kernel(f, candidate)) {
      g.kernel_point = candidate;
      return g;
    }
  }
  std::vector<Point> exact;
  if (g.reflex.empty()) {
    for (int k = 0; k < m; ++k) exact.push_back(f.p(k));
  } else {
    for (ClipVertex& v : kernel) exact.push_back(clipper.exact(v));
  }
  g.kernel_point = convex_centroid(exact);
  return g;
}

}  // namespace

PieceGeometry analyse_piece(const std::vector<Point>& points, const std::vector<int>& cycle) {
  RoundingGuard guard;
  return analyse_frame(make_frame(points, cycle), cycle, nullptr);
}

struct AnalysedPiece::Kept {
  Frame frame;
  std::vector<SymbolicRing> rings;  // of geometry.reflex, in order
};

AnalysedPiece::AnalysedPiece(const std::vector<Point>& points, const std::vector<int>& cycle)
    : kept_(std::make_unique<Kept>()) {
  RoundingGuard guard;
  kept_->frame = make_frame(points, cycle);
  geometry_ = analyse_frame(kept_->frame, cycle, &kept_->rings);
}

AnalysedPiece::~AnalysedPiece() = default;
AnalysedPiece::AnalysedPiece(AnalysedPiece&&) noexcept = default;

std::vector<std::vector<Point>> AnalysedPiece::exact_star_regions() const {
  RoundingGuard guard;
  std::vector<std::vector<Point>> out;
  for (const SymbolicRing& ring : kept_->rings) out.push_back(exact_ring(kept_->frame, ring));
  return out;
}


std::vector<Point> exact_star_region(const std::vector<Point>& points, const std::vector<int>& cycle,
                                     int i) {
  return std::move(exact_star_regions(points, cycle, {i}).front());
}

std::vector<std::vector<Point>> exact_star_regions(const std::vector<Point>& points, const std::vector<int>& cycle,
                                                   const std::vector<int>& positions) {
  RoundingGuard guard;
  const Frame f = make_frame(points, cycle);
  std::vector<std::vector<Point>> out;
  for (int i : positions) out.push_back(exact_ring(f, symbolic_star_region(f, i)));
  return out;
}

bool has_kernel(const std::vector<Point>& points, const std::vector<int>& cycle) {
  RoundingGuard guard;
  const Frame f = make_frame(points, cycle);
  bool convex = true;
  for (int i = 0; i < f.size() && convex; ++i) convex = !is_reflex(f, i);
  return convex || !KernelClipper(f).run().empty();
}

std::vector<Point> exact_kernel(const std::vector<Point>& points, const std::vector<int>& cycle) {
  RoundingGuard guard;
  const Frame f = make_frame(points, cycle);
  bool convex = true;
  for (int i = 0; i < f.size() && convex; ++i) convex = !is_reflex(f, i);
  std::vector<Point> out;
  if (convex) {
    for (int k = 0; k < f.size(); ++k) out.push_back(f.p(k));
    return out;
  }
  KernelClipper clipper(f);
  std::vector<ClipVertex> kernel = clipper.run();
  for (ClipVertex& v : kernel) out.push_back(clipper.exact(v));
  return out;
}

Point convex_centroid(const std::vector<Point>& convex) {
  const Rational a2 = twice_signed_area(convex);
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
