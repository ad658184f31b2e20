// GIS floor plans through the GDAL plugin (io/gdal_loader.h); DXF outlines are nested here,
// exactly. Without the plugin: GIS files are refused in one line, and the common geographic
// CRS are still known, so that a GeoJSON in degrees is refused.
#include "io/read_gdal.h"

#include "error.h"
#include "gdal/plugin_api.h"
#include "io/gdal_loader.h"
#include "io/nest_outlines.h"

namespace guardspeed {

bool gdal_available() { return gdal_plugin() != nullptr; }

std::string gdal_version() {
  const gdal::PluginApi* api = gdal_plugin();
  return api ? api->gdal_release() : "";
}

std::vector<RawPolygon> read_gdal(const std::string& path, const InputSelection& selection) {
  std::string why;
  const gdal::PluginApi* api = gdal_plugin(&why);
  if (!api) throw Error(path + ": cannot read GeoPackage, Shapefile, FlatGeobuf, KML, GML or DXF: " + why);
  gdal::LayerRead layer;
  std::string error;
  if (!api->read(path, selection, layer, error)) throw Error(error);
  std::vector<RawPolygon> plans = layer.drawing ? nest_outlines(std::move(layer.outlines), path) : std::move(layer.plans);
  for (RawPolygon& p : plans) {
    p.crs = layer.crs;
    p.units = layer.units;
    p.notes = layer.notes;
  }
  return plans;
}

namespace {

/// Common CRS known without GDAL's database: geographic ones, and projected ones in metres.
struct Known {
  int first, last;  // EPSG codes
  bool geographic;
};
constexpr Known kKnown[] = {
    {4326, 4326, true}, {4258, 4258, true}, {4269, 4269, true}, {4283, 4283, true}, {4167, 4167, true},
    {4230, 4230, true}, {4267, 4267, true}, {4612, 4612, true}, {6668, 6668, true}, {4490, 4490, true},
    {4674, 4674, true}, {4617, 4617, true}, {4171, 4171, true}, {7844, 7844, true},
    {3857, 3857, false}, {3395, 3395, false}, {32601, 32660, false}, {32701, 32760, false},  // WGS 84 UTM
    {25828, 25838, false},  // ETRS89 UTM
    {26901, 26923, false},  // NAD83 UTM
    {3035, 3035, false}, {3034, 3034, false}, {2154, 2154, false}, {27700, 27700, false}, {28992, 28992, false},
    {2056, 2056, false}, {21781, 21781, false}, {31466, 31469, false}, {5514, 5514, false}, {3006, 3006, false},
    {3067, 3067, false}, {2180, 2180, false}, {3763, 3763, false}, {31370, 31370, false}, {2193, 2193, false},
    {28348, 28358, false},  // GDA94 MGA
    {7846, 7859, false},    // GDA2020 MGA
};

}  // namespace

std::optional<CrsFacts> builtin_crs_facts(const std::string& crs) {
  if (crs == "OGC:CRS84") return CrsFacts{true, "", "WGS 84 (CRS84)"};
  if (crs.rfind("EPSG:", 0) != 0 || crs.size() > 14) return std::nullopt;
  const std::string digits = crs.substr(5);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const int code = std::stoi(digits);
  for (const Known& k : kKnown)
    if (k.first <= code && code <= k.last) return k.geographic ? CrsFacts{true, "", ""} : CrsFacts{false, "m", ""};
  return std::nullopt;
}

std::vector<std::string> builtin_crs_codes() {
  std::vector<std::string> codes{"OGC:CRS84"};
  for (const Known& k : kKnown)
    for (int c = k.first; c <= k.last; ++c) codes.push_back("EPSG:" + std::to_string(c));
  return codes;
}

std::optional<CrsFacts> gdal_crs_facts(const std::string& crs) {
  CrsFacts f;
  if (const gdal::PluginApi* api = gdal_plugin(); api && api->crs_facts(crs, f)) return f;
  return std::nullopt;
}

CrsFacts crs_facts(const std::string& crs) {
  // The common ones without loading GDAL (its start-up costs a run ~100 ms); the others from its
  // database.
  if (const std::optional<CrsFacts> f = builtin_crs_facts(crs)) return *f;
  if (const std::optional<CrsFacts> f = gdal_crs_facts(crs)) return *f;
  return {};
}

}  // namespace guardspeed
