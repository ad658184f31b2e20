#pragma once
// The yardstick of bench_scaling: CGAL's constrained Delaunay triangulation of the polygon's
// vertices and edges, and nothing else (no checks, no inside marking, no extraction).
#include "types.h"

namespace guardspeed::bench {

/// Builds the CDT with the kernel guardspeed would use (Epick for double coordinates, Epeck
/// otherwise) and returns its number of faces, so the work cannot be optimised away.
std::size_t cgal_cdt_only(const Polygon& polygon);

}  // namespace guardspeed::bench
