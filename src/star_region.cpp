// The sole translation unit with exact geometric constructions (CGAL Epeck).
#include "star_region.h"

#include <algorithm>

#include "cgal_exact.h"
#include "exact_geometry.h"

namespace guardspeed {

namespace {

using K = CGAL::Epeck;
using P2 = K::Point_2;
using FT = K::FT;

/// A piece prepared once: exact CGAL points and their double rendering.
struct Frame {
  std::vector<P2> q;
  std::vector<PointD> d;
  std::vector<Point> exact;
  int size() const { return static_cast<int>(q.size()); }
};

K::FT to_ft_fast(const Rational& r) {
  const double v = r.get_d();
  if (Rational(v) == r) return FT(v);  // exact double: no multiprecision interval needed
  return cgal::to_ft(r);
}

Frame make_frame(const std::vector<Point>& points, const std::vector<int>& cycle) {
  Frame f;
  for (int v : cycle) {
    const Point& p = points[v];
    f.q.emplace_back(to_ft_fast(p.x), to_ft_fast(p.y));
    f.d.push_back(to_double(p));
    f.exact.push_back(p);
  }
  return f;
}

int orient(const P2& a, const P2& b, const P2& c) {
  return static_cast<int>(CGAL::orientation(a, b, c));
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

/// Turn from direction a to direction b, both seen from o (+1 counter-clockwise).
int turn(const Frame& f, int o, const Ray& a, const Ray& b) {
  return a.sign * b.sign * orient(f.q[o], f.q[a.target], f.q[b.target]);
}

/// A point on the ray at distance |q[target] - O| from O.
P2 point_on(const Frame& f, int o, const Ray& r) {
  if (r.sign > 0) return f.q[r.target];
  return f.q[o] + (f.q[o] - f.q[r.target]);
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
  const P2& o = f.q[i];
  SymbolicRing ring{i, {}, {}};
  Ray start{prev, -1, {}}, end{next, -1, {}};
  std::vector<Ray> inner;
  for (int j = 0; j < m; ++j) {
    if (j == i) continue;
    if (j != prev && orient(f.q[prev], o, f.q[j]) == 0 &&
        CGAL::collinear_are_strictly_ordered_along_line(f.q[prev], o, f.q[j]))
      start.on_ray.push_back(j);
    if (j != next && orient(f.q[next], o, f.q[j]) == 0 &&
        CGAL::collinear_are_strictly_ordered_along_line(f.q[next], o, f.q[j]))
      end.on_ray.push_back(j);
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

  // For each angular interval, the nearest edge along a ray strictly inside it. No vertex lies
  // strictly inside, so that edge spans the whole interval and bounds the visible region there.
  std::vector<RingVertex> pts{{i, -1, -1}};
  std::vector<std::pair<int, int>> edges_at{{-1, -1}};  // edges on which each point lies
  for (std::size_t r = 0; r + 1 < ring.rays.size(); ++r) {
    const P2 mid = CGAL::midpoint(point_on(f, i, ring.rays[r]), point_on(f, i, ring.rays[r + 1]));
    int nearest = -1;
    FT best_t = 0;
    for (int j = 0; j < m; ++j) {
      const int j1 = (j + 1) % m;
      if (j == i || j1 == i) continue;
      const int oa = orient(o, mid, f.q[j]), ob = orient(o, mid, f.q[j1]);
      if (oa * ob >= 0) continue;                      // does not cross the ray's line
      if (orient(o, f.q[j], f.q[j1]) * ob <= 0) continue;  // crosses behind O
      const K::Vector_2 e = f.q[j1] - f.q[j], w = f.q[j] - o, dm = mid - o;
      const FT t = (w.x() * e.y() - w.y() * e.x()) / (dm.x() * e.y() - dm.y() * e.x());
      if (nearest < 0 || t < best_t) {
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
      if (v >= 0 && orient(f.q[(v + m - 1) % m], f.q[v], f.q[(v + 1) % m]) == 0) continue;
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
  if (v.vertex >= 0) return f.exact[v.vertex];
  const int m = f.size();
  const Ray& r = ring.rays[v.ray];
  const Point& o = f.exact[ring.apex];
  const Point& t = f.exact[r.target];
  const Rational dx = r.sign * (t.x - o.x), dy = r.sign * (t.y - o.y);
  const Point& a = f.exact[v.edge];
  const Point& b = f.exact[(v.edge + 1) % m];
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

/// A vertex of the kernel being clipped. It lies on the line it arrives by (`in_line`) and the
/// line it leaves by (`out_line`): edge ids 0..m-1, or bounding-box sides -1..-4. `input` is the
/// piece position when the point is a piece vertex, so it is never constructed.
struct ClipVertex {
  P2 point;
  int in_line, out_line;
  int input = -1;
};

/// Intersection of the closed inner half-planes of all edges, by clipping the bounding box.
/// Which lines each vertex lies on is tracked, so the many structural zeros (a clip line
/// through a vertex made by an adjacent edge) are known without evaluating a predicate, and a
/// straight run is recognised by its line ids, never by testing constructed points.
std::vector<P2> kernel_ring(const Frame& f) {
  const int m = f.size();
  int lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;  // extreme vertices, compared exactly
  for (int k = 1; k < m; ++k) {
    const Point& p = f.exact[k];
    if (p.x < f.exact[lo_x].x) lo_x = k;
    if (p.x > f.exact[hi_x].x) hi_x = k;
    if (p.y < f.exact[lo_y].y) lo_y = k;
    if (p.y > f.exact[hi_y].y) hi_y = k;
  }
  const FT xmin = f.q[lo_x].x(), xmax = f.q[hi_x].x(), ymin = f.q[lo_y].y(), ymax = f.q[hi_y].y();
  const P2 corner[4] = {{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}};
  auto line_of = [&](int id) {
    if (id >= 0) return K::Line_2(f.q[id], f.q[(id + 1) % m]);
    const int s = -id - 1;  // side s joins corner s and s+1
    return K::Line_2(corner[s], corner[(s + 1) % 4]);
  };
  // The endpoint of edge `edge` lying on bounding-box side `line` (< 0), or -1.
  auto endpoint_on_box_side = [&](int edge, int line) {
    if (line >= 0) return -1;
    for (int e : {edge, (edge + 1) % m}) {
      const Point& p = f.exact[e];
      const int s = -line - 1;
      if ((s == 0 && p.y == f.exact[lo_y].y) || (s == 1 && p.x == f.exact[hi_x].x) ||
          (s == 2 && p.y == f.exact[hi_y].y) || (s == 3 && p.x == f.exact[lo_x].x))
        return e;
    }
    return -1;
  };
  std::vector<ClipVertex> poly;
  for (int s = 0; s < 4; ++s) poly.push_back({corner[s], -((s + 3) % 4) - 1, -s - 1});
  std::vector<ClipVertex> out;
  std::vector<int> side;
  for (int j = 0; j < m && !poly.empty(); ++j) {
    const int j1 = (j + 1) % m;
    const P2& a = f.q[j];
    const P2& b = f.q[j1];
    side.resize(poly.size());
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const ClipVertex& v = poly[k];
      const bool on = v.in_line == j || v.out_line == j || v.input == j || v.input == j1;
      side[k] = on ? 0 : orient(a, b, v.point);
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
      if (sp * sr < 0) {
        // Where the clip line crosses the edge p -> r.
        ClipVertex x;
        x.in_line = sp > 0 ? edge_line : j;
        x.out_line = sp > 0 ? j : edge_line;
        if (edge_line >= 0 && (edge_line + 1) % m == j) {
          x.input = j;  // adjacent edges meet at their shared vertex
          x.point = f.q[j];
        } else if (edge_line >= 0 && (j + 1) % m == edge_line) {
          x.input = edge_line;
          x.point = f.q[edge_line];
        } else if (const int e = endpoint_on_box_side(j, edge_line); e >= 0) {
          x.input = e;  // an extreme vertex of the piece, where its edge meets the box
          x.point = f.q[e];
        } else {
          const auto hit = CGAL::intersection(K::Line_2(a, b), line_of(edge_line));
          x.point = boost::get<P2>(*hit);
        }
        out.push_back(x);
      }
    }
    // Keep in/out lines consistent, then drop vertices in the middle of a straight run.
    poly.clear();
    const std::size_t t = out.size();
    for (std::size_t k = 0; k < t; ++k) out[(k + 1) % t].in_line = out[k].out_line;
    for (std::size_t k = 0; k < t; ++k)
      if (t < 3 || out[k].in_line != out[k].out_line) poly.push_back(out[k]);
  }
  std::vector<P2> ring;
  for (const ClipVertex& v : poly) ring.push_back(v.point);
  return ring;
}

std::vector<PointD> render(const std::vector<P2>& ring) {
  std::vector<PointD> out;
  for (const P2& p : ring) out.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return out;
}

/// True when g lies in every closed inner half-plane (strictly inside all when `strict`).
bool in_kernel(const Frame& f, const P2& g, bool strict) {
  const int m = f.size();
  for (int j = 0; j < m; ++j) {
    const int o = orient(f.q[j], f.q[(j + 1) % m], g);
    if (o < 0 || (strict && o == 0)) return false;
  }
  return true;
}

/// An exact kernel point: the floating-point centroid when it is provably strictly inside,
/// otherwise the exact centroid of the exact kernel.
Point kernel_point(const Frame& f, const std::vector<P2>& kernel, const std::vector<PointD>& drawn) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    const PointD& p = drawn[k];
    const PointD& r = drawn[(k + 1) % drawn.size()];
    const double c = p.x * r.y - r.x * p.y;
    a += c;
    cx += (p.x + r.x) * c;
    cy += (p.y + r.y) * c;
  }
  if (drawn.size() >= 3 && a > 0) {
    const P2 g(cx / (3 * a), cy / (3 * a));
    if (std::isfinite(cx / (3 * a)) && std::isfinite(cy / (3 * a)) && in_kernel(f, g, true))
      return {Rational(cx / (3 * a)), Rational(cy / (3 * a))};
  }
  std::vector<Point> exact;
  for (const P2& p : kernel) exact.push_back(cgal::to_exact(p));
  return convex_centroid(exact);
}

bool is_reflex(const Frame& f, int i) {
  const int m = f.size();
  return orient(f.q[(i + m - 1) % m], f.q[i], f.q[(i + 1) % m]) < 0;
}

}  // namespace

PieceGeometry analyse_piece(const std::vector<Point>& points, const std::vector<int>& cycle) {
  const Frame f = make_frame(points, cycle);
  const int m = f.size();
  PieceGeometry g;
  for (int i = 0; i < m; ++i) {
    if (!is_reflex(f, i)) continue;
    const SymbolicRing ring = symbolic_star_region(f, i);
    StarRegion s;
    s.reflex = cycle[i];
    for (const RingVertex& v : ring.vertices) s.boundary.push_back(render(f, ring, v));
    s.area = area_of(s.boundary);
    g.reflex.push_back(cycle[i]);
    g.star_regions.push_back(std::move(s));
  }
  const std::vector<P2> kernel = g.reflex.empty() ? f.q : kernel_ring(f);
  if (!kernel.empty()) {
    g.kernel = render(kernel);
    g.kernel_area = kernel.size() >= 3 ? area_of(g.kernel) : 0.0;
    g.kernel_point = kernel_point(f, kernel, g.kernel);
  }
  return g;
}

std::vector<Point> exact_star_region(const std::vector<Point>& points, const std::vector<int>& cycle,
                                     int i) {
  const Frame f = make_frame(points, cycle);
  const SymbolicRing ring = symbolic_star_region(f, i);
  std::vector<Point> out;
  for (const RingVertex& v : ring.vertices) out.push_back(exact_point(f, ring, v));
  return out;
}

std::vector<Point> exact_kernel(const std::vector<Point>& points, const std::vector<int>& cycle) {
  const Frame f = make_frame(points, cycle);
  bool convex = true;
  for (int i = 0; i < f.size() && convex; ++i) convex = !is_reflex(f, i);
  if (convex) return f.exact;
  std::vector<Point> out;
  for (const P2& p : kernel_ring(f)) out.push_back(cgal::to_exact(p));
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
