#pragma once
/// @file write_json.h
/// Stage 6, report: the JSON report, schema "guardspeed-report/1".
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "plan_types.h"

namespace guardspeed {

/// The report as JSON. Fields are in a fixed order; all but "timings_ms" are deterministic.
nlohmann::ordered_json report_to_json(const Report& report);

/// How much a written report holds: everything (full), everything but the pieces (cells), or the
/// counts, guards, speeds and verdicts without any per-piece or per-cell list (summary).
enum class ReportDetail { kFull, kCells, kSummary };

/// "full", "cells", "summary". @throws Error for any other name.
ReportDetail parse_report_detail(const std::string& name);

/// Writes the report, indented, with a trailing newline: at kFull exactly report_to_json's text,
/// streamed (pieces and cells made and written one at a time, so a large plan's report never
/// sits in memory whole); kCells and kSummary add "detail" and "counts" and leave lists out.
void write_json(const Report& report, std::ostream& out, ReportDetail detail = ReportDetail::kFull);

}  // namespace guardspeed
