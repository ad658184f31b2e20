#pragma once
/// @file ompl_roadmap.h
/// OMPL planners as alternative roadmap builders (model §4), for comparing roadmap choices.
/// Each leg is planned in the piece with an exact motion validator: a segment is valid only when
/// it lies in the piece, tested exactly (OMPL's default check samples and can cut a corner).
#include <string>
#include <vector>

#include "types.h"

namespace guardspeed::roadmap {

enum class OmplPlanner { kPrmStar, kLazyPrmStar, kRrtStar, kInformedRrtStar, kBitStar, kFmtStar };

struct OmplOptions {
  OmplPlanner planner = OmplPlanner::kRrtStar;
  double budget_seconds = 0.1;  ///< wall-clock planning time per leg
  unsigned seed = 1;            ///< OMPL's global seed, set once per process (see README)
  /// Stop as soon as a path at most this long (OMPL's cost) is found; 0 uses the whole budget.
  /// The benchmark sets it to measure the time a planner takes to come within 1% of the exact leg.
  double stop_at_length = 0;
  /// When > 0, stop after this many planner iterations instead of at the time budget, so that a
  /// run repeats exactly for a seed (the budget is then not used). Not for PRM*, which checks
  /// its roadmap in a second thread (check_ompl_options).
  unsigned iterations = 0;
};

struct OmplLeg {
  bool solved = false;  ///< an exact (not approximate) solution was found within the budget
  Path path;            ///< exact points (the planner's doubles, read exactly)
  double seconds = 0;   ///< wall time, problem set-up included
  std::string failure;  ///< why it is not solved (empty when solved)
};

/// Throws Error when the options cannot do what they promise: an iteration count for PRM* (a
/// second thread checks its roadmap, so a count would not make its runs repeat).
void check_ompl_options(const OmplOptions& options);

/// Plans one leg from `from` to `to` inside the piece `ring` (counter-clockwise, exact).
OmplLeg plan_ompl_leg(const std::vector<Point>& ring, const Point& from, const Point& to,
                      const OmplOptions& options);

/// Plans one spoke from `from` to any point of `region` (a star region: a closed polygon inside
/// the piece), the task the exact builder solves for a spoke. The planner chooses where it enters
/// the region: the leg ends at its last state, which lies in the region (checked exactly).
OmplLeg plan_ompl_leg_to_region(const std::vector<Point>& ring, const Point& from, const std::vector<Point>& region,
                                const OmplOptions& options);

/// The roadmap `exact` with every spoke re-planned by OMPL from the same hub to its star region
/// (`star_regions[j]` belongs to corner `reflex[j]`), so the spoke ends are the planner's. A spoke
/// OMPL does not solve keeps its exact path; `fallbacks` counts them.
Roadmap build_ompl_roadmap(const std::vector<Point>& ring, const Roadmap& exact, const std::vector<int>& reflex,
                           const std::vector<std::vector<Point>>& star_regions, const OmplOptions& options,
                           int* fallbacks = nullptr);

/// Runs every planner `runs` times on one leg with ompl::tools::Benchmark and writes OMPL's
/// benchmark log (readable by OMPL's ompl_benchmark_statistics.py) to `path`.
bool write_ompl_benchmark_log(const std::vector<Point>& ring, const Point& from, const Point& to, double budget_seconds,
                              unsigned runs, const std::string& experiment, const std::string& path);
/// The same for a spoke from `from` to a star region.
bool write_ompl_benchmark_log(const std::vector<Point>& ring, const Point& from, const std::vector<Point>& region,
                              double budget_seconds, unsigned runs, const std::string& experiment,
                              const std::string& path);

OmplPlanner parse_ompl_planner(const std::string& name);  ///< prmstar, lazyprmstar, ...
std::string ompl_planner_name(OmplPlanner planner);
const std::vector<OmplPlanner>& all_ompl_planners();

}  // namespace guardspeed::roadmap
