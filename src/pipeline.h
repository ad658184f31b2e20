#pragma once
/// @file pipeline.h
/// The orchestrator that wires the stages: read -> validate -> triangulate -> partition ->
/// analyse/plan -> verify -> merge -> (static cover); the data it hands on is in plan_types.h.
#include <optional>
#include <string>
#include <vector>

#include "cover/static_cover.h"
#include "plan_types.h"
#include "types.h"

namespace guardspeed {

/// The static cover of a floor as `solve` computes it for PlanChoice kCover and kFewest.
struct CoverOutcome {
  std::optional<cover::StaticCover> cover;  ///< unset when it was not tried (`note` says why)
  std::string check;                        ///< check_cover_proof's verdict ("" when it holds)
  std::string note;                         ///< why it cannot be delivered ("" when it can)
  double ms = 0;
  bool ok() const { return cover && cover->verdict == cover::CoverVerdict::kProved && check.empty(); }
};
/// With `mobile` (a cell plan's proved mobile cells, as triangles of `floor`'s triangulation): a
/// mixed plan. Offers are dropped (and `note` says so) when that triangulation is not theirs.
CoverOutcome compute_static_cover(const Polygon& floor, const SolveOptions& options, const ProgressFn& progress = {},
                                  std::vector<cover::MobileCellOffer> mobile = {},
                                  const Triangulation* mobile_triangulation = nullptr);

/// The proved single-guard mobile cells a mixed plan may use, as offers to the static cover (their
/// pieces' triangles, their speed): the merged cell plan's own, then its other candidates
/// (report.mobile_candidates, merge_report's). They may overlap. `source` gets, per offer, the
/// id of `report.cells` it is, or -1 - its id in report.mobile_candidates.
std::vector<cover::MobileCellOffer> mobile_cell_offers(const Report& report, std::vector<int>* source = nullptr);

/// A cover's system speed ratio: the largest of its chosen mobile cells' (`offer_speed`, per offer)
/// and its patrols' (0 for an all-static cover).
double cover_speed_ratio(const cover::StaticCover& cover, const std::vector<double>& offer_speed);

/// The floor a report's plan stands on: the input's rings (with holes, before they were cut).
Polygon report_floor(const Report& report);

/// Runs every stage on the one plan of a file (options.input may pick it from many).
/// @throws Error for unreadable or invalid input, a file of many plans, and bad options.
Report solve_file(const std::string& path, const SolveOptions& options, const ProgressFn& progress = {});

/// Runs every stage on each plan of a file (a layer, a FeatureCollection, a MULTIPOLYGON's parts,
/// a drawing's outlines: one report each, in the file's order; a file of one plan: one report).
/// Every plan is read and validated before the first is planned.
/// @throws Error for unreadable or invalid input (naming the plan) and bad options.
std::vector<Report> solve_file_plans(const std::string& path, const SolveOptions& options,
                                     const ProgressFn& progress = {});

/// Runs the stages after reading on an already validated polygon.
Report solve_polygon(Polygon polygon, const SolveOptions& options, const ProgressFn& progress = {});

}  // namespace guardspeed
