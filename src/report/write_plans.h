#pragma once
/// @file write_plans.h
/// Stage 9, report: a file of many plans (a layer of buildings, a FeatureCollection, a
/// MULTIPOLYGON's parts) as one JSON report, schema "guardspeed-plans/1" (docs/plans.schema.json):
/// a total and one guardspeed-report/1 per plan; and as one GeoJSON, each feature tagged with its
/// plan.
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "plan_types.h"
#include "report/write_json.h"

namespace guardspeed {

/// The delivered plan's mobile guards (a cell plan's mobile cells, a mixed plan's).
int mobile_guards(const Report& report);

/// The totals over the plans: plans, proved, guards (static, mobile), the paper's partition's
/// guards, the largest speed ratio and the guard speed (rounded up), the verdict.
nlohmann::ordered_json plans_total(const std::vector<Report>& reports);

/// {"schema", "input", "total", "plans": [report, ...]}, each plan's report as write_json writes
/// it at `detail` (streamed one plan at a time).
void write_plans_json(const std::vector<Report>& reports, std::ostream& out, ReportDetail detail = ReportDetail::kFull);

/// Every plan's features in one FeatureCollection: each with a "plan" property (the plan's name)
/// first, ids unique across the file; the CRS when every plan has the same one.
nlohmann::ordered_json plans_to_geojson(const std::vector<Report>& reports);

}  // namespace guardspeed
