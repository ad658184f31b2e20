#include "plan_types.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "error.h"

namespace guardspeed {

double piece_speed_ratio(const std::vector<MobilePlan>& mobile) {
  double r = 0;
  for (const MobilePlan& m : mobile) r = std::max(r, m.speed.ratio);
  return r;
}

int worker_threads(const SolveOptions& options) {
  if (options.threads > 0) return options.threads;
  return std::max(1, std::min(8, static_cast<int>(std::thread::hardware_concurrency())));
}

void check_units(const std::string& units) {
  for (const char* u : {"", "m", "cm", "mm", "km", "ft", "in"})
    if (units == u) return;
  throw Error("unknown --units '" + units + "' (m, cm, mm, km, ft, in)");
}

void check_options(const SolveOptions& options) {
  check_units(options.units);
  if (!options.crs.empty()) {
    const std::string& c = options.crs;
    const bool digits = c.size() > 5 && c.size() <= 11 && c.compare(0, 5, "EPSG:") == 0 &&
                        c.find_first_not_of("0123456789", 5) == std::string::npos && c[5] != '0';
    if (!digits) throw Error("--crs must be EPSG:<code>, e.g. EPSG:25832 (got '" + c + "')");
  }
  if (!std::isfinite(options.evader_speed) || options.evader_speed <= 0)
    throw Error("--evader-speed must be a positive finite number");
  // A guard's speed is V_e times a ratio of lengths; within this range it is a normal double.
  if (options.evader_speed < 1e-250 || options.evader_speed > 1e250)
    throw Error("--evader-speed must be between 1e-250 and 1e250 (a guard's speed V_g* = ratio x V_e must stay a "
                "normal number)");
  if (options.max_coordinate_bits < 64 || options.max_coordinate_bits > 1 << 20)
    throw Error("--max-coordinate-bits must be between 64 and 1048576");
  if (!(options.time_limit_seconds >= 0) || options.time_limit_seconds > 1e9)
    throw Error("--time-limit must be a number of seconds from 0 (no limit) to 1e9");
  if (options.max_speed_ratio && !(*options.max_speed_ratio >= 0 && *options.max_speed_ratio <= 1e12))
    throw Error("--max-speed-ratio must be a number from 0 to 1e12");
  if (options.merge_group < 1 || options.merge_group > 12) throw Error("--merge-group must be between 1 and 12");
  if (options.merge_mobile_group < 0 || options.merge_mobile_group > 12)
    throw Error("--merge-mobile-group must be between 0 and 12");
  if (options.merge_max_reflex < 1 || options.merge_max_reflex > 16)
    throw Error("--merge-max-reflex must be between 1 and 16");
  if (options.threads < 0 || options.threads > 256) throw Error("--threads must be between 0 (one per core) and 256");
  if (options.cover_max_vertices < 0) throw Error("--cover-max-vertices must not be negative");
  if (!(options.cover.time_limit_seconds >= 0) || !std::isfinite(options.cover.time_limit_seconds))
    throw Error("the static cover's time limit must be a finite number of seconds, 0 for none");
  if (options.max_speed_ratio && !options.verify)
    throw Error("--max-speed-ratio needs verification (it caps proved speeds); drop --no-verify");
}

PlanChoice parse_plan_choice(const std::string& name) {
  if (name == "auto") return PlanChoice::kAuto;
  if (name == "cells") return PlanChoice::kCells;
  if (name == "cover") return PlanChoice::kCover;
  if (name == "fewest") return PlanChoice::kFewest;
  throw Error("unknown --plan '" + name + "' (auto, cells, cover, fewest)");
}

PlanChoice resolved_plan(const SolveOptions& options) {
  if (options.plan != PlanChoice::kAuto) return options.plan;
  return options.max_speed_ratio && *options.max_speed_ratio == 0 ? PlanChoice::kFewest : PlanChoice::kCells;
}

const char* Report::plan_kind() const {
  if (!cover_delivered) return "cells";
  return cover_mobile_cells.empty() && cover_patrols() == 0 ? "static-cover" : "mixed";
}

bool Report::proved() const {
  if (cover_delivered)
    return static_cover && static_cover->verdict == cover::CoverVerdict::kProved && cover_check.empty();
  if (!handover.empty() || verification.size() != plans.size()) return false;
  if (!cells.empty())
    return std::all_of(cells.begin(), cells.end(), [](const MergedCell& c) { return c.check.ok(); });
  return count(VerifyStatus::kProved) == static_cast<int>(plans.size());
}

int Report::replanned() const {
  return static_cast<int>(std::count_if(verification.begin(), verification.end(),
                                        [](const PieceVerification& v) { return !v.replan.empty(); }));
}

int Report::count(VerifyStatus status) const {
  return static_cast<int>(std::count_if(verification.begin(), verification.end(),
                                        [&](const PieceVerification& v) { return v.status == status; }));
}

}  // namespace guardspeed
