#pragma once
/// @file read_gdal.h
/// GIS floor plans through GDAL/OGR (libgdal-dev, optional): GeoPackage, Shapefile, FlatGeobuf,
/// KML, GML, DXF and any other vector source GDAL opens. Coordinates come as doubles, each taken
/// exactly (a double is a rational). Without GDAL at build time every call is an Error saying so.
#include <optional>
#include <string>
#include <vector>

#include "io/read_polygon.h"
#include "types.h"

namespace guardspeed {

/// Whether this build reads and writes through GDAL.
bool gdal_available();
/// GDAL's version ("3.6.2"), or "" without GDAL.
std::string gdal_version();

/// Every plan of one layer of `path`:
/// - polygon layers: each feature's Polygon a plan, a MultiPolygon's parts NAME.1, NAME.2, ...;
///   named by `selection.name_field`, else the feature id (FID);
/// - DXF: the closed outlines (closed LWPOLYLINE/POLYLINE, polygons) on the drawing layer
///   `selection.layer` (default: every layer) nested into plans (nest_outlines.h), each named by
///   its outer wall's entity handle; an open polyline on the layer is an Error, points and text
///   are passed over (a note).
/// The layer's CRS goes to each plan's `crs` (EPSG:n where it has a code) and `units`.
/// @throws Error naming `path`, the feature and the problem.
std::vector<RawPolygon> read_gdal(const std::string& path, const InputSelection& selection);

/// What GDAL's database says of a CRS named "EPSG:n" (or "OGC:CRS84").
struct CrsFacts {
  bool geographic = false;  ///< degrees of longitude and latitude
  std::string units;        ///< "m" or "ft" for a projected CRS in metres or feet, else ""
  std::string name;         ///< e.g. "ETRS89 / UTM zone 32N"
};
/// The common CRS (builtin_crs_facts) without loading GDAL, the others from GDAL's database;
/// without GDAL, only the common ones are known.
CrsFacts crs_facts(const std::string& crs);
/// A table of common CRS (geographic ones; projected ones in metres: UTM zones, Web Mercator,
/// national grids), or nothing for a CRS not in it.
std::optional<CrsFacts> builtin_crs_facts(const std::string& crs);
/// Every CRS builtin_crs_facts knows (for the test that GDAL agrees).
std::vector<std::string> builtin_crs_codes();
/// GDAL's database alone (nothing without GDAL).
std::optional<CrsFacts> gdal_crs_facts(const std::string& crs);

}  // namespace guardspeed
