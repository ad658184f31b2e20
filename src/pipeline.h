#pragma once
/// @file pipeline.h
/// The facade that wires the stages: read -> validate -> triangulate -> partition -> analyse/plan.
#include <functional>
#include <optional>
#include <string>

#include "types.h"

namespace guardspeed {

struct SolveOptions {
  double evader_speed = 1.0;                   ///< V_e, > 0 and finite
  PartitionRule rule = PartitionRule::kHybrid;
  std::optional<InputFormat> format;           ///< overrides the file extension
};

struct StageTimings {
  double read_ms = 0, triangulate_ms = 0, partition_ms = 0, analyse_ms = 0;
};

/// Everything one run computed, handed to the writers.
struct Report {
  std::string path;
  InputFormat format = InputFormat::kPol;
  Polygon polygon;
  double evader_speed = 1.0;
  PartitionRule rule = PartitionRule::kHybrid;
  Triangulation triangulation;
  Partition partition;
  std::vector<PiecePlan> plans;  ///< one per partition piece, same order
  int guards_total = 0;
  int chvatal_bound = 0;         ///< floor(n / 3)
  StageTimings timings;
};

/// Called with a short message at each stage (and every few thousand pieces).
using ProgressFn = std::function<void(const std::string&)>;

/// Throws Error when an option is out of range (speed <= 0, NaN, infinite).
void check_options(const SolveOptions& options);

/// Runs every stage on a file.
/// @throws Error for unreadable or invalid input and bad options.
Report solve_file(const std::string& path, const SolveOptions& options, const ProgressFn& progress = {});

/// Runs the stages after reading on an already validated polygon.
Report solve_polygon(Polygon polygon, const SolveOptions& options, const ProgressFn& progress = {});

}  // namespace guardspeed
