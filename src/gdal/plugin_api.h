#pragma once
/// @file plugin_api.h
/// The GDAL plugin, libguardspeed_gdal.so: everything of guardspeed that calls GDAL, in a module
/// loaded on first use (io/gdal_loader.h). Linking GDAL into the program costs every run about
/// 70 ms of start-up (its dependencies' loading and initialisers: a `batch` of 2,000 plans two
/// minutes), so only runs that read or write a GIS format pay it. Both sides are built from one
/// tree by one compiler; kPluginApiVersion guards against a stale module.
#include <string>
#include <vector>

#include "io/nest_outlines.h"
#include "io/read_gdal.h"
#include "io/read_polygon.h"
#include "types.h"

namespace guardspeed::gdal {

constexpr int kPluginApiVersion = 2;

/// One layer as read: polygon features as plans, or a DXF drawing's closed outlines (nested by
/// the caller, io/nest_outlines.h), with the layer's CRS, unit and the reader's notes.
struct LayerRead {
  std::vector<RawPolygon> plans;
  std::vector<Outline> outlines;
  bool drawing = false;  ///< DXF: `outlines` hold the walls
  std::string crs, units;
  std::vector<std::string> notes;
};

struct PluginApi {
  int version;
  /// GDAL's release name ("3.6.2").
  const char* (*gdal_release)();
  /// Reads one layer of `path` (read_gdal's contract); false with `error` (one line) on failure.
  bool (*read)(const std::string& path, const InputSelection& selection, LayerRead& out, std::string& error);
  /// What GDAL's CRS database says of "EPSG:n" or "OGC:CRS84"; false when it does not know it.
  bool (*crs_facts)(const std::string& crs, CrsFacts& out);
  /// The GeoPackage of a GeoJSON text (write_gpkg's contract), its bytes in `bytes`.
  bool (*write_gpkg)(const std::string& geojson, std::string& bytes, std::string& error);
};

}  // namespace guardspeed::gdal

/// The plugin's one exported symbol.
extern "C" const guardspeed::gdal::PluginApi* guardspeed_gdal_plugin();
