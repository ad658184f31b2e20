#pragma once
/// @file generate_polygon.h
/// Seeded random simple polygons with integer coordinates, for tests and benchmarks.
#include <cstdint>
#include <string>

#include "types.h"

namespace guardspeed {

/// A random star-shaped polygon around the origin: n sorted random angles, random radii in
/// [radius/20, radius]. Redraws until the rounded polygon is simple (proved by triangulating it).
Polygon random_star_polygon(int n, std::uint64_t seed, double radius = 1e7);

/// A random star-shaped polygon around the origin with exactly n vertices, simple by
/// construction at any size and radius (1 to 1e15): random points at radii in
/// [radius/20, radius] on a grid of 2^30 steps over the radius (dyadic coordinates, exact as
/// doubles), sorted by their exact angle round the origin, one per direction, every turn round the
/// origin counter-clockwise and below pi. O(n log n).
Polygon star_polygon(int n, std::uint64_t seed, double radius = 1e7);

/// The polygon as WKT, `POLYGON((x y, ...), (hole), ...)`, every coordinate exact (integers, or
/// decimals of dyadic rationals). @throws Error for a coordinate without a finite decimal.
std::string polygon_wkt(const Polygon& polygon);

/// A random orthogonal comb: a bar 0 <= y <= 1 carrying `teeth` teeth of random widths, gaps and
/// heights; 4 * teeth vertices. Simple by construction.
Polygon random_comb_polygon(int teeth, std::uint64_t seed);

/// A room with pillars: a rectangle with `alcoves` rectangular alcoves off its long walls, and
/// a grid of `pillars` convex pillars (random triangles, squares or hexagons, rotated), each in
/// its own grid cell, so that rings never touch. Integer coordinates; validated.
Polygon random_pillared_room(int pillars, int alcoves, std::uint64_t seed);

/// A corridor round a core: a rectangular floor with alcoves off its walls and one rectangular
/// core (a hole) leaving a corridor all the way round, plus `pillars` pillars in the corridor's
/// wide side. Integer coordinates; validated.
Polygon random_corridor_loop(int alcoves, int pillars, std::uint64_t seed);

}  // namespace guardspeed
