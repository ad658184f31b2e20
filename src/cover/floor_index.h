#pragma once
/// @file floor_index.h
/// Exact sight tests in a whole floor plan (outer ring and holes), for the static cover: a
/// uniform grid of the boundary edges and vertices, floating-point filters, exact decisions.
#include <optional>
#include <vector>

#include "types.h"

namespace guardspeed::cover {

/// The closed floor of a validated polygon: its outer ring (counter-clockwise) minus the open
/// interiors of its holes (clockwise), so that the floor lies to the left of every directed edge.
class FloorIndex {
 public:
  explicit FloorIndex(const Polygon& polygon);

  /// Exact: the closed segment [a, b] lies in the closed floor (it may run along walls and through
  /// vertices: closed-set visibility, docs/model.md §2). \pre a and b are points of the floor.
  bool sees(const Point& a, const Point& b) const;
  bool sees(const Point& a, const PointD& ad, const Point& b, const PointD& bd) const;

  /// Exact: `guard` sees every point of the convex polygon `piece` (counter-clockwise, in the
  /// floor), that is, the convex hull of the piece and the guard lies in the floor.
  bool sees_convex(const Point& guard, const std::vector<Point>& piece) const;

  /// The floor's vertices (every ring) strictly inside the convex hull of `piece` and `guard`
  /// (`closed`: in the closed hull, the guard itself left out).
  std::vector<int> vertices_inside_hull(const Point& guard, const std::vector<Point>& piece, bool closed = false) const;

  /// The first point beyond `from` where the ray from `from` in the direction `to - from` meets a
  /// wall not through `from` (exact), or nothing when it meets none.
  std::optional<Point> shoot(const Point& from, const Point& to) const;

  /// The edges (by start vertex) whose closed segment holds p.
  std::vector<int> edges_containing(const Point& p) const;

  /// Every ring's vertices, outer ring first then each hole, as one list.
  const std::vector<Point>& vertices() const { return pts_; }
  const std::vector<PointD>& vertices_d() const { return pts_d_; }
  int size() const { return static_cast<int>(pts_.size()); }
  /// Next and previous vertex along the vertex's ring (the floor on the left).
  int next(int v) const { return next_[v]; }
  int prev(int v) const { return prev_[v]; }
  /// True when the floor's interior angle at v exceeds pi.
  bool reflex(int v) const { return reflex_[v]; }
  /// The number of rings (1 + holes).
  int rings() const { return rings_; }
  /// The smallest box of the floor, and a length for relative margins (its larger side).
  double scale() const { return scale_; }

 private:
  template <class F>
  void for_cells(double x0, double y0, double x1, double y1, F&& f) const;
  template <class F>
  void for_cells_on_segment(const PointD& a, const PointD& b, F&& f) const;
  bool in_wedge(int v, const Point& t, const PointD& td) const;

  std::vector<Point> pts_;
  std::vector<PointD> pts_d_;
  std::vector<int> next_, prev_;
  std::vector<char> reflex_;
  int rings_ = 1;
  bool has_holes_ = false;
  double x0_ = 0, y0_ = 0, cell_ = 1, scale_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> edge_cells_;    // edge v -> next(v), by grid cell
  std::vector<std::vector<int>> vertex_cells_;  // vertices, by grid cell
  std::vector<int> hole_vertices_;              // vertices of holes (for sees_convex)
};

/// The convex hull of a convex counter-clockwise polygon and one more point, counter-clockwise.
std::vector<Point> convex_hull_with(const Point& g, const std::vector<Point>& piece);

}  // namespace guardspeed::cover
