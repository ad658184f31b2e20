#pragma once
/// @file verify_strategy.h
/// Stage 7, verify: does a guard that follows its position map keep the intruder in sight, and
/// is the map as slow as the guard's speed (model §6)?
#include <optional>
#include <string>
#include <vector>

#include "strategy/prove_strategy.h"
#include "strategy/strategy.h"

namespace guardspeed {

struct VerifyOptions {
  /// The proof's limits (and whether to keep its certificate).
  ProofOptions proof;
  /// Grid points per mobile cell for the sampled check, which runs where the proof is
  /// unproved (and in tests, as an independent oracle); boundary, reflex-vertex and shadow-ray
  /// samples come on top.
  int grid_samples = 2000;
};

/// The intruder positions a cell is sampled at, as chains: consecutive points of a chain are
/// neighbours, and the Lipschitz ratio is measured between them.
std::vector<std::vector<Point>> cell_samples(const CellStrategy& strategy, const VerifyOptions& options);

/// What checking one guard cell found: the proof, and the sampled check where it ran.
struct CellCheck {
  ProofVerdict proof = ProofVerdict::kUnproved;
  std::string reason;          ///< why the proof failed or gave up ("" when proved)
  int subcells = 0;            ///< leaf triangles of the proof (its certificate's size)
  double bound = 0;            ///< the guard's V_g* / V_e, the claim
  /// The map's Lipschitz constant: proved (max_j d_j / r_j) or, for a sampled check only, the
  /// largest |g(x) - g(y)|_roadmap / |x - y| over neighbouring samples.
  double lipschitz_ratio = 0;
  std::optional<Point> counterexample;        ///< an intruder position the guard does not see
  std::optional<Point> counterexample_guard;  ///< where the guard is then
  bool sampled = false;        ///< the sampled check ran
  int samples = 0;             ///< intruder positions sampled (inside the cell)
  int violations = 0;          ///< sampled positions x that do not see g(x)
  std::vector<ProofSubcell> certificate;  ///< with VerifyOptions::proof.keep_certificate
  int cells = 0;               ///< guard cells summed in by accumulate
  bool lipschitz_ok() const;
  bool samples_ok() const { return violations == 0 && lipschitz_ok(); }
  bool ok() const { return proof == ProofVerdict::kProved; }
};

/// The verdict on one piece's plan (after any re-planning).
enum class VerifyStatus {
  kProved,    ///< every guard's strategy is proved
  kFailed,    ///< some guard's strategy has an exact counterexample (not re-planned)
  kUnproved,  ///< no counterexample, but the proof gave up (not re-planned)
  kSkipped,   ///< not checked (--no-verify)
};
std::string verify_status_name(VerifyStatus status);
/// The piece status a proof verdict gives (proved, failed, unproved).
VerifyStatus verify_status_of(ProofVerdict verdict);

/// What verification (and re-planning) did to one piece.
struct PieceVerification {
  VerifyStatus status = VerifyStatus::kSkipped;
  CellCheck check;              ///< the final plan, over all its guards (sub-cells summed)
  CellCheck paper_check;        ///< the plan as first computed (the paper's), when re-planned
  double paper_speed_ratio = 0; ///< the paper's V_g* / V_e of the piece
  int paper_guards = 0;         ///< the paper's guard count of the piece
  double radius_scale = 1;      ///< the common factor the radii were shrunk by (1: not shrunk)
  std::string replan;           ///< "", "smaller zones" or "more guards"
};

/// Adds one cell's check into a piece's: a failed proof over an unproved one over a proved
/// one, sub-cells and samples summed, the worst ratio kept (as a multiple of its bound), the
/// first counterexample kept.
void accumulate(CellCheck& total, const CellCheck& cell);

/// Proves the cell's strategy (prove_cell); where the proof gives up, also samples it.
CellCheck verify_cell(const CellStrategy& strategy, const VerifyOptions& options);

/// The sampled check alone: x sees g(x) exactly at every sample, and the map's Lipschitz ratio
/// measured between neighbouring samples. A static guard must also pass the exact kernel test;
/// each edge it fails counts as a violation. Not a proof; kept as an independent oracle.
CellCheck sample_cell(const CellStrategy& strategy, const VerifyOptions& options);

/// Length of the part of segment [a, b] outside the polygon `ring` (floating point; for ranking).
double length_outside(const std::vector<Point>& ring, const PointD& a, const PointD& b);

}  // namespace guardspeed
