#pragma once
// The fuzz targets, one function each way in: a reader per format (pol, poly, wkt, geojson, csv,
// graphml, graphml.xz) and the whole pipeline on small polygons. Each returns normally for every
// input (bad input is an Error, caught); a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

namespace guardspeed::fuzz {

/// "pol", "poly", "wkt", "geojson", "csv", "graphml", "graphml_xz", "pipeline", "cover",
/// "outlines" (a drawing's closed outlines nested into plans); false when unknown.
bool known_target(const std::string& target);

/// Runs one input through `target`.
void run_target(const std::string& target, const std::uint8_t* data, std::size_t size);

}  // namespace guardspeed::fuzz
