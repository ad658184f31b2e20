#pragma once
/// @file merge_cells.h
/// Stage 8, merge: adjacent partition pieces whose union one guard can hold, proved, become one
/// guard cell, so that the plan uses fewer guards than the paper's one per piece.
///
/// A cell is a connected set of pieces (along their cut diagonals); its union is a simple
/// polygon, a union of triangles of the triangulation, so the hand-over of model §6 still
/// applies between cells. A set of two or more pieces is *feasible* when its union has a kernel
/// (a static guard, speed 0) or, where mobile merging is on, when a hub-and-spoke guard over its
/// reflex vertices is proved (prove_strategy) at a speed ratio no higher than the cap. A single
/// piece keeps its own proved plan (which may use more than one guard).
#include <optional>
#include <string>
#include <vector>

#include "plan_types.h"

namespace guardspeed {

/// The union of pieces `ids` of `partition` (connected along cut diagonals): its boundary,
/// counter-clockwise, starting at its smallest vertex; empty when they are not connected.
std::vector<int> union_cycle(const Partition& partition, const std::vector<int>& ids);

/// A point of the kernel of the sub-polygon `cycle` away from its boundary, proved exactly to see
/// all of it, or nullopt (no kernel, or one too thin to find in floating point).
std::optional<Point> kernel_point_fast(const std::vector<Point>& points, const std::vector<int>& cycle);
/// The same with the points' doubles given, for many sub-polygons of one set: doubles[i] is
/// frame_double(points[i], origin).
std::optional<Point> kernel_point_fast(const std::vector<Point>& points, const std::vector<PointD>& doubles,
                                       const Point& origin, const std::vector<int>& cycle);

MergeMethod parse_merge_method(const std::string& name);
std::string merge_method_name(MergeMethod method);

/// Forms the cells of a verified report in place (report.cells, guards_total, speed_ratio),
/// keeping the pieces' own plans in report.plans for comparison (partition_guards_total).
/// The cap on a merged mobile cell's V_g*/V_e is options.max_speed_ratio, else the partition's
/// own system ratio (merging then never raises the system speed).
///
/// With `candidates` (mixed plans, issue 21), also every cell one mobile guard holds, proved at a
/// speed within the cap: each connected set of at most options.merge_mobile_group pieces (a single
/// piece whose own plan is one mobile guard included), tightened like the kept cells. They overlap;
/// the delivered cells' mobile ones are among them.
void merge_report(Report& report, const SolveOptions& options, const ProgressFn& progress = {},
                  std::vector<MergedCell>* candidates = nullptr);

/// Re-forms report.cells so that `forced` (pairwise disjoint proved cells of the same partition,
/// e.g. merge_report's candidates) are among them: a cell that shares no piece with them stays,
/// the other pieces become cells of their own (their own plans, as the merge forms them). Returns
/// the indices of the forced cells in the new report.cells, in their order; guards_total and
/// speed_ratio are the new cells' (the hand-over is the caller's to re-check).
std::vector<int> reform_cells(Report& report, const SolveOptions& options, const std::vector<MergedCell>& forced);

}  // namespace guardspeed
