#pragma once
/// @file verify_strategy.h
/// Stage 7, verify: does a guard that follows its position map keep the intruder in sight, and
/// is the map as slow as the guard's speed (MODEL 6)?
#include <optional>
#include <string>
#include <vector>

#include "strategy.h"

namespace guardspeed {

struct VerifyOptions {
  /// Grid points per mobile cell; boundary, reflex-vertex and shadow-ray samples come on top.
  /// Static cells are proved by an exact kernel test and get a light sample only.
  int grid_samples = 2000;
};

/// The intruder positions a cell is checked at, as chains: consecutive points of a chain are
/// neighbours, and the Lipschitz ratio is measured between them.
std::vector<std::vector<Point>> cell_samples(const CellStrategy& strategy, const VerifyOptions& options);

/// What checking one guard cell found.
struct CellCheck {
  int samples = 0;             ///< intruder positions checked (inside the cell)
  int violations = 0;          ///< positions x that do not see g(x)
  double lipschitz_ratio = 0;  ///< max |g(x) - g(y)|_roadmap / |x - y| over neighbouring samples
  double bound = 0;            ///< the guard's V_g* / V_e the ratio is compared with
  std::optional<Point> counterexample;  ///< the worst violation: its line of sight leaves the cell most
  std::optional<Point> counterexample_guard;  ///< where the guard is then
  bool lipschitz_ok() const;
  bool ok() const { return violations == 0 && lipschitz_ok(); }
};

/// The verdict on one piece's plan.
enum class VerifyStatus {
  kVerified,   ///< the plan as computed passed
  kFailed,     ///< it did not, and was not re-planned
  kReplanned,  ///< it did not; the re-planned piece passed
  kSkipped,    ///< not checked (--no-verify)
};
std::string verify_status_name(VerifyStatus status);

/// What verification (and re-planning) did to one piece.
struct PieceVerification {
  VerifyStatus status = VerifyStatus::kSkipped;
  CellCheck check;              ///< the final plan, over all its guards (samples summed)
  CellCheck paper_check;        ///< the plan as first computed (the paper's), when re-planned
  double paper_speed_ratio = 0; ///< the paper's V_g* / V_e of the piece
  int paper_guards = 0;         ///< the paper's guard count of the piece
  double radius_scale = 1;      ///< the common factor the radii were shrunk by (1: not shrunk)
  std::string replan;           ///< "", "smaller zones" or "more guards"
};

/// Adds one cell's check into a piece's: samples and violations summed, the worst ratio kept
/// (as a multiple of its bound), the first counterexample kept.
void accumulate(CellCheck& total, const CellCheck& cell);

/// Checks x sees g(x) exactly at every sample, and measures the map's Lipschitz ratio. A static
/// guard must also pass the exact kernel test (inner side of every edge line: it sees the whole
/// cell); each edge it fails counts as a violation.
CellCheck verify_cell(const CellStrategy& strategy, const VerifyOptions& options);

/// Length of the part of segment [a, b] outside the polygon `ring` (floating point; for ranking).
double length_outside(const std::vector<Point>& ring, const PointD& a, const PointD& b);

}  // namespace guardspeed
