#include "pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <tuple>

#include "error.h"
#include "stop.h"
#include "exact_roadmap.h"
#include "geometry/exact_geometry.h"
#include "geometry/star_region.h"
#include "geometry/triangulate.h"
#include "io/read_polygon.h"
#include "io/validate_polygon.h"
#include "joint_program.h"
#include "merge/merge_cells.h"
#include "partition/group_quadrilaterals.h"
#include "partition/partition.h"
#include "partition/quadrilateralize.h"
#include "strategy/plan_guards.h"
#include "strategy/prove_strategy.h"
#include "strategy/replan.h"
#include "strategy/plan_mobile_guard.h"

namespace guardspeed {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// A stage boundary: the time limit's message names the stage, the run stops here if it must,
/// and the progress callback hears of it.
void say(const ProgressFn& progress, const std::string& message) {
  set_stop_stage(message);
  check_stop();
  if (progress) progress(message);
}

/// The run's own StopToken when `options` has a time limit and the caller installed none.
struct OwnStop {
  std::optional<StopToken> token;
  std::optional<StopScope> scope;
  explicit OwnStop(const SolveOptions& options) {
    if (current_stop() || !(options.time_limit_seconds > 0)) return;
    token.emplace(options.time_limit_seconds);
    scope.emplace(&*token);
  }
};

/// With holes, model §6's hand-over needs two more premises (docs/holes.md): every cell is a
/// simple polygon (no point twice on its boundary), and every cell with a piece on a loop round a
/// hole has static guards only. "" when both hold, else what fails.
std::string check_hole_loops(const Report& r) {
  for (std::size_t c = 0; c < r.cells.size(); ++c) {
    const MergedCell& cell = r.cells[c];
    if (passes_a_point_twice(cell.vertices, r.cut->origin))
      return "cell " + std::to_string(c) + " passes through a point twice";
    const bool loop = std::any_of(cell.pieces.begin(), cell.pieces.end(),
                                  [&](int p) { return !r.loop_pieces.empty() && r.loop_pieces[p]; });
    if (loop && std::any_of(cell.guards.begin(), cell.guards.end(),
                            [](const GuardCell& g) { return g.kind == GuardKind::kMobile; }))
      return "cell " + std::to_string(c) + " lies on a loop round a hole but has a mobile guard";
  }
  return "";
}

}  // namespace

CoverOutcome compute_static_cover(const Polygon& polygon, const SolveOptions& options, const ProgressFn& progress_in,
                                  std::vector<cover::MobileCellOffer> mobile, const Triangulation* mobile_triangulation) {
  CoverOutcome out;
  int n = polygon.size();
  for (const auto& hole : polygon.holes) n += static_cast<int>(hole.size());
  const ProgressFn quiet;
  const ProgressFn& progress = n >= options.progress_min_vertices ? progress_in : quiet;
  if (!options.verify) {
    out.note = "the static cover needs verification (its proof); drop --no-verify";
    return out;
  }
  if (n > options.cover_max_vertices) {
    out.note = "the static cover was not tried: " + std::to_string(n) + " vertices, above --cover-max-vertices " +
               std::to_string(options.cover_max_vertices);
    return out;
  }
  const auto t0 = Clock::now();
  say(progress, "static cover of " + std::to_string(n) + " vertices");
  const Triangulation floor_triangles = triangulate_polygon(polygon);
  if (!mobile.empty() && (!mobile_triangulation || mobile_triangulation->triangles != floor_triangles.triangles))
    mobile.clear();  // the cells stand on another triangulation (holes cut open, quadrilaterals)
  cover::StaticCoverOptions co = options.cover;
  co.threads = worker_threads(options);
  out.cover = cover::solve_static_cover(polygon, floor_triangles, co, [&](const std::string& m) { say(progress, m); },
                                        mobile);
  if (out.cover->verdict == cover::CoverVerdict::kProved) {
    out.check = cover::check_cover_proof(polygon, floor_triangles, *out.cover);
    if (!out.check.empty()) out.note = "the static cover's proof did not check: " + out.check;
  } else {
    out.note = "the static cover did not finish (" + out.cover->reason + ")";
  }
  out.ms = ms_since(t0);
  return out;
}

std::vector<cover::MobileCellOffer> mobile_cell_offers(const Report& r, std::vector<int>* source) {
  std::vector<cover::MobileCellOffer> offers;
  const auto offer = [&](const MergedCell& c, int from) {
    cover::MobileCellOffer o;
    for (int p : c.pieces)
      for (int t : r.partition.pieces[p].triangles) o.triangles.push_back(t);
    o.speed_ratio = c.speed_ratio;
    offers.push_back(std::move(o));
    if (source) source->push_back(from);
  };
  const auto one_mobile = [](const MergedCell& c) {
    return c.guards.size() == 1 && c.guards[0].kind == GuardKind::kMobile && c.check.ok();
  };
  std::vector<std::vector<int>> own;  // the cell plan's mobile cells, by their pieces
  for (std::size_t i = 0; i < r.cells.size(); ++i)
    if (one_mobile(r.cells[i])) {
      offer(r.cells[i], static_cast<int>(i));
      own.push_back(r.cells[i].pieces);
    }
  std::sort(own.begin(), own.end());
  for (std::size_t i = 0; i < r.mobile_candidates.size(); ++i) {
    const MergedCell& c = r.mobile_candidates[i];
    if (one_mobile(c) && !std::binary_search(own.begin(), own.end(), c.pieces)) offer(c, -1 - static_cast<int>(i));
  }
  return offers;
}

double cover_speed_ratio(const cover::StaticCover& c, const std::vector<double>& offer_speed) {
  double speed = 0;
  for (int m : c.mobile_cells) speed = std::max(speed, offer_speed.at(m));
  for (const cover::Patrol& p : c.patrols) speed = std::max(speed, p.speed_ratio);
  return speed;
}

Polygon report_floor(const Report& r) {
  if (!r.cut) return r.polygon;
  Polygon floor = r.polygon;
  floor.vertices = r.cut->outer;
  floor.holes = r.cut->holes;
  return floor;
}

namespace {
Report solve_cell_plan(Polygon polygon, const SolveOptions& options, const ProgressFn& progress_in);
}  // namespace

Report solve_polygon(Polygon polygon, const SolveOptions& options, const ProgressFn& progress_in) {
  check_options(options);
  const OwnStop stop(options);
  const PlanChoice plan = resolved_plan(options);
  if (plan == PlanChoice::kCells) {
    Report r = solve_cell_plan(std::move(polygon), options, progress_in);
    r.cell_guards_total = r.guards_total, r.cell_speed_ratio = r.speed_ratio;
    return r;
  }
  // The static cover works on the floor as given (holes and all); the cell plan beside it. With
  // `fewest` the cell plan's proved mobile cells are offered to it: a mixed plan.
  const Polygon floor = polygon;
  Report r = solve_cell_plan(std::move(polygon), options, progress_in);
  r.cell_guards_total = r.guards_total, r.cell_speed_ratio = r.speed_ratio;
  std::vector<cover::MobileCellOffer> offers;
  std::vector<int> offer_source;  // per offer: an id of r.cells, or -1 - an id of r.mobile_candidates
  if (plan == PlanChoice::kFewest && !r.cut && r.proved()) offers = mobile_cell_offers(r, &offer_source);
  std::vector<double> offer_speed;
  for (const cover::MobileCellOffer& o : offers) offer_speed.push_back(o.speed_ratio);
  // Patrols (mobile guards on a segment between two static positions) at the merge's own cap.
  SolveOptions cover_options = options;
  if (plan == PlanChoice::kFewest && r.proved() && r.speed_cap > 0) cover_options.cover.patrol_speed_cap = r.speed_cap;
  CoverOutcome outcome = compute_static_cover(floor, cover_options, progress_in, std::move(offers), &r.triangulation);
  r.timings.cover_ms = outcome.ms;
  r.cover_check = outcome.check;
  r.cover_note = outcome.note.empty() ? "" : outcome.note + "; the cell plan is delivered";
  if (outcome.ok()) {
    const cover::StaticCover& c = *outcome.cover;
    const double speed = cover_speed_ratio(c, offer_speed);
    const int g = c.total_guards();
    // It wins unless the cells need fewer guards, or as few at no higher speed.
    const bool cells_better = r.proved() && (r.guards_total < g || (r.guards_total == g && r.speed_ratio <= speed));
    if (plan == PlanChoice::kCover || !cells_better) {
      std::vector<int> cells;
      std::vector<MergedCell> forced;
      bool own = true;  // every chosen mobile cell is one of the cell plan's
      for (int m : c.mobile_cells) {
        const int from = offer_source.at(m);
        own = own && from >= 0;
        cells.push_back(from);
        forced.push_back(from >= 0 ? r.cells.at(from) : r.mobile_candidates.at(-1 - from));
      }
      if (!own) {
        // The cells round the chosen ones: each piece in one proved cell, as the certificate needs.
        cells = reform_cells(r, options, forced);
        r.handover = check_handover(r.polygon.size(), guard_cells(r));
        if (!r.handover.empty()) throw Error("internal error: the cells re-formed round a mixed plan's: " + r.handover);
      }
      r.cover_delivered = true;
      r.cover_mobile_cells = cells;
      r.guards_total = g;
      r.speed_ratio = speed;
    }
  }
  r.mobile_candidates.clear();
  r.mobile_candidates.shrink_to_fit();
  r.static_cover = std::move(outcome.cover);
  return r;
}

namespace {

Report solve_cell_plan(Polygon polygon, const SolveOptions& options, const ProgressFn& progress_in) {
  if (options.best_rule) {
    // Every rule's partition, each merged; the proved plan with the fewest guards, then the
    // lowest speed, then the earlier rule, wins.
    int n = polygon.size();
    for (const auto& hole : polygon.holes) n += static_cast<int>(hole.size());
    // (fewest-arcs is quadratic: skipped where the polygon, cut open, could exceed its cap)
    std::vector<PartitionRule> rules{PartitionRule::kHybrid};
    if (n + 2 * static_cast<int>(polygon.holes.size()) <= kMaxFewestArcsVertices) rules.push_back(PartitionRule::kFewestArcs);
    rules.push_back(PartitionRule::kLeafRooted);
    if (polygon.holes.empty() && orthogonal_rule_applies(polygon.vertices)) rules.push_back(PartitionRule::kOrthogonal);
    std::optional<Report> best;
    std::vector<RuleTrial> trials;
    StageTimings total;
    const ProgressFn quiet;
    const ProgressFn& progress = n >= options.progress_min_vertices ? progress_in : quiet;
    const auto key = [](const Report& r) { return std::make_tuple(!r.proved(), r.guards_total, r.speed_ratio); };
    for (PartitionRule rule : rules) {
      SolveOptions one = options;
      one.best_rule = false;
      one.rule = rule;
      say(progress, "partition rule " + partition_rule_name(rule));
      Report r = solve_cell_plan(polygon, one, progress_in);
      trials.push_back({rule, r.guards_total, r.speed_ratio, r.proved()});
      total += r.timings;
      if (!best || key(r) < key(*best)) best = std::move(r);
    }
    best->rule_trials = std::move(trials);
    best->timings = total;  // the work of every trial
    return std::move(*best);
  }
  if (!polygon.holes.empty() && !options.hole_cuts && options.rule != PartitionRule::kOrthogonal) {
    // Both ways to cut the holes open; the plan with fewer guards, then the lower speed, wins.
    SolveOptions shortest = options, longest = options;
    shortest.hole_cuts = HoleCuts::kShortest;
    longest.hole_cuts = HoleCuts::kLongest;
    Report a = solve_cell_plan(polygon, shortest, progress_in);
    Report b = solve_cell_plan(std::move(polygon), longest, progress_in);
    const auto key = [](const Report& r) { return std::make_tuple(!r.proved(), r.guards_total, r.speed_ratio); };
    return key(b) < key(a) ? std::move(b) : std::move(a);
  }
  Report report;
  report.path = polygon.source;
  report.evader_speed = options.evader_speed;
  // Stated units and CRS win over the input's own (a GeoPackage layer's CRS, a GeoJSON "crs").
  report.units = options.units.empty() ? polygon.units : options.units;
  report.crs = options.crs.empty() ? polygon.crs : options.crs;
  report.plan_name = polygon.name;
  if (!polygon.name.empty()) report.plan_name_field = options.input.name_field;
  report.rule = options.rule;
  int n = polygon.size();
  for (const auto& hole : polygon.holes) n += static_cast<int>(hole.size());
  report.holes = static_cast<int>(polygon.holes.size());
  report.frame_exponent = polygon.frame_exponent;
  report.input_vertices = n;
  const ProgressFn quiet;
  const ProgressFn& progress = n >= options.progress_min_vertices ? progress_in : quiet;

  auto t0 = Clock::now();
  if (report.holes > 0 && options.rule == PartitionRule::kOrthogonal)
    throw Error(polygon.source + ": the orthogonal rule does not handle holes (" + std::to_string(report.holes) +
                " here); use --partition-rule hybrid");
  if (options.rule == PartitionRule::kOrthogonal) {
    say(progress, "quadrilateralizing " + std::to_string(n) + " vertices");
    try {
      report.quadrilaterals = quadrilateralize(polygon.vertices);
    } catch (const TimeLimitError&) {
      throw;
    } catch (const Error& e) {
      throw Error(polygon.source + ": " + e.what());
    }
    report.triangulation = split_quadrilaterals(report.quadrilaterals);
    report.timings.triangulate_ms = ms_since(t0);
    say(progress, "grouping " + std::to_string(report.quadrilaterals.size()) + " quadrilaterals");
    t0 = Clock::now();
    report.partition = group_quadrilaterals(n, report.quadrilaterals);
    report.orthogonal_bound = n / 4;
  } else {
    say(progress, "triangulating " + std::to_string(n) + " vertices");
    report.triangulation = triangulate_polygon(polygon);
    if (report.holes > 0) {
      // Cut the holes open: the stages after this one see a single (weakly simple) ring.
      say(progress, "cutting " + std::to_string(report.holes) + " holes open");
      report.cut = cut_holes(polygon, report.triangulation, options.hole_cuts.value_or(HoleCuts::kShortest));
      {
        Polygon cut = report.cut->polygon;
        cut.notes = std::move(polygon.notes);  // what the input said stays the input's
        cut.sha256 = std::move(polygon.sha256);
        polygon = std::move(cut);
      }
      report.triangulation = report.cut->triangulation;
    }
    report.timings.triangulate_ms = ms_since(t0);
    say(progress, "partitioning (" + partition_rule_name(options.rule) + " rule)");
    t0 = Clock::now();
    report.partition = partition_polygon(polygon.size(), report.triangulation, options.rule);
    if (report.cut) {
      report.wrap_splits = split_wrapping_pieces(report.partition, report.triangulation, report.cut->origin);
      report.loop_pieces = pieces_on_hole_loops(report.partition, *report.cut);
    }
  }
  report.timings.partition_ms = ms_since(t0);

  const std::size_t pieces = report.partition.pieces.size();
  say(progress, "analysing " + std::to_string(pieces) + " pieces");
  t0 = Clock::now();
  report.plans.reserve(pieces);
  for (std::size_t k = 0; k < pieces; ++k) {
    // A piece on a loop round a hole keeps static guards (docs/holes.md).
    const bool static_only = !report.loop_pieces.empty() && report.loop_pieces[k];
    report.plans.push_back(plan_piece(polygon.vertices, report.partition.pieces[k].vertices));
    if (static_only && std::any_of(report.plans.back().guards.begin(), report.plans.back().guards.end(),
                                   [](const Guard& g) { return g.kind == GuardKind::kMobile; })) {
      report.plans.back() = plan_static_piece(polygon.vertices, report.partition.pieces[k].vertices);
      ++report.loop_static_pieces;
    }
    report.guards_total += guard_count(report.plans.back());
    if ((k + 1) % 5000 == 0) say(progress, "  " + std::to_string(k + 1) + " / " + std::to_string(pieces));
  }
  report.timings.analyse_ms = ms_since(t0);

  say(progress, "planning mobile guards");
  t0 = Clock::now();
  report.solver = options.solver;
  report.mobile.resize(pieces);
  for (std::size_t k = 0; k < pieces; ++k) {
    const PiecePlan& plan = report.plans[k];
    if (plan.plan == PlanKind::kMobile) {
      report.mobile[k].push_back(
          plan_mobile_guard(polygon.vertices, report.partition.pieces[k].vertices, plan.geometry, options));
    } else if (plan.plan == PlanKind::kSplit) {
      for (std::size_t s = 0; s < plan.parts.size(); ++s)
        if (plan.parts[s].plan == PlanKind::kMobile) {
          MobilePlan m = plan_mobile_guard(polygon.vertices, plan.parts[s].vertices, plan.parts[s].geometry, options);
          m.part = static_cast<int>(s);
          report.mobile[k].push_back(std::move(m));
        }
    }
    report.speed_ratio = std::max(report.speed_ratio, piece_speed_ratio(report.mobile[k]));
  }
  report.timings.plan_ms = ms_since(t0);
  report.chvatal_bound = n / 3;
  report.holes_cut_bound = (n + 2 * report.holes) / 3;
  report.holes_static_bound = (n + report.holes) / 3;
  report.polygon = std::move(polygon);
  report.paper_speed_ratio = report.speed_ratio;
  report.paper_guards_total = report.guards_total;
  if (options.verify) {
    say(progress, "verifying " + std::to_string(pieces) + " pieces");
    t0 = Clock::now();
    verify_report(report, options, progress);
    report.timings.verify_ms = ms_since(t0);
    say(progress, "merging pieces into cells (" + merge_method_name(options.merge) + ")");
    t0 = Clock::now();
    const bool offer = resolved_plan(options) == PlanChoice::kFewest && !report.cut;
    merge_report(report, options, progress, offer ? &report.mobile_candidates : nullptr);
    report.handover = check_handover(report.polygon.size(), guard_cells(report));
    if (report.handover.empty() && report.cut) report.handover = check_hole_loops(report);
    report.timings.merge_ms = ms_since(t0);
  } else {
    report.verification.assign(pieces, PieceVerification{});
  }
  return report;
}

}  // namespace

namespace {

/// Reads and validates every plan of `path` (with `one`, a file of many is an Error), a
/// validation error naming its plan; the format and the read time per plan go out.
std::vector<Polygon> read_valid_plans(const std::string& path, const SolveOptions& options, const ProgressFn& progress,
                                      bool one, InputFormat* format, double* read_ms) {
  set_stop_stage("reading " + path);
  if (options.progress_min_vertices == 0) say(progress, "reading " + path);
  const auto t0 = Clock::now();
  std::vector<RawPolygon> raws = read_plans(path, options.format, options.input);
  if (one && raws.size() != 1) throw Error(many_plans_message(path, raws));
  *format = raws.empty() ? InputFormat::kPol : raws.front().format;
  std::vector<Polygon> polygons;
  for (RawPolygon& raw : raws) {
    const std::string name = raw.name;
    try {
      polygons.push_back(validate_polygon(std::move(raw), options.max_coordinate_bits));
    } catch (const TimeLimitError&) {
      throw;
    } catch (const Error& e) {
      // Name the plan: "office.gpkg: plan 7: ..." (the message starts with the file's name).
      const std::string m = e.what();
      if (raws.size() > 1 && m.rfind(path + ": ", 0) == 0)
        throw Error(path + ": plan " + name + ": " + m.substr(path.size() + 2));
      throw;
    }
  }
  *read_ms = ms_since(t0) / static_cast<double>(std::max<std::size_t>(1, polygons.size()));
  return polygons;
}

Report solve_read_plan(Polygon polygon, const std::string& path, InputFormat format, double read_ms,
                       const SolveOptions& options, const ProgressFn& progress) {
  Report report = solve_polygon(std::move(polygon), options, progress);
  report.path = path;
  report.format = format;
  report.timings.read_ms = read_ms;
  return report;
}

}  // namespace

std::vector<Report> solve_file_plans(const std::string& path, const SolveOptions& options,
                                     const ProgressFn& progress) {
  check_options(options);
  const OwnStop stop(options);
  InputFormat format;
  double read_ms = 0;
  std::vector<Polygon> polygons = read_valid_plans(path, options, progress, false, &format, &read_ms);
  std::vector<Report> reports;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    if (polygons.size() > 1 && options.progress_min_vertices == 0)
      say(progress, "plan " + polygons[i].name + " (" + std::to_string(i + 1) + " of " + std::to_string(polygons.size()) + ")");
    reports.push_back(solve_read_plan(std::move(polygons[i]), path, format, read_ms, options, progress));
  }
  return reports;
}

Report solve_file(const std::string& path, const SolveOptions& options, const ProgressFn& progress) {
  check_options(options);
  const OwnStop stop(options);
  InputFormat format;
  double read_ms = 0;
  std::vector<Polygon> polygons = read_valid_plans(path, options, progress, true, &format, &read_ms);
  return solve_read_plan(std::move(polygons.front()), path, format, read_ms, options, progress);
}

}  // namespace guardspeed
