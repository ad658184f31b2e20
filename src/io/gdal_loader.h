#pragma once
/// @file gdal_loader.h
/// Finds and loads the GDAL plugin (gdal/plugin_api.h) on first use: $GUARDSPEED_GDAL_PLUGIN if
/// set, else libguardspeed_gdal.so beside the program or library that holds this code, in its
/// guardspeed/ folder, in ../lib/guardspeed/, or in the install's plugin folder.
#include <string>

namespace guardspeed {
namespace gdal {
struct PluginApi;
}

/// The plugin, or null with `why` (one line: built without GDAL, not found, not loadable).
const gdal::PluginApi* gdal_plugin(std::string* why = nullptr);

}  // namespace guardspeed
