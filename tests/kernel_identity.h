#pragma once
// Test oracle: the kernel equals the intersection of the star regions (model §2), checked with
// CGAL's Boolean set operations on exact rings, independently of the clipping in star_region.cpp.
#include <string>
#include <vector>

#include "types.h"

namespace guardspeed::test {

/// Empty string when the identity holds for the piece `cycle`; otherwise what differs.
std::string kernel_identity_failure(const std::vector<Point>& points, const std::vector<int>& cycle);

/// Exact area of a simple ring (any orientation, absolute value).
Rational exact_area(const std::vector<Point>& ring);

}  // namespace guardspeed::test
