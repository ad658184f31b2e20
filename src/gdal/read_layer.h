#pragma once
/// @file read_layer.h
/// The plugin's reader and CRS lookup (GDAL's C++ API); io/read_gdal.h states the contract.
#include <string>

#include "gdal/plugin_api.h"

namespace guardspeed::gdal {

const char* gdal_release();
/// @throws Error naming the file, the feature and the problem.
void read_layer(const std::string& path, const InputSelection& selection, LayerRead& out);
bool known_crs_facts(const std::string& crs, CrsFacts& out);
/// The GeoPackage's bytes. @throws Error when GDAL fails.
std::string gpkg_bytes(const std::string& geojson);

}  // namespace guardspeed::gdal
