#pragma once
/// @file validate_polygon.h
/// Stage 2, validate: checks a raw ring and normalises it to a counter-clockwise Polygon.
#include "types.h"

namespace guardspeed {

/// Coordinates beyond this magnitude are rejected as absurd for a floor plan.
constexpr double kMaxCoordinateMagnitude = 1e15;
/// A plan must span at least this much (its bounding box's longer side), so that squared lengths
/// stay far from floating-point underflow.
constexpr double kMinExtent = 1e-60;

/// Drops a repeated closing vertex, checks the ring and orients it counter-clockwise.
/// Collinear vertices are kept. Checks here: >= 3 (distinct) vertices, coordinate range,
/// consecutive and non-consecutive duplicates, a boundary that doubles back on itself,
/// not all collinear (zero area). Crossing and touching edges are found by triangulate_polygon (O(n log n)).
/// @throws Error "<source>: <problem>" naming the vertices involved (input numbering).
Polygon validate_polygon(const RawPolygon& raw);
/// The same, taking the ring over instead of copying it.
Polygon validate_polygon(RawPolygon&& raw);

/// "vertex 7 (3, 4.5)" in the input numbering, for messages.
std::string describe_vertex(const Polygon& polygon, int i);
/// "edge 7-8" (input numbering) for the edge from vertex i to i+1.
std::string describe_edge(const Polygon& polygon, int i);

}  // namespace guardspeed
