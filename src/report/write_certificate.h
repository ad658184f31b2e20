#pragma once
/// @file write_certificate.h
/// Stage 7, report: the proofs of every guard cell as a certificate (JSON, schema
/// "guardspeed-certificate/3"), exact coordinates as rational strings, for an independent
/// program to re-check.
#include <nlohmann/json.hpp>
#include <ostream>

#include "plan_types.h"

namespace guardspeed {

/// Proves every guard cell of the (final) report again, keeping each proof's leaves, and
/// returns them with the cells' data: for a static cell the guard (kernel test, one line per
/// edge); for a mobile one its hub, spokes, radii, shadow rays and pockets, and every leaf
/// triangle with the guard set whose hull with it lies in the cell.
nlohmann::ordered_json certificate_to_json(const Report& report, const ProofOptions& options);

/// Writes certificate_to_json with a trailing newline.
void write_certificate(const Report& report, const ProofOptions& options, std::ostream& out);

}  // namespace guardspeed
