#pragma once
/// @file nest_outlines.h
/// Closed outlines (a drawing's walls, each a ring on its own) to floor plans: an outline inside no
/// other is a plan's outer wall, an outline directly inside it one of its holes, an outline inside a
/// hole the outer wall of another plan (an island), and so on by depth.
#include <string>
#include <vector>

#include "types.h"

namespace guardspeed {

/// One closed outline, as drawn: its name (a DXF entity handle) and its vertices (a repeated
/// closing vertex allowed).
struct Outline {
  std::string name;
  std::vector<Point> ring;
};

/// The plans the outlines nest into, each named by its outer wall, in the order of the outer walls
/// in `outlines`. Exact: every test is a sign of rationals.
/// @throws Error naming `where` and both outlines when two cross or touch (overlapping rooms), or
/// an outline has fewer than 3 vertices.
std::vector<RawPolygon> nest_outlines(std::vector<Outline> outlines, const std::string& where);

}  // namespace guardspeed
