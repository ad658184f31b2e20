#pragma once
/// @file write_animation.h
/// An animated SVG (SMIL) of a simulation run: the floor plan, the guard cells and roadmaps,
/// the intruder (orange while its own piece's guard sees it, yellow while only another guard
/// does, red while none does) and every guard, looping.
#include <ostream>

#include "strategy/simulate.h"

namespace guardspeed {

void write_animation(const PolygonStrategy& strategy, const SimulationResult& run, std::ostream& out);

}  // namespace guardspeed
