// GeoJSON Polygon / Feature / FeatureCollection with one polygon. Numbers are read from their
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

const json& polygon_geometry(const json& doc, const std::string& where) {
  if (!doc.is_object() || !doc.contains("type") || !doc["type"].is_string())
    throw Error(where + ": not a GeoJSON object (no \"type\")");
  const std::string type = doc["type"];
  if (type == "Polygon" || type == "MultiPolygon") return doc;
  if (type == "Feature") {
    if (!doc.contains("geometry") || doc["geometry"].is_null())
      throw Error(where + ": GeoJSON Feature has no geometry");
    return polygon_geometry(doc["geometry"], where);
  }
  if (type == "FeatureCollection") {
    if (!doc.contains("features") || !doc["features"].is_array())
      throw Error(where + ": GeoJSON FeatureCollection has no features array");
    if (doc["features"].size() != 1)
      throw Error(where + ": GeoJSON FeatureCollection holds " +
                  std::to_string(doc["features"].size()) + " features; expected exactly one");
    return polygon_geometry(doc["features"][0], where);
  }
  throw Error(where + ": GeoJSON geometry '" + type + "' is not supported (expected Polygon or a one-part MultiPolygon)");
}

}  // namespace

std::vector<Point> parse_geojson(const std::string& text, const std::string& where, Rings* holes) {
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
  const json& geometry = polygon_geometry(doc, where);
  if (!geometry.contains("coordinates") || !geometry["coordinates"].is_array())
    throw Error(where + ": GeoJSON Polygon has no coordinates array");
  const json* parts = &geometry["coordinates"];
  if (geometry["type"] == "MultiPolygon") {  // one part: its polygon; more: an error
    if (parts->size() != 1)
      throw Error(where + ": GeoJSON MultiPolygon has " + std::to_string(parts->size()) +
                  " parts; guardspeed plans one floor plan (a one-part MultiPolygon, or a Polygon)");
    parts = &(*parts)[0];
    if (!parts->is_array()) throw Error(where + ": GeoJSON MultiPolygon part is not an array");
  }
  const json& rings = *parts;
  if (rings.empty()) throw Error(where + ": GeoJSON Polygon has no ring");
  if (rings.size() > 1 && !holes) throw Error(holes_message(where));
  std::vector<Point> outer;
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
    if (r == 0) outer = std::move(ring);
    else holes->push_back(std::move(ring));
  }
  return outer;
}

}  // namespace guardspeed
