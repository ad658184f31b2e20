#pragma once
/// @file visibility_polygon.h
/// Visibility polygons of interior points of a floor plan (outer ring and holes), exact: CGAL's
/// triangular expansion on the exact kernel, queried only at points strictly inside the floor
/// (its open bugs concern queries at vertices and on edges, docs/static_cover.md).
#include <memory>
#include <vector>

#include "types.h"

namespace guardspeed::cover {

/// One visibility polygon: its exact ring (counter-clockwise) and the ring's doubles.
struct VisibilityPolygon {
  std::vector<Point> ring;
  std::vector<PointD> ring_d;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the doubles' bounding box
};

/// Answers visibility queries in one floor plan; build once, query many times (not thread-safe:
/// one per thread).
class VisibilityOracle {
 public:
  explicit VisibilityOracle(const Polygon& polygon);
  ~VisibilityOracle();
  VisibilityOracle(const VisibilityOracle&) = delete;
  VisibilityOracle& operator=(const VisibilityOracle&) = delete;

  /// The closed set of floor points that `q` sees. \pre q lies strictly inside the floor.
  VisibilityPolygon visibility(const Point& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace guardspeed::cover
