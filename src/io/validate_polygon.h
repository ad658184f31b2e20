#pragma once
/// @file validate_polygon.h
/// Stage 2, validate: checks a raw ring and normalises it to a counter-clockwise Polygon.
#include "types.h"

namespace guardspeed {

/// Coordinates beyond this magnitude are rejected as absurd (a report writes them as doubles).
constexpr double kMaxCoordinateMagnitude = 1e300;
/// A plan must span at least this much (its bounding box's longer side): a report's doubles
/// could not tell its vertices apart otherwise.
constexpr double kMinExtent = 1e-300;
/// A plan may lie at most this many times its span from the origin: doubles (the roadmaps, the
/// speed program, the proof's filters) hold about 16 digits.
constexpr double kMaxOffsetRatio = 1e15;
/// Plans spanning 2^-20 to 2^40 are planned as given; others are scaled exactly by a power of two
/// to span [1, 2) (Polygon::frame_exponent), so that no floating-point stage under- or overflows
/// and the plan is the same at any scale. Reports map every coordinate back.
constexpr int kMinPlainSpanExponent = -20, kMaxPlainSpanExponent = 40;

/// The default limit on the bits of an exact coordinate's numerator and of its denominator (in
/// lowest terms). Exact arithmetic costs grow with the bits: without a limit a small file of long
/// rationals buys minutes of CPU. The widest AGPLIB coordinate in the test data has 1073 bits.
constexpr int kDefaultMaxCoordinateBits = 2048;

/// Drops a repeated closing vertex, checks the ring and orients it counter-clockwise.
/// Collinear vertices are kept; a plan spanning less than 2^-20 or more than 2^40 is scaled by a
/// power of two (frame_exponent). Checks here: >= 3 (distinct) vertices, coordinate range,
/// consecutive and non-consecutive duplicates, a boundary that doubles back on itself,
/// not all collinear (zero area). Crossing and touching edges are found by triangulate_polygon (O(n log n)).
/// Vertices that differ exactly but are equal as doubles are refused (a report could not tell
/// them apart), and so is a coordinate with more than `max_coordinate_bits` bits.
/// @throws Error "<source>: <problem>" naming the vertices involved (input numbering).
Polygon validate_polygon(const RawPolygon& raw, int max_coordinate_bits = kDefaultMaxCoordinateBits);
/// The same, taking the ring over instead of copying it.
Polygon validate_polygon(RawPolygon&& raw, int max_coordinate_bits = kDefaultMaxCoordinateBits);

/// floor(log2(x)) for an exact x > 0.
int floor_log2(const Rational& positive);
/// Every coordinate times 2^k, exactly.
void scale_by_power_of_two(std::vector<Point>& ring, int k);

/// A point of the stages' frame in the input's coordinates (as doubles), for messages.
PointD input_coordinates(const Polygon& polygon, const Point& p);

/// "vertex 7 (3, 4.5)" in the input numbering, for messages.
std::string describe_vertex(const Polygon& polygon, int i);
/// "edge 7-8" (input numbering) for the edge from vertex i to i+1.
std::string describe_edge(const Polygon& polygon, int i);

}  // namespace guardspeed
