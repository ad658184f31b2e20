#pragma once
/// @file simulate.h
/// Stage 8, simulate: intruders move through the floor plan at V_e and the guards follow the
/// whole-polygon strategy at no more than a fraction of their V_g* (model §6).
#include <optional>
#include <string>
#include <vector>

#include "strategy/strategy.h"

namespace guardspeed {

enum class IntruderModel {
  kRandomWalk,    ///< a heading that drifts at random, turning away from walls
  kShadowSeeker,  ///< heads (along the geodesic) for the nearest point hidden from its cell's guard
  kWallHugger,    ///< walks along the boundary, counter-clockwise
  kPath,          ///< follows a polyline read from a file
};
IntruderModel parse_intruder_model(const std::string& name);
std::string intruder_model_name(IntruderModel model);

struct SimulationOptions {
  IntruderModel model = IntruderModel::kRandomWalk;
  double speed_factor = 1.0;  ///< guards move at most this fraction of their own V_g*
  int steps = 2000;           ///< time steps (kPath: until the path ends, at most this many)
  double step_length = 0;     ///< intruder's move per step; 0: 1/1000 of the bounding box diagonal
  unsigned seed = 1;
  std::optional<int> start_cell;  ///< start in this guard cell (default: chosen by the seed)
  std::vector<PointD> path;       ///< kPath: the intruder's polyline
  int frames = 240;               ///< frames kept for the animation (evenly spaced)
};

/// One kept moment of a run.
struct Frame {
  double time = 0;
  PointD intruder;
  std::vector<PointD> guards;  ///< one per guard cell
  bool in_sight = true;   ///< some guard sees the intruder
  bool own_guard = true;  ///< the guard of its own cell does
};

struct SightLoss {
  int step = 0;
  double time = 0;
  PointD where;     ///< the intruder
  int cell = -1;    ///< the guard cell it was in
  int piece = -1;
  PointD guard;     ///< where that cell's guard was
};

struct SimulationResult {
  int steps = 0;
  int steps_in_sight = 0;      ///< seen by some guard
  int steps_own_guard = 0;     ///< seen by the guard of the cell it is in (what the strategy promises)
  std::optional<SightLoss> first_own_loss;  ///< first step its own cell's guard did not see it
  double share_in_sight() const { return steps ? static_cast<double>(steps_in_sight) / steps : 1.0; }
  double duration = 0;  ///< simulated time, in units where the intruder moves V_e per unit
  std::optional<SightLoss> first_loss;      ///< first step no guard saw it
  std::vector<Frame> frames;
};

/// Runs one simulation. The intruder moves `step_length` per step (time step_length / V_e); each
/// guard moves along its roadmap toward its target at most speed_factor * V_g*_i * dt (times
/// 1 + 1e-9, for floating-point round-off). The intruder is in sight when the guard of its cell
/// sees it, or else any guard does (exact visibility in P).
/// @throws Error when the path (kPath) leaves P or the options are out of range.
SimulationResult simulate(const PolygonStrategy& strategy, double evader_speed, const SimulationOptions& options);

/// Where tracking first breaks for the intruder started in one guard cell: speed factors
/// 1, 0.95, ..., 0.05 in turn until the guard of the intruder's cell loses sight of it.
struct SweepResult {
  int cell = -1;
  double tracked_at_one = 1;  ///< share of steps its own cell's guard saw it at factor 1
  double breaks_at = 0;       ///< the first (largest) factor that lost it; 0 if none did
  double first_loss_time = 0; ///< when, at that factor
};

/// Sweeps cell `cell`; the intruder's step is the cell's bounding-box diagonal / 200 unless
/// `options.step_length` is set (it crosses the cell in a few hundred steps).
SweepResult sweep_cell(const PolygonStrategy& strategy, double evader_speed, int cell, SimulationOptions options);

/// Reads a path file: one point per line, "x y" or "x,y"; '#' starts a comment.
/// @throws Error naming the line of a bad point.
std::vector<PointD> read_path_file(const std::string& path);

}  // namespace guardspeed
