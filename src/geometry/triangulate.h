#pragma once
/// @file triangulate.h
/// Stage 3, triangulate: diagonals only, no Steiner points (model §1), with CGAL's constrained
/// Delaunay triangulation. It also proves the boundary simple.
#include "types.h"

namespace guardspeed {

/// Triangulates a validated polygon. O(n log n) expected.
/// Uses exact predicates on doubles when every coordinate is a double, exact rationals otherwise.
/// @throws Error "<source>: self-intersecting boundary: edge a-b crosses edge c-d" or
///         "...: self-touching boundary: vertex v lies on edge a-b".
/// \post n - 2 counter-clockwise triangles.
/// With holes, every ring is a constraint and the triangles index the outer ring's vertices, then
/// each hole's in order (N vertices in all, N + 2h - 2 triangles). It also checks the rings
/// exactly: none crosses or touches another, every hole lies strictly inside the outer ring and
/// outside every other hole (one-line errors naming the rings and the point).
Triangulation triangulate_polygon(const Polygon& polygon);

/// True when every coordinate of the polygon is exactly a double.
bool coordinates_are_doubles(const Polygon& polygon);

}  // namespace guardspeed
