#pragma once
/// @file plan_types.h
/// The plain data the stages hand on: the options of a run (SolveOptions) and everything it
/// computed (Report), with their small helpers. The orchestrator (pipeline.h) fills a Report
/// stage by stage; the stages and the writers read it.
#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "cover/static_cover.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "ompl_roadmap.h"
#include "partition/cut_holes.h"
#include "speed_program.h"
#include "strategy/strategy.h"
#include "strategy/verify_strategy.h"
#include "types.h"

namespace guardspeed {

/// How guard cells are formed from the partition's pieces (merge_cells.h).
enum class MergeMethod {
  kNone,        ///< one cell per piece (the paper's partition)
  kGreedy,      ///< grow cells by adjacent pieces while the union stays feasible
  kOptimal,     ///< fewest cells: a tree dynamic program over connected sets of pieces
  kExhaustive,  ///< fewest cells over every way to cut the piece tree (small instances only)
};

/// Which plan `solve` delivers.
enum class PlanChoice {
  kAuto,    ///< kFewest when every guard must be static (max_speed_ratio 0), else kCells
  kCells,   ///< guard cells: each guard owns a union of partition pieces (mobile guards allowed)
  kCover,   ///< the static cover: static guards that share what they see (the art gallery problem)
  kFewest,  ///< both; the proved plan with fewer guards, then the lower speed (the cells on a tie)
};

struct SolveOptions {
  double evader_speed = 1.0;                   ///< V_e, > 0 and finite
  PartitionRule rule = PartitionRule::kHybrid;
  std::optional<InputFormat> format;           ///< overrides the file extension
  solvers::SolverKind solver = solvers::SolverKind::kClosedForm;
  /// Re-plan every leg with an OMPL planner (for comparing roadmap choices); exact otherwise.
  std::optional<roadmap::OmplOptions> ompl;
  /// Stages are reported to the progress callback for polygons of at least this many vertices
  /// (0: always).
  int progress_min_vertices = 20000;
  /// Also solve the joint program: hub and spoke ends move too (model §5).
  bool joint = false;
  /// Verify every piece's strategy (model §6); re-plan the pieces that fail.
  bool verify = true;
  bool replan = true;
  VerifyOptions verify_options;
  /// Merge pieces into guard cells (after verification; needs it).
  MergeMethod merge = MergeMethod::kOptimal;
  /// Cap on a merged mobile cell's V_g*/V_e; unset: the partition's own system ratio. Pieces
  /// above the cap get static guards instead.
  std::optional<double> max_speed_ratio;
  int merge_group = 6;          ///< pieces per cell the optimal merge considers
  bool merge_mobile = true;     ///< try a mobile guard on unions without a kernel
  int merge_mobile_group = 3;   ///< ... of at most this many pieces
  int merge_max_reflex = 5;     ///< ... with at most this many reflex vertices (and pieces + 2)
  /// Worker threads for verification and merging; 0: one per core (at most 8). The results do
  /// not depend on it.
  int threads = 0;
  /// Holes: which diagonals cut them open; unset: both choices are planned and the plan with
  /// fewer guards (then the lower speed) is kept (docs/holes.md).
  std::optional<HoleCuts> hole_cuts;
  /// Plan with every partition rule that applies (hybrid, fewest-arcs up to its vertex cap,
  /// leaf-rooted, and orthogonal for an orthogonal polygon without holes) and keep the proved plan with the fewest
  /// guards, then the lowest speed, then the earlier rule (`--partition-rule best`); `rule` is
  /// then ignored.
  bool best_rule = false;
  /// Which plan to deliver, and the static cover's own options and limits.
  PlanChoice plan = PlanChoice::kAuto;
  cover::StaticCoverOptions cover;
  /// The static cover runs for plans of at most this many vertices (every ring); a larger plan
  /// gets the cell plan, and the report says so.
  int cover_max_vertices = 5000;
  /// Stop with TimeLimitError (stop.h) after this many seconds (0: no limit). A caller that has
  /// installed its own StopToken (the command line does) sets its limit there instead.
  double time_limit_seconds = 0;
  /// Bits allowed in an exact coordinate's numerator and denominator (validate_polygon.h).
  int max_coordinate_bits = kDefaultMaxCoordinateBits;
  /// The plan's length unit (m, cm, mm, km, ft, in; "" unstated): a label for the writers' scale
  /// bars and the report, which never changes a number.
  std::string units;
  /// The plan's coordinate reference system as "EPSG:<code>" ("" unstated): written into the
  /// GeoJSON output and the report; a label, the plan is planned in its own coordinates.
  std::string crs;
  /// Which plans of a file of many are read (io/read_polygon.h's InputSelection): the GIS layer
  /// (or DXF layer), one plan by name, the property that names plans.
  InputSelection input;
};

/// `units` checked: "", m, cm, mm, km, ft or in. @throws Error for any other.
void check_units(const std::string& units);

/// "auto", "cells", "cover", "fewest". @throws Error for any other name.
PlanChoice parse_plan_choice(const std::string& name);

/// The plan choice `options` resolves to (kAuto resolved).
PlanChoice resolved_plan(const SolveOptions& options);

/// One rule's plan, tried by SolveOptions::best_rule.
struct RuleTrial {
  PartitionRule rule = PartitionRule::kHybrid;
  int guards_total = 0;
  double speed_ratio = 0;
  bool proved = false;
};

/// The worker threads `options` asks for (threads, or one per core, at most 8).
int worker_threads(const SolveOptions& options);

/// What the joint program did for one mobile guard.
struct JointReport {
  double fixed_ratio = 0;   ///< the fixed roadmap's optimum
  double ipopt_ratio = 0;   ///< Ipopt's answer after exact verification (never above fixed)
  double nlopt_ratio = 0;   ///< NLopt SLSQP's, verified the same way (the cross-check)
  std::string ipopt_status, nlopt_status;
};

/// The mobile guard of a piece (or of the big side of a split 9-gon): roadmap and speed.
struct MobilePlan {
  int part = 0;  ///< which part of a split piece (0 otherwise)
  Roadmap roadmap;
  solvers::SpeedProgram program;
  solvers::SpeedSolution speed;        ///< from the chosen solver
  double closed_form_ratio = 0;        ///< the reference optimum, whatever solver was chosen
  double exact_roadmap_ratio = 0;      ///< closed-form ratio of the exact roadmap (OMPL runs)
  int ompl_fallbacks = 0;              ///< legs OMPL did not solve in budget (kept exact)
  std::optional<JointReport> joint;    ///< with --joint
};

struct StageTimings {
  double read_ms = 0, triangulate_ms = 0, partition_ms = 0, analyse_ms = 0, plan_ms = 0, verify_ms = 0, merge_ms = 0;
  double cover_ms = 0;  ///< the static cover, when computed
  StageTimings& operator+=(const StageTimings& o) {
    read_ms += o.read_ms, triangulate_ms += o.triangulate_ms, partition_ms += o.partition_ms;
    analyse_ms += o.analyse_ms, plan_ms += o.plan_ms, verify_ms += o.verify_ms, merge_ms += o.merge_ms;
    cover_ms += o.cover_ms;
    return *this;
  }
};

/// A guard cell of the delivered plan: one piece with its own proved plan (one guard or more), or
/// a union of adjacent pieces held by one guard, static or mobile, proved.
struct MergedCell {
  std::vector<int> pieces;       ///< partition piece ids, ascending
  std::vector<int> vertices;     ///< the union's boundary, counter-clockwise
  std::vector<GuardCell> guards; ///< one per guard, each with the sub-polygon it watches
  double speed_ratio = 0;        ///< the largest V_g*/V_e of its guards
  CellCheck check;               ///< its proof (a single piece: the piece's verification)
  bool merged() const { return pieces.size() > 1; }
};

/// Everything one run computed, handed to the writers.
struct Report {
  std::string path;
  std::string plan_name;  ///< the plan's name in a file of many (Polygon::name); "" for a file of one
  std::string plan_name_field;  ///< the property plans were named by (InputSelection::name_field)
  InputFormat format = InputFormat::kPol;
  /// The polygon the stages worked on: the input ring, or with holes the cut polygon (every
  /// piece, cell and guard indexes its vertices; `cut->origin` maps them to the input's).
  Polygon polygon;
  /// Holes only: the rings as given, the cuts, and the cut polygon's numbering.
  std::optional<CutPolygon> cut;
  /// Holes only: per piece, whether it lies on a loop round a hole (its guards are static).
  std::vector<char> loop_pieces;
  int holes = 0;                 ///< h
  /// The stages' coordinates are the input's times 2^frame_exponent (Polygon::frame_exponent);
  /// the writers map every coordinate, length and area back.
  int frame_exponent = 0;
  int input_vertices = 0;        ///< n: every ring's vertices
  int holes_cut_bound = 0;       ///< floor((n + 2h) / 3): the cut polygon's Chvatal bound
  int holes_static_bound = 0;    ///< floor((n + h) / 3): static guards with holes (Hoffmann et al.)
  int wrap_splits = 0;           ///< pieces split because they passed through a point twice
  int loop_static_pieces = 0;    ///< pieces on loops whose mobile plan became static guards
  double evader_speed = 1.0;
  std::string units;             ///< the plan's length unit as stated (SolveOptions::units; "" unstated)
  std::string crs;               ///< "EPSG:<code>" as stated (SolveOptions::crs; "" unstated)
  PartitionRule rule = PartitionRule::kHybrid;
  std::vector<RuleTrial> rule_trials;  ///< with best_rule: every rule's plan, in the order tried
  Triangulation triangulation;
  Partition partition;
  std::vector<PiecePlan> plans;  ///< one per partition piece, same order
  std::vector<std::vector<MobilePlan>> mobile;  ///< per piece: its mobile guard, if any
  solvers::SolverKind solver = solvers::SolverKind::kClosedForm;
  double speed_ratio = 0;        ///< system V_g* / V_e: the maximum over pieces
  int guards_total = 0;
  int chvatal_bound = 0;         ///< floor(n / 3), n counting every ring's vertices
  /// The orthogonal rule (model §7) only: the convex quadrilaterals (counter-clockwise vertex
  /// indices; quadrilateral k is triangles 2k and 2k + 1 of `triangulation`), and floor(n / 4).
  std::vector<std::array<int, 4>> quadrilaterals;
  int orthogonal_bound = 0;
  /// Per piece: the verdict of verification (model §6), and what re-planning changed.
  std::vector<PieceVerification> verification;
  double paper_speed_ratio = 0;  ///< system V_g* / V_e before re-planning
  int paper_guards_total = 0;    ///< guard count before re-planning
  /// The delivered plan's cells (empty without verification: the pieces are the cells), and the
  /// partition's own plan beside it: its guard count and system ratio after re-planning.
  std::vector<MergedCell> cells;
  int partition_guards_total = 0;
  double partition_speed_ratio = 0;
  double speed_cap = 0;          ///< the cap merged mobile cells were held to
  MergeMethod merge = MergeMethod::kNone;
  long merge_candidates = 0;     ///< sets of pieces the merge tested
  long merge_mobile_tried = 0;   ///< of which with a mobile guard
  /// The static cover, when one was computed (PlanChoice kCover or kFewest), and whether it is
  /// the delivered plan. Then `guards_total` and `speed_ratio` are the cover's (0), and
  /// `cell_guards_total` the cell plan's beside it.
  std::optional<cover::StaticCover> static_cover;
  bool cover_delivered = false;
  std::string cover_check;       ///< check_cover_proof's verdict on the cover ("" when it holds)
  std::string cover_note;        ///< why the cover was asked for and not delivered ("" otherwise)
  /// A mixed plan (the static cover with proved mobile cells): those cells, as indices into
  /// `cells`; empty for a static cover. Where they are not all the cell plan's own, `cells` is
  /// re-formed round them (reform_cells): every piece still in one proved cell, and
  /// `cell_guards_total` the cell plan's count as merged.
  std::vector<int> cover_mobile_cells;
  /// With PlanChoice kFewest, between the cell plan and the mixed plan: every proved mobile cell
  /// the merge could form (merge_report's candidates) to offer the cover. Not written; emptied
  /// once the plan is chosen.
  std::vector<MergedCell> mobile_candidates;
  int cell_guards_total = 0;
  double cell_speed_ratio = 0;
  /// "cells", "static-cover" or "mixed" (a delivered cover with mobile cells or patrols).
  const char* plan_kind() const;
  /// Whether cell `cell`'s own guards are the delivered plan's: every cell of a cell plan, only
  /// the mobile cells of a delivered cover.
  bool cell_in_plan(int cell) const {
    return !cover_delivered ||
           std::find(cover_mobile_cells.begin(), cover_mobile_cells.end(), cell) != cover_mobile_cells.end();
  }
  /// Patrols of the delivered cover (0 for a cell plan).
  int cover_patrols() const { return cover_delivered && static_cover ? static_cast<int>(static_cover->patrols.size()) : 0; }
  /// True when the delivered plan is proved: every cell (and the hand-over premises), or the
  /// static cover and its independent check.
  bool proved() const;
  StageTimings timings;
  /// The hand-over premises of model §6 across the cells' diagonals (check_handover): "" when
  /// they hold, else what fails; checked with the pieces.
  std::string handover;
  /// Pieces with the given verdict.
  int count(VerifyStatus status) const;
  /// Pieces that re-planning changed (smaller zones or more guards).
  int replanned() const;
};

/// Called with a short message at each stage (and every few thousand pieces).
using ProgressFn = std::function<void(const std::string&)>;

/// Throws Error when an option is out of range (speed <= 0, NaN, infinite).
void check_options(const SolveOptions& options);

/// The speed ratio of a piece's plan: the maximum over its mobile guards (0 when static).
double piece_speed_ratio(const std::vector<MobilePlan>& mobile);

}  // namespace guardspeed
