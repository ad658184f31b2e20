#pragma once
// Helpers shared by the tests: shared data, exact rings, triangulation enumeration.
#include <random>
#include <string>
#include <vector>

#include "pipeline.h"
#include "types.h"

namespace guardspeed::test {

/// Options that stop after planning: the paper's plan, unverified (for tests of the stages
/// before verification).
SolveOptions paper_plan();

/// Absolute path of a file under GUARDSPEED_DATA_DIR (tests/data/polygons).
std::string data_path(const std::string& relative);

/// Every shared polygon file without holes (relative paths), in a fixed order.
std::vector<std::string> shared_simple_polygons();

/// Reads and validates a polygon file.
Polygon load(const std::string& path);

/// A polygon from exact points given as integer or p/q strings, e.g. {"0","0","10","0",...}.
Polygon polygon_from(const std::vector<std::pair<std::string, std::string>>& coords);

/// Every triangulation of a convex n-gon with vertices 0..n-1 (counter-clockwise triangles).
std::vector<Triangulation> all_convex_triangulations(int n);

/// The fan triangulation from vertex 0.
Triangulation fan_triangulation(int n);

/// The cycle 0, 1, ..., n-1 (a whole polygon as one piece).
std::vector<int> iota_cycle(int n);

/// Plain exact predicates, independent of src/exact_geometry: orientation sign, a point on a
/// closed segment, a point in a closed ring (+1 in, 0 on, -1 out), a closed segment in a closed
/// ring.
int reference_orientation(const Point& a, const Point& b, const Point& c);
bool reference_on_segment(const Point& a, const Point& b, const Point& p);
int reference_locate(const std::vector<Point>& ring, const Point& p);
bool reference_segment_inside(const std::vector<Point>& ring, const Point& p, const Point& q);
/// Two convex counter-clockwise polygons with disjoint interiors.
bool separated(const std::vector<Point>& a, const std::vector<Point>& b);
/// x lies in the convex hull of a finite set.
bool in_hull(const std::vector<Point>& set, const Point& x);

/// Exact points of a piece.
std::vector<Point> ring_of(const Polygon& polygon, const std::vector<int>& cycle);

}  // namespace guardspeed::test

namespace guardspeed::test {

/// Checks the combinatorial contract of a partition (model §1) with gtest assertions: triangles
/// used once each, piece cycles are the boundaries of their triangles, 6-9 edges but for at most
/// one leftover of 3-5, additivity n - 2 = sum (m - 2), cut diagonals shared by two pieces.
void expect_valid_partition(int n, const Triangulation& tri, const Partition& partition,
                            const std::string& label);

}  // namespace guardspeed::test
