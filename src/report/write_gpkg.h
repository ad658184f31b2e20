#pragma once
/// @file write_gpkg.h
/// Stage 9, report: the plan (or a file's plans) as a GeoPackage through GDAL: one layer per
/// kind of feature the GeoJSON holds (floor_plan, pieces, cells, static_guards, hubs, spokes,
/// pockets, zones), each feature with the GeoJSON's properties as fields (lists as text) and its
/// GeoJSON id in "feature_id", the layers in the plan's CRS where one is known.
#include <nlohmann/json.hpp>
#include <ostream>

namespace guardspeed {

/// Writes the GeoPackage's bytes for `geojson` (report_to_geojson or plans_to_geojson) to `out`.
/// @throws Error when this build has no GDAL, or GDAL fails.
void write_gpkg(const nlohmann::ordered_json& geojson, std::ostream& out);

}  // namespace guardspeed
