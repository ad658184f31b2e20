// The GeoJSON's features, kind by kind, into GeoPackage layers (in the plugin), written in GDAL's
// memory file system and copied out: the caller's stream goes to a temporary file renamed into
// place.
#include <nlohmann/json.hpp>

#include "gdal/read_layer.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>

#include "error.h"

namespace guardspeed::gdal {

namespace {

using json = nlohmann::ordered_json;

/// "static_guard" -> "static_guards": a layer holds many.
std::string layer_name(const std::string& kind) {
  if (kind == "floor_plan") return kind;
  return kind + "s";
}

enum class FieldKind { kInteger, kReal, kString };

FieldKind kind_of(const json& v) {
  if (v.is_number_integer() || v.is_boolean()) return FieldKind::kInteger;
  if (v.is_number()) return FieldKind::kReal;
  return FieldKind::kString;
}

std::string text_of(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

std::string gpkg_bytes(const std::string& text) {
  const json geojson = json::parse(text);
  static std::once_flag once;
  std::call_once(once, [] {
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);
  });
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
  if (!driver) throw Error("--gpkg: this GDAL has no GeoPackage driver");
  static std::atomic<int> serial{0};
  const std::string mem = "/vsimem/guardspeed_" + std::to_string(serial++) + ".gpkg";
  // Features by kind, kinds in order of first appearance.
  std::vector<std::string> kinds;
  std::map<std::string, std::vector<const json*>> by_kind;
  for (const json& f : geojson.at("features")) {
    const std::string kind = f.at("properties").value("kind", std::string("feature"));
    if (!by_kind.count(kind)) kinds.push_back(kind);
    by_kind[kind].push_back(&f);
  }
  std::unique_ptr<OGRSpatialReference> srs;
  if (geojson.contains("crs")) {
    const std::string name = geojson["crs"]["properties"]["name"];  // urn:ogc:def:crs:EPSG::n
    srs = std::make_unique<OGRSpatialReference>();
    srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (srs->importFromEPSG(std::stoi(name.substr(name.rfind(':') + 1))) != OGRERR_NONE) srs.reset();
  }
  {
    GDALDatasetUniquePtr ds(driver->Create(mem.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds) throw Error("--gpkg: GDAL cannot create a GeoPackage (" + std::string(CPLGetLastErrorMsg()) + ")");
    for (const std::string& kind : kinds) {
      const auto& features = by_kind[kind];
      // One geometry type per layer where the features agree (else any geometry).
      std::string type = features.front()->at("geometry").value("type", std::string());
      for (const json* f : features)
        if (f->at("geometry").value("type", std::string()) != type) type.clear();
      const OGRwkbGeometryType gtype = type == "Point"        ? wkbPoint
                                       : type == "LineString"   ? wkbLineString
                                       : type == "Polygon"      ? wkbPolygon
                                       : type == "MultiPolygon" ? wkbMultiPolygon
                                                                : wkbUnknown;
      char** options = CSLSetNameValue(nullptr, "FID", "fid");
      OGRLayer* layer = ds->CreateLayer(layer_name(kind).c_str(), srs.get(), gtype, options);
      CSLDestroy(options);
      if (!layer) throw Error("--gpkg: GDAL cannot create layer " + layer_name(kind) + " (" + CPLGetLastErrorMsg() + ")");
      // Fields: every property key in order of first appearance, typed by its values.
      std::vector<std::string> keys;
      std::map<std::string, FieldKind> field_kind;
      for (const json* f : features)
        for (auto it = f->at("properties").begin(); it != f->at("properties").end(); ++it) {
          if (it.value().is_null()) continue;
          const FieldKind k = kind_of(it.value());
          auto [at, fresh] = field_kind.emplace(it.key(), k);
          if (fresh) keys.push_back(it.key());
          else if (at->second != k) at->second = (at->second != FieldKind::kString && k != FieldKind::kString)
                                                     ? FieldKind::kReal : FieldKind::kString;
        }
      OGRFieldDefn id_field("feature_id", OFTInteger64);
      layer->CreateField(&id_field);
      for (const std::string& key : keys) {
        const FieldKind k = field_kind[key];
        OGRFieldDefn field(key.c_str(), k == FieldKind::kInteger ? OFTInteger64 : k == FieldKind::kReal ? OFTReal : OFTString);
        if (layer->CreateField(&field) != OGRERR_NONE) throw Error("--gpkg: GDAL cannot create field " + key);
      }
      if (layer->StartTransaction() != OGRERR_NONE) throw Error("--gpkg: GDAL cannot start a transaction");
      for (const json* f : features) {
        OGRFeatureUniquePtr feature(OGRFeature::CreateFeature(layer->GetLayerDefn()));
        if (f->contains("id")) feature->SetField("feature_id", static_cast<GIntBig>(f->at("id").get<long long>()));
        for (auto it = f->at("properties").begin(); it != f->at("properties").end(); ++it) {
          const json& v = it.value();
          if (v.is_null()) continue;
          const FieldKind k = field_kind[it.key()];
          if (k == FieldKind::kInteger) feature->SetField(it.key().c_str(), static_cast<GIntBig>(v.is_boolean() ? v.get<bool>() : v.get<long long>()));
          else if (k == FieldKind::kReal) feature->SetField(it.key().c_str(), v.get<double>());
          else feature->SetField(it.key().c_str(), text_of(v).c_str());
        }
        OGRGeometry* g = OGRGeometryFactory::createFromGeoJson(f->at("geometry").dump().c_str());
        if (!g) throw Error("--gpkg: GDAL cannot read back a " + type + " geometry of " + kind);
        if (srs) g->assignSpatialReference(srs.get());
        feature->SetGeometryDirectly(g);
        if (layer->CreateFeature(feature.get()) != OGRERR_NONE)
          throw Error("--gpkg: GDAL cannot write a feature of " + kind + " (" + CPLGetLastErrorMsg() + ")");
      }
      if (layer->CommitTransaction() != OGRERR_NONE) throw Error("--gpkg: GDAL cannot commit layer " + kind);
    }
  }  // closed: the file is complete in memory
  vsi_l_offset size = 0;
  GByte* bytes = VSIGetMemFileBuffer(mem.c_str(), &size, TRUE);
  if (!bytes) throw Error("--gpkg: GDAL wrote no GeoPackage");
  std::string out(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(size));
  VSIFree(bytes);
  return out;
}

}  // namespace guardspeed::gdal
