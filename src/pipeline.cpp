#include "pipeline.h"

#include <chrono>
#include <cmath>

#include "error.h"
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

void check_options(const SolveOptions& options) {
  if (!std::isfinite(options.evader_speed) || options.evader_speed <= 0)
    throw Error("--evader-speed must be a positive finite number");
}

Report solve_polygon(Polygon polygon, const SolveOptions& options, const ProgressFn& progress) {
  check_options(options);
  Report report;
  report.path = polygon.source;
  report.evader_speed = options.evader_speed;
  report.rule = options.rule;
  const int n = polygon.size();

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
  report.chvatal_bound = n / 3;
  report.polygon = std::move(polygon);
  return report;
}

Report solve_file(const std::string& path, const SolveOptions& options, const ProgressFn& progress) {
  check_options(options);
  say(progress, "reading " + path);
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
