#pragma once
/// @file geodesic.h
/// Exact Euclidean shortest paths inside a piece (model §4): point to point, point to region and
/// region to region. Combinatorics (visibility, which path) are exact; lengths are doubles.
#include <vector>

#include "geometry/exact_geometry.h"
#include "types.h"

namespace guardspeed::roadmap {

/// Shortest paths inside one simple polygon (a piece), by the visibility graph of its vertices.
/// Visibility is closed (model §2): a segment may run along an edge or through a vertex.
class PieceGeodesics {
 public:
  /// @param ring the piece, counter-clockwise, exact.
  explicit PieceGeodesics(std::vector<Point> ring);

  /// True when the closed segment [a, b] lies in the piece.
  bool visible(const Point& a, const Point& b) const;

  /// The shortest path from a to b inside the piece (the segment itself when a sees b).
  /// \pre a and b lie in the piece.
  Path shortest_path(const Point& a, const Point& b) const;

  /// The shortest path between two regions inside the piece (a ring of 1 point is a point;
  /// rings of >= 3 points are closed polygons), minimising over both endpoints.
  /// The optimal path bends only at piece vertices; its first leg ends at a vertex of A or at
  /// the foot of a perpendicular on an edge of A, and likewise for B, so finitely many
  /// candidates, each checked for visibility exactly, contain the optimum.
  Path shortest_path(const std::vector<Point>& a, const std::vector<Point>& b) const;

  const std::vector<Point>& ring() const { return filtered_.points(); }

 private:
  /// Builds the visibility graph of the piece's vertices on first use (most legs are straight).
  void build_vertex_graph() const;

  FilteredRing filtered_;   // the ring, with cached doubles for visibility
  int m_;
  mutable bool graph_built_ = false;
  mutable std::vector<std::vector<double>> dist_;  // geodesic distances between piece vertices
  mutable std::vector<std::vector<int>> next_;     // next vertex on the shortest path
};

/// A common point of two regions (as in shortest_path), if they meet (closed sets).
std::optional<Point> common_point(const std::vector<Point>& a, const std::vector<Point>& b);

}  // namespace guardspeed::roadmap
