// GeoJSON Polygon, MultiPolygon, Feature or FeatureCollection: one plan per polygon. Numbers are read from their
// source text, so decimals stay exact (nlohmann's DOM would round them to double).
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "error.h"
#include "io/parse_number.h"
#include "io/readers.h"

namespace guardspeed {

namespace {

using json = nlohmann::json;
constexpr const char* kNumberTag = "\x01#";  // marks a number kept as its source text

/// A SAX handler that builds the DOM but keeps every number as tagged source text.
class ExactNumberSax {
 public:
  explicit ExactNumberSax(json& root) : dom_(root, true) {}
  bool null() { return dom_.null(); }
  bool boolean(bool v) { return dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return tagged(std::to_string(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return tagged(std::to_string(v)); }
  bool number_float(json::number_float_t, const json::string_t& s) { return tagged(s); }
  bool string(json::string_t& s) { return dom_.string(s); }
  bool binary(json::binary_t& b) { return dom_.binary(b); }
  bool start_object(std::size_t n) {
    keys_.emplace_back();
    return deeper() && dom_.start_object(n);
  }
  // A member named twice is refused: readers differ on which one wins (nlohmann keeps the last,
  // others the first), so a validator could see another plan than guardspeed does.
  bool key(json::string_t& k) {
    if (!keys_.back().insert(k).second)
      throw Error("duplicate member \"" + k.substr(0, 40) + "\" in one JSON object (which one counts is ambiguous)");
    return dom_.key(k);
  }
  bool end_object() {
    keys_.pop_back();
    return --depth_, dom_.end_object();
  }
  bool start_array(std::size_t n) { return deeper() && dom_.start_array(n); }
  bool end_array() { return --depth_, dom_.end_array(); }
  bool parse_error(std::size_t pos, const std::string& token, const nlohmann::detail::exception& e) {
    return dom_.parse_error(pos, token, e);
  }

 private:
  // GeoJSON needs 6 levels (FeatureCollection, features, Feature, geometry, rings, positions);
  // deeper input is refused before it is built (a DOM thousands deep overflows the stack).
  static constexpr int kMaxDepth = 64;
  int depth_ = 0;
  std::vector<std::set<std::string>> keys_;
  bool deeper() {
    if (++depth_ > kMaxDepth) throw Error("JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
    return true;
  }
  bool tagged(const std::string& text) {
    std::string s = kNumberTag + text;
    return dom_.string(s);
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
};

Rational coordinate(const json& v, const std::string& at) {
  if (!v.is_string() || v.get_ref<const std::string&>().rfind(kNumberTag, 0) != 0)
    throw Error(at + ": coordinate is not a number");
  return parse_decimal(v.get_ref<const std::string&>().substr(2), at);
}

std::string id_text(const json& v) {
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    return s.rfind(kNumberTag, 0) == 0 ? s.substr(2) : s;
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return "";
}

/// The rings of one GeoJSON Polygon's coordinates: the outer ring, then holes.
RawPolygon polygon_rings(const json& rings, const std::string& where) {
  if (!rings.is_array()) throw Error(where + ": GeoJSON polygon coordinates are not an array");
  if (rings.empty()) throw Error(where + ": GeoJSON Polygon has no ring");
  RawPolygon plan;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::string label = r == 0 ? "" : "hole " + std::to_string(r) + " ";
    if (!rings[r].is_array()) throw Error(where + ": GeoJSON " + (r ? label : "") + "ring is not an array");
    std::vector<Point> ring;
    for (const json& position : rings[r]) {
      const std::string at = where + ": " + label + "vertex " + std::to_string(ring.size());
      if (!position.is_array() || position.size() < 2)
        throw Error(at + ": position is not an [x, y] array");
      ring.push_back({coordinate(position[0], at), coordinate(position[1], at)});
    }
    if (r == 0) plan.ring = std::move(ring);
    else plan.holes.push_back(std::move(ring));
  }
  return plan;
}

/// The plans of one geometry, named `name` (a MultiPolygon's parts `name.1`, `name.2`, ...).
void geometry_plans(const json& g, const std::string& name, const std::string& where, std::vector<RawPolygon>* out) {
  const std::string at = name.empty() ? where : where + ": feature " + name;
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string())
    throw Error(at + ": not a GeoJSON geometry (no \"type\")");
  const std::string type = g["type"];
  if (type != "Polygon" && type != "MultiPolygon")
    throw Error(at + ": GeoJSON geometry '" + type.substr(0, 40) + "' is not a Polygon or MultiPolygon");
  if (!g.contains("coordinates") || !g["coordinates"].is_array())
    throw Error(at + ": GeoJSON " + type + " has no coordinates array");
  const json& c = g["coordinates"];
  if (type == "Polygon") {
    out->push_back(polygon_rings(c, at));
    out->back().name = name;
    return;
  }
  if (c.empty()) throw Error(at + ": GeoJSON MultiPolygon has no part");
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::string part = c.size() == 1 ? name : (name.empty() ? "" : name + ".") + std::to_string(k + 1);
    out->push_back(polygon_rings(c[k], c.size() == 1 ? at : at + (name.empty() ? ": part " + part : "." + std::to_string(k + 1))));
    out->back().name = part;
  }
}

/// "EPSG:n" from a legacy GeoJSON "crs" member (urn:ogc:def:crs:EPSG::n, EPSG:n), "OGC:CRS84"
/// for WGS 84 longitude/latitude, else the name as written.
std::string crs_of(const json& doc) {
  if (!doc.is_object() || !doc.contains("crs") || !doc["crs"].is_object()) return "";
  const json& c = doc["crs"];
  if (!c.contains("properties") || !c["properties"].is_object() || !c["properties"].contains("name") ||
      !c["properties"]["name"].is_string())
    return "";
  const std::string name = c["properties"]["name"];
  const auto epsg = name.rfind("EPSG");
  if (epsg != std::string::npos) {
    const std::size_t b = name.find_first_of("0123456789", epsg);
    if (b != std::string::npos) {
      std::size_t e = b;
      while (e < name.size() && name[e] >= '0' && name[e] <= '9') ++e;
      if (e == name.size() && e - b <= 9) return "EPSG:" + name.substr(b);
    }
  }
  if (name.find("CRS84") != std::string::npos) return "OGC:CRS84";
  return name.substr(0, 80);
}

}  // namespace

std::vector<RawPolygon> parse_geojson_plans(const std::string& text, const std::string& where,
                                            const std::string& name_field) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(where + ": empty file");
  json doc;
  ExactNumberSax sax(doc);
  try {
    json::sax_parse(text, &sax);
  } catch (const json::exception& e) {
    throw Error(where + ": malformed JSON (" + std::string(e.what()) + ")");
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  if (!doc.is_object() || !doc.contains("type") || !doc["type"].is_string())
    throw Error(where + ": not a GeoJSON object (no \"type\")");
  const std::string type = doc["type"];
  std::vector<RawPolygon> plans;
  // A feature's name: the --name-field property, else its id, else its place in the collection.
  const auto feature_plans = [&](const json& f, std::size_t index, bool in_collection) {
    if (!f.is_object() || !f.contains("type") || f["type"] != "Feature")
      throw Error(where + ": feature " + std::to_string(index) + " is not a GeoJSON Feature");
    std::string name;
    if (!name_field.empty()) {
      const bool has = f.contains("properties") && f["properties"].is_object() && f["properties"].contains(name_field);
      if (!has || id_text(f["properties"][name_field]).empty())
        throw Error(where + ": feature " + std::to_string(index) + " has no property '" + name_field +
                    "' to name it by (--name-field)");
      name = id_text(f["properties"][name_field]);
    } else if (f.contains("id") && !id_text(f["id"]).empty()) {
      name = id_text(f["id"]);
    } else if (in_collection) {
      name = std::to_string(index);
    }
    if (!f.contains("geometry") || f["geometry"].is_null())
      throw Error(where + ": " + (name.empty() ? std::string("GeoJSON Feature") : "feature " + name) + " has no geometry");
    geometry_plans(f["geometry"], name, where, &plans);
  };
  if (type == "Polygon" || type == "MultiPolygon") {
    geometry_plans(doc, "", where, &plans);
  } else if (type == "Feature") {
    feature_plans(doc, 0, false);
  } else if (type == "FeatureCollection") {
    if (!doc.contains("features") || !doc["features"].is_array())
      throw Error(where + ": GeoJSON FeatureCollection has no features array");
    const json& features = doc["features"];
    if (features.empty()) throw Error(where + ": GeoJSON FeatureCollection has no features: nothing to plan");
    for (std::size_t i = 0; i < features.size(); ++i) feature_plans(features[i], i, features.size() > 1);
  } else {
    throw Error(where + ": GeoJSON geometry '" + type.substr(0, 40) +
                "' is not supported (expected Polygon, MultiPolygon, Feature or FeatureCollection)");
  }
  const std::string crs = crs_of(doc);
  for (RawPolygon& p : plans) p.crs = crs;
  return plans;
}

std::vector<Point> parse_geojson(const std::string& text, const std::string& where, Rings* holes) {
  std::vector<RawPolygon> plans = parse_geojson_plans(text, where);
  if (plans.size() != 1) throw Error(many_plans_message(where, plans));
  if (!plans[0].holes.empty() && !holes) throw Error(holes_message(where));
  if (holes) *holes = std::move(plans[0].holes);
  return std::move(plans[0].ring);
}

}  // namespace guardspeed
