#pragma once
/// @file write_geojson.h
/// Stage 9, report: the plan as GeoJSON for GIS tools (QGIS, GeoPandas): one FeatureCollection
/// whose features carry a "kind" property: "floor_plan", "piece", "cell", "static_guard",
/// "hub", "spoke", "pocket", "zone", and for a delivered static cover or mixed plan "patrol" and
/// "cover_piece". The guards are the delivered plan's. Coordinates are the input's, rounded to the
/// nearest double.
#include <nlohmann/json.hpp>
#include <ostream>

#include "plan_types.h"

namespace guardspeed {

nlohmann::ordered_json report_to_geojson(const Report& report);
void write_geojson(const Report& report, std::ostream& out);

}  // namespace guardspeed
