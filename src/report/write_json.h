#pragma once
/// @file write_json.h
/// Stage 6, report: the JSON report, schema "guardspeed-report/1".
#include <nlohmann/json.hpp>
#include <ostream>

#include "plan_types.h"

namespace guardspeed {

/// The report as JSON. Fields are in a fixed order; all but "timings_ms" are deterministic.
nlohmann::ordered_json report_to_json(const Report& report);

/// Writes report_to_json, indented, with a trailing newline.
void write_json(const Report& report, std::ostream& out);

}  // namespace guardspeed
