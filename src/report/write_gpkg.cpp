// --gpkg through the GDAL plugin (io/gdal_loader.h).
#include "report/write_gpkg.h"

#include "error.h"
#include "gdal/plugin_api.h"
#include "io/gdal_loader.h"

namespace guardspeed {

void write_gpkg(const nlohmann::ordered_json& geojson, std::ostream& out) {
  std::string why;
  const gdal::PluginApi* api = gdal_plugin(&why);
  if (!api) throw Error("--gpkg needs GDAL: " + why);
  std::string bytes, error;
  if (!api->write_gpkg(geojson.dump(), bytes, error)) throw Error(error);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace guardspeed
