#pragma once
/// @file write_html.h
/// Stage 6, report: the interactive viewer, one self-contained HTML page (no network): the plan
/// with pan and zoom, cells coloured, guards, roadmaps and zones, a cell's guard, speed, pieces
/// and proof on click, a scale bar in the plan's units, and a simulation played back.
#include <ostream>

#include <nlohmann/json.hpp>

#include "plan_types.h"
#include "strategy/simulate.h"

namespace guardspeed {

/// What the page draws (schema guardspeed-viewer/1), in the input's coordinates: the rings, the
/// delivered plan's cells with their guards (spokes, shadow rays, radii, pockets), the static
/// cover when it is delivered, and `run`'s frames (at most 1500, evenly kept) when given. Proved
/// speeds are also given as text rounded up, so the page never shows less than the bound.
nlohmann::json viewer_data(const Report& report, const SimulationResult* run = nullptr);

/// The page: viewer_data embedded in the viewer's HTML, CSS and JavaScript.
void write_html(const Report& report, const SimulationResult* run, std::ostream& out);

}  // namespace guardspeed
