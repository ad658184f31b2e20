#include "cover/floor_index.h"

#include <algorithm>
#include <cmath>

#include "geometry/exact_geometry.h"

namespace guardspeed::cover {

namespace {

/// A thread's marks for deduplicating edges met in several cells of one query.
struct Stamps {
  std::vector<unsigned> mark;
  unsigned now = 0;
  void begin(std::size_t n) {
    if (mark.size() < n) mark.assign(n, 0);
    if (++now == 0) {
      std::fill(mark.begin(), mark.end(), 0);
      now = 1;
    }
  }
  bool first(int i) {
    if (mark[i] == now) return false;
    mark[i] = now;
    return true;
  }
};
thread_local Stamps stamps;

}  // namespace

FloorIndex::FloorIndex(const Polygon& polygon) {
  const auto add_ring = [&](const std::vector<Point>& ring) {
    const int base = static_cast<int>(pts_.size()), m = static_cast<int>(ring.size());
    for (int i = 0; i < m; ++i) {
      pts_.push_back(ring[i]);
      pts_d_.push_back(to_double(ring[i]));
      next_.push_back(base + (i + 1) % m);
      prev_.push_back(base + (i + m - 1) % m);
    }
  };
  add_ring(polygon.vertices);
  for (const auto& hole : polygon.holes) {
    const int base = static_cast<int>(pts_.size());
    add_ring(hole);
    for (int i = base; i < static_cast<int>(pts_.size()); ++i) hole_vertices_.push_back(i);
  }
  rings_ = 1 + static_cast<int>(polygon.holes.size());
  has_holes_ = rings_ > 1;
  const int n = size();
  reflex_.resize(n);
  for (int v = 0; v < n; ++v)
    reflex_[v] = orientation(pts_[prev_[v]], pts_d_[prev_[v]], pts_[v], pts_d_[v], pts_[next_[v]], pts_d_[next_[v]]) < 0;

  double x1 = pts_d_[0].x, y1 = pts_d_[0].y;
  x0_ = x1, y0_ = y1;
  for (const PointD& p : pts_d_) {
    x0_ = std::min(x0_, p.x), y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  scale_ = std::max(x1 - x0_, y1 - y0_);
  if (!(scale_ > 0)) scale_ = 1;
  // About one edge per cell.
  const double area = std::max(x1 - x0_, scale_ * 1e-6) * std::max(y1 - y0_, scale_ * 1e-6);
  cell_ = std::sqrt(area / std::max(1, n));
  nx_ = std::clamp(static_cast<int>((x1 - x0_) / cell_) + 1, 1, 4096);
  ny_ = std::clamp(static_cast<int>((y1 - y0_) / cell_) + 1, 1, 4096);
  cell_ = std::max((x1 - x0_) / nx_, (y1 - y0_) / ny_) * (1 + 1e-9);
  if (!(cell_ > 0)) cell_ = scale_;
  edge_cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  vertex_cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (int v = 0; v < n; ++v) {
    const PointD &a = pts_d_[v], &b = pts_d_[next_[v]];
    for_cells_on_segment(a, b, [&](int c) { edge_cells_[c].push_back(v); });
    for_cells(a.x, a.y, a.x, a.y, [&](int c) { vertex_cells_[c].push_back(v); });
  }
}

template <class F>
void FloorIndex::for_cells(double xa, double ya, double xb, double yb, F&& f) const {
  // Cells of the box, widened by a margin far above the doubles' error.
  const double m = cell_ * 1e-6;
  const int i0 = std::clamp(static_cast<int>(std::floor((xa - m - x0_) / cell_)), 0, nx_ - 1);
  const int i1 = std::clamp(static_cast<int>(std::floor((xb + m - x0_) / cell_)), 0, nx_ - 1);
  const int j0 = std::clamp(static_cast<int>(std::floor((ya - m - y0_) / cell_)), 0, ny_ - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor((yb + m - y0_) / cell_)), 0, ny_ - 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) f(j * nx_ + i);
}

template <class F>
void FloorIndex::for_cells_on_segment(const PointD& a, const PointD& b, F&& f) const {
  // Column by column: the segment's y-range over the column, widened by a margin.
  const double xa = std::min(a.x, b.x), xb = std::max(a.x, b.x);
  const double m = cell_ * 1e-6;
  const int i0 = std::clamp(static_cast<int>(std::floor((xa - m - x0_) / cell_)), 0, nx_ - 1);
  const int i1 = std::clamp(static_cast<int>(std::floor((xb + m - x0_) / cell_)), 0, nx_ - 1);
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (int i = i0; i <= i1; ++i) {
    double cx0 = std::max(xa, x0_ + i * cell_), cx1 = std::min(xb, x0_ + (i + 1) * cell_);
    if (i == i0) cx0 = xa;
    if (i == i1) cx1 = xb;
    double ya, yb;
    if (std::fabs(dx) <= 1e-300) {
      ya = std::min(a.y, b.y), yb = std::max(a.y, b.y);
    } else {
      const double t0 = std::clamp((cx0 - a.x) / dx, 0.0, 1.0), t1 = std::clamp((cx1 - a.x) / dx, 0.0, 1.0);
      ya = a.y + t0 * dy, yb = a.y + t1 * dy;
      if (ya > yb) std::swap(ya, yb);
    }
    const int j0 = std::clamp(static_cast<int>(std::floor((ya - m - y0_) / cell_)), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((yb + m - y0_) / cell_)), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j) f(j * nx_ + i);
  }
}

bool FloorIndex::in_wedge(int v, const Point& t, const PointD& td) const {
  // The closed cone of the floor at v: from the direction of next(v) counter-clockwise to the
  // direction of prev(v) (the floor lies left of every directed edge).
  const int u = prev_[v], w = next_[v];
  const Point &pv = pts_[v], &pu = pts_[u], &pw = pts_[w];
  const PointD &dv = pts_d_[v], &du = pts_d_[u], &dw = pts_d_[w];
  const int turn = orientation(pu, du, pv, dv, pw, dw);
  const int a = orientation(pv, dv, pw, dw, t, td);  // t left of v->w
  const int b = orientation(pv, dv, t, td, pu, du);  // u left of v->t
  if (turn > 0) return a >= 0 && b >= 0;
  if (turn < 0) return !(a < 0 && b < 0);
  return a >= 0;  // a straight vertex: the half-plane left of its edges
}

bool FloorIndex::sees(const Point& a, const Point& b) const { return sees(a, to_double(a), b, to_double(b)); }

bool FloorIndex::sees(const Point& a, const PointD& ad, const Point& b, const PointD& bd) const {
  if (a == b) return true;
  stamps.begin(pts_.size());
  bool ok = true;
  const auto test_edge = [&](int e) {
    const int f = next_[e];
    const Point &p = pts_[e], &q = pts_[f];
    const PointD &pd = pts_d_[e], &qd = pts_d_[f];
    const int o1 = orientation(a, ad, b, bd, p, pd), o2 = orientation(a, ad, b, bd, q, qd);
    if (o1 == o2 && o1 != 0) return;  // the edge lies on one side of the segment's line
    if (o1 != 0 && o2 != 0) {         // the edge straddles the line
      const int o3 = orientation(p, pd, q, qd, a, ad), o4 = orientation(p, pd, q, qd, b, bd);
      if (o3 * o4 < 0) {
        ok = false;  // a proper crossing
        return;
      }
      // An end point inside the edge: the segment must leave it into the floor (left).
      if (o3 == 0 && o4 < 0) ok = false;
      if (o4 == 0 && o3 < 0) ok = false;
      return;
    }
    // p on the segment's line: if it lies on the segment, the segment must stay in the floor's
    // cone at p on both sides (q is handled as the start of the next edge).
    if (o1 == 0 && on_segment(a, ad, b, bd, p, pd)) {
      if (p != b && !in_wedge(e, b, bd)) ok = false;
      if (ok && p != a && !in_wedge(e, a, ad)) ok = false;
    }
  };
  for_cells_on_segment(ad, bd, [&](int c) {
    if (!ok) return;
    for (int e : edge_cells_[c]) {
      if (!stamps.first(e)) continue;
      test_edge(e);
      if (!ok) return;
    }
  });
  return ok;
}

namespace {

/// The convex hull of a convex counter-clockwise polygon and one more point, counter-clockwise.
std::vector<Point> hull_with(const Point& g, const std::vector<Point>& piece) {
  const int m = static_cast<int>(piece.size());
  // Edges of the piece that g sees from outside (g strictly right of the edge).
  std::vector<char> visible(m);
  bool any = false;
  for (int i = 0; i < m; ++i) {
    visible[i] = orientation(piece[i], piece[(i + 1) % m], g) < 0;
    any = any || visible[i];
  }
  if (!any) return piece;  // g inside or on the piece
  // The visible edges form one chain; replace it by g.
  int start = 0;  // first visible edge after an invisible one
  for (int i = 0; i < m; ++i)
    if (visible[i] && !visible[(i + m - 1) % m]) start = i;
  int end = start;
  while (visible[(end + 1) % m] && (end + 1) % m != start) end = (end + 1) % m;
  std::vector<Point> hull;
  hull.push_back(g);
  for (int k = (end + 1) % m;; k = (k + 1) % m) {
    hull.push_back(piece[k]);
    if (k == start) break;
  }
  return hull;
}

bool inside_convex(const std::vector<Point>& hull, const Point& p, const PointD& pd, bool closed = false) {
  const int m = static_cast<int>(hull.size());
  for (int i = 0; i < m; ++i) {
    const Point &a = hull[i], &b = hull[(i + 1) % m];
    const int o = orientation(a, to_double(a), b, to_double(b), p, pd);
    if (o < 0 || (o == 0 && !closed)) return false;
  }
  return true;
}
bool strictly_inside_convex(const std::vector<Point>& hull, const Point& p, const PointD& pd) {
  return inside_convex(hull, p, pd);
}

}  // namespace

std::vector<Point> convex_hull_with(const Point& g, const std::vector<Point>& piece) { return hull_with(g, piece); }

std::optional<Point> FloorIndex::shoot(const Point& from, const Point& to) const {
  const PointD fd = to_double(from), td = to_double(to);
  const double dx = td.x - fd.x, dy = td.y - fd.y, len = std::hypot(dx, dy);
  if (!(len > 0)) return std::nullopt;
  const double reach = 2.5 * scale_ + std::fabs(fd.x - x0_) + std::fabs(fd.y - y0_);
  const PointD far{fd.x + dx / len * reach, fd.y + dy / len * reach};
  std::optional<Rational> best;
  const Rational ux = to.x - from.x, uy = to.y - from.y;
  stamps.begin(pts_.size());
  for_cells_on_segment(fd, far, [&](int c) {
    for (int e : edge_cells_[c]) {
      if (!stamps.first(e)) continue;
      const Point &p = pts_[e], &q = pts_[next_[e]];
      if (p == from || q == from) continue;
      const int o1 = orientation(from, fd, to, td, p, pts_d_[e]), o2 = orientation(from, fd, to, td, q, pts_d_[next_[e]]);
      if (o1 == o2) continue;  // one side, or along the ray
      // from + t (to - from) on the edge's line: t = ((p - from) x (q - p)) / (u x (q - p)).
      const Rational ex = q.x - p.x, ey = q.y - p.y;
      const Rational den = ux * ey - uy * ex;
      if (den == 0) continue;
      const Rational t = ((p.x - from.x) * ey - (p.y - from.y) * ex) / den;
      if (t > 0 && (!best || t < *best)) best = t;
    }
  });
  if (!best) return std::nullopt;
  return Point(from.x + *best * ux, from.y + *best * uy);
}

std::vector<int> FloorIndex::edges_containing(const Point& p) const {
  const PointD pd = to_double(p);
  std::vector<int> out;
  for_cells(pd.x, pd.y, pd.x, pd.y, [&](int c) {
    for (int e : edge_cells_[c])
      if (on_segment(pts_[e], pts_d_[e], pts_[next_[e]], pts_d_[next_[e]], p, pd)) out.push_back(e);
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> FloorIndex::vertices_inside_hull(const Point& guard, const std::vector<Point>& piece, bool closed) const {
  const std::vector<Point> hull = hull_with(guard, piece);
  double xa = 1e300, ya = 1e300, xb = -1e300, yb = -1e300;
  for (const Point& p : hull) {
    const PointD d = to_double(p);
    xa = std::min(xa, d.x), ya = std::min(ya, d.y), xb = std::max(xb, d.x), yb = std::max(yb, d.y);
  }
  std::vector<int> out;
  for_cells(xa, ya, xb, yb, [&](int c) {
    for (int v : vertex_cells_[c]) {
      const PointD& d = pts_d_[v];
      if (d.x < xa - cell_ * 1e-6 || d.x > xb + cell_ * 1e-6 || d.y < ya - cell_ * 1e-6 || d.y > yb + cell_ * 1e-6) continue;
      if (inside_convex(hull, pts_[v], d, closed) && pts_[v] != guard) out.push_back(v);
    }
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool FloorIndex::sees_convex(const Point& guard, const std::vector<Point>& piece) const {
  const PointD gd = to_double(guard);
  for (const Point& p : piece)
    if (!sees(guard, gd, p, to_double(p))) return false;
  if (!has_holes_) return true;  // the hull's boundary lies in a simply connected floor
  // With holes: no hole may lie inside the hull. A hole inside has a vertex strictly inside,
  // or all its vertices on the hull's boundary and then an edge's midpoint strictly inside.
  const std::vector<Point> hull = hull_with(guard, piece);
  for (int v : vertices_inside_hull(guard, piece))
    if (v >= static_cast<int>(pts_.size()) - static_cast<int>(hole_vertices_.size())) return false;
  double xa = 1e300, ya = 1e300, xb = -1e300, yb = -1e300;
  for (const Point& p : hull) {
    const PointD d = to_double(p);
    xa = std::min(xa, d.x), ya = std::min(ya, d.y), xb = std::max(xb, d.x), yb = std::max(yb, d.y);
  }
  for (int v : hole_vertices_) {
    const PointD &d = pts_d_[v], &e = pts_d_[next_[v]];
    if (std::max(d.x, e.x) < xa || std::min(d.x, e.x) > xb || std::max(d.y, e.y) < ya || std::min(d.y, e.y) > yb) continue;
    const Point mid((pts_[v].x + pts_[next_[v]].x) / 2, (pts_[v].y + pts_[next_[v]].y) / 2);
    if (strictly_inside_convex(hull, mid, to_double(mid))) return false;
  }
  return true;
}

}  // namespace guardspeed::cover
