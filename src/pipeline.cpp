#include "pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "error.h"
#include "exact_geometry.h"
#include "exact_roadmap.h"
#include "star_region.h"
#include "io/read_polygon.h"
#include "partition.h"
#include "plan_guards.h"
#include "triangulate.h"
#include "validate_polygon.h"

namespace guardspeed {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void say(const ProgressFn& progress, const std::string& message) {
  if (progress) progress(message);
}

}  // namespace

MobilePlan plan_mobile_guard(const std::vector<Point>& points, const std::vector<int>& cycle,
                             const PieceGeometry& g, const SolveOptions& options) {
  std::vector<std::vector<Point>> stars;
  for (int corner : g.reflex) {
    const int position = static_cast<int>(std::find(cycle.begin(), cycle.end(), corner) - cycle.begin());
    stars.push_back(exact_star_region(points, cycle, position));
  }
  const auto score = [&](const Roadmap& r) {
    return solvers::solve_closed_form(solvers::make_speed_program(points, g.reflex, r, options.evader_speed)).ratio;
  };
  MobilePlan plan;
  plan.roadmap = roadmap::build_exact_roadmap(points, cycle, g.reflex, stars, score);
  plan.exact_roadmap_ratio = score(plan.roadmap);
  if (options.ompl)
    plan.roadmap = roadmap::build_ompl_roadmap(cycle_points(points, cycle), plan.roadmap, *options.ompl,
                                               &plan.ompl_fallbacks);
  plan.program = solvers::make_speed_program(points, g.reflex, plan.roadmap, options.evader_speed);
  plan.speed = solvers::solve_speed(plan.program, options.solver);
  plan.closed_form_ratio = solvers::solve_closed_form(plan.program).ratio;
  return plan;
}

double piece_speed_ratio(const std::vector<MobilePlan>& mobile) {
  double r = 0;
  for (const MobilePlan& m : mobile) r = std::max(r, m.speed.ratio);
  return r;
}

void check_options(const SolveOptions& options) {
  if (!std::isfinite(options.evader_speed) || options.evader_speed <= 0)
    throw Error("--evader-speed must be a positive finite number");
}

Report solve_polygon(Polygon polygon, const SolveOptions& options, const ProgressFn& progress_in) {
  check_options(options);
  Report report;
  report.path = polygon.source;
  report.evader_speed = options.evader_speed;
  report.rule = options.rule;
  const int n = polygon.size();
  const ProgressFn quiet;
  const ProgressFn& progress = n >= options.progress_min_vertices ? progress_in : quiet;

  say(progress, "triangulating " + std::to_string(n) + " vertices");
  auto t0 = Clock::now();
  report.triangulation = triangulate_polygon(polygon);
  report.timings.triangulate_ms = ms_since(t0);

  say(progress, "partitioning (" + partition_rule_name(options.rule) + " rule)");
  t0 = Clock::now();
  report.partition = partition_polygon(n, report.triangulation, options.rule);
  report.timings.partition_ms = ms_since(t0);

  const std::size_t pieces = report.partition.pieces.size();
  say(progress, "analysing " + std::to_string(pieces) + " pieces");
  t0 = Clock::now();
  report.plans.reserve(pieces);
  for (std::size_t k = 0; k < pieces; ++k) {
    report.plans.push_back(plan_piece(polygon.vertices, report.partition.pieces[k].vertices));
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
  report.polygon = std::move(polygon);
  return report;
}

Report solve_file(const std::string& path, const SolveOptions& options, const ProgressFn& progress) {
  check_options(options);
  if (options.progress_min_vertices == 0) say(progress, "reading " + path);
  const auto t0 = Clock::now();
  RawPolygon raw = read_polygon(path, options.format);
  const InputFormat format = raw.format;
  Polygon polygon = validate_polygon(std::move(raw));
  const double read_ms = ms_since(t0);
  Report report = solve_polygon(std::move(polygon), options, progress);
  report.path = path;
  report.format = format;
  report.timings.read_ms = read_ms;
  return report;
}

}  // namespace guardspeed
