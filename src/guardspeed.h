#pragma once
/// @file guardspeed.h
/// The one header a program that uses guardspeed includes (installed as
/// <guardspeed/guardspeed.h>): solve a floor plan, read the proved plan, write its report.
///
///   #include <guardspeed/guardspeed.h>
///   guardspeed::SolveOptions options;
///   options.evader_speed = 2.0;                       // the intruder's top speed, m/s
///   const guardspeed::Report r = guardspeed::solve_file("plan.wkt", options);
///   // r.guards_total guards, the fastest at r.speed_ratio * r.evader_speed m/s, r.proved()
///   guardspeed::write_json(r, std::cout);
///
/// Errors in the input or the options throw guardspeed::Error (one line, naming the problem).
#include "error.h"
#include "merge/guard_front.h"
#include "merge/merge_cells.h"
#include "pipeline.h"
#include "report/write_json.h"
#include "report/write_svg.h"
#include "strategy/prove_strategy.h"
#include "strategy/strategy.h"
#include "strategy/verify_strategy.h"
#include "version.h"

namespace guardspeed {

/// The library's version, "major.minor.patch" (the same as GUARDSPEED_VERSION of the headers it
/// was built with).
const char* version();

}  // namespace guardspeed
