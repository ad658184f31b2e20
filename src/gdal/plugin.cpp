// The plugin's table: each entry catches everything, so that no exception crosses the module's
// boundary.
#include "error.h"
#include "gdal/plugin_api.h"
#include "gdal/read_layer.h"

namespace guardspeed::gdal {
namespace {

bool read(const std::string& path, const InputSelection& selection, LayerRead& out, std::string& error) {
  try {
    read_layer(path, selection, out);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

bool crs(const std::string& name, CrsFacts& out) {
  try {
    return known_crs_facts(name, out);
  } catch (const std::exception&) {
    return false;
  }
}

bool gpkg(const std::string& geojson, std::string& bytes, std::string& error) {
  try {
    bytes = gpkg_bytes(geojson);
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

const PluginApi kApi{kPluginApiVersion, &gdal_release, &read, &crs, &gpkg};

}  // namespace
}  // namespace guardspeed::gdal

extern "C" __attribute__((visibility("default"))) const guardspeed::gdal::PluginApi* guardspeed_gdal_plugin() {
  return &guardspeed::gdal::kApi;
}
