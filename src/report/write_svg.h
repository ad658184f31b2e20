#pragma once
/// @file write_svg.h
/// Stage 6, report: an SVG picture of the partition and plans, kept out of the core.
#include <ostream>

#include "plan_types.h"

namespace guardspeed {

/// Draws the floor plan, pieces (distinct colours, with ids), cut diagonals, reflex vertices,
/// star regions (translucent), kernels, static guards and pieces that need a mobile guard, with
/// a legend. Sizes are in screen units, so a 2500-vertex plan stays readable.
void write_svg(const Report& report, std::ostream& out);

}  // namespace guardspeed
