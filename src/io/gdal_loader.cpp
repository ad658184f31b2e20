#include "io/gdal_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "error.h"
#include "gdal/plugin_api.h"

namespace guardspeed {

namespace {

struct Loaded {
  const gdal::PluginApi* api = nullptr;
  std::string why;
};

Loaded load() {
  Loaded l;
#ifndef GUARDSPEED_HAVE_GDAL
  l.why = "this guardspeed was built without GDAL (install libgdal-dev and rebuild)";
  return l;
#else
  const std::string name = "libguardspeed_gdal.so";
  std::vector<std::string> tried;
  if (const char* env = std::getenv("GUARDSPEED_GDAL_PLUGIN"); env && *env) {
    tried.push_back(env);
  } else {
    Dl_info info{};
    if (dladdr(reinterpret_cast<const void*>(&load), &info) && info.dli_fname) {
      std::error_code ec;
      std::filesystem::path self = std::filesystem::canonical(info.dli_fname, ec);
      if (ec) self = info.dli_fname;
      const std::filesystem::path dir = self.parent_path();
      for (const std::filesystem::path& p :
           {dir / name, dir / "guardspeed" / name, dir.parent_path() / "lib" / "guardspeed" / name})
        tried.push_back(p.string());
    }
    tried.push_back(std::string(GUARDSPEED_PLUGIN_DIR) + "/" + name);
  }
  std::string errors;
  for (const std::string& path : tried) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = dlerror();
      errors = path + ": " + (e ? e : "cannot load");
      continue;
    }
    using Entry = const gdal::PluginApi* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "guardspeed_gdal_plugin"));
    const gdal::PluginApi* api = entry ? entry() : nullptr;
    if (!api || api->version != gdal::kPluginApiVersion) {
      errors = path + ": not this guardspeed's GDAL plugin (a stale build?)";
      continue;
    }
    l.api = api;
    return l;
  }
  l.why = errors.empty() ? "the GDAL plugin " + name + " is not installed beside guardspeed (looked in " +
                               (tried.empty() ? std::string("no folder") : tried.front()) +
                               " and others; $GUARDSPEED_GDAL_PLUGIN names it)"
                         : "the GDAL plugin cannot be loaded: " + errors;
  return l;
#endif
}

}  // namespace

const gdal::PluginApi* gdal_plugin(std::string* why) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (!loaded.api && why) *why = one_line(loaded.why);
  return loaded.api;
}

}  // namespace guardspeed
