// GraphML floor plans: nodes with x/y data, undirected edges forming cycles in any order: the
// outer wall (the cycle of largest area) and holes. XML through expat (CDATA, character
// references, namespaces and key defaults as XML has them), with entity declarations and
// nesting deeper than 64 refused.
#include <expat.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <type_traits>
#include <unordered_map>

#include "error.h"
#include "io/parse_number.h"
#include "io/readers.h"

namespace guardspeed {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// GraphML needs 5 levels (graphml, graph, node, data, text); deeper input is refused.
constexpr int kMaxDepth = 64;

/// What the expat callbacks collect: keys (with defaults), nodes with their data, edges.
struct GraphmlDocument {
  std::string where;
  std::string error;  ///< set by a callback that stopped the parser
  XML_Parser parser = nullptr;
  int depth = 0;
  bool seen_graphml = false;
  // Keys for nodes: id -> which coordinate; their <default> values.
  std::string key_x, key_y;
  std::optional<std::string> default_x, default_y;
  std::string open_key;     ///< the <key> being read (its id), for its <default>
  bool in_default = false;
  std::vector<std::string> node_ids;
  std::unordered_map<std::string, int> node_index;
  std::vector<std::optional<std::string>> xs, ys;
  std::vector<std::pair<std::string, std::string>> raw_edges;
  int current = -1;         ///< the <node> being read
  std::string data_key;     ///< the <data> being read (its key)
  bool in_data = false;
  std::string text;         ///< character data of the <data> or <default> being read

  void stop(const std::string& message) {
    if (error.empty()) error = message;
    XML_StopParser(parser, XML_FALSE);
  }
};

/// An element's name without its namespace prefix ("g:node" -> "node").
std::string local(const XML_Char* name) {
  const std::string n = name;
  const auto colon = n.rfind(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

std::string attribute(const XML_Char** atts, const char* want) {
  for (int i = 0; atts[i]; i += 2)
    if (local(atts[i]) == want) return atts[i + 1];
  return "";
}

void XMLCALL on_start(void* user, const XML_Char* name, const XML_Char** atts) {
  auto& d = *static_cast<GraphmlDocument*>(user);
  if (++d.depth > kMaxDepth) return d.stop(d.where + ": XML nested deeper than " + std::to_string(kMaxDepth) + " levels");
  const std::string tag = local(name);
  if (tag == "graphml") {
    d.seen_graphml = true;
  } else if (tag == "key") {
    const std::string for_what = attribute(atts, "for");
    const std::string attr = attribute(atts, "attr.name");
    const std::string id = attribute(atts, "id");
    d.open_key.clear();
    if (for_what.empty() || for_what == "node" || for_what == "all") {
      if (attr == "vertex-coordinate-x" || attr == "x") d.key_x = id, d.open_key = id;
      if (attr == "vertex-coordinate-y" || attr == "y") d.key_y = id, d.open_key = id;
    }
  } else if (tag == "default") {
    d.in_default = !d.open_key.empty();
    d.text.clear();
  } else if (tag == "node") {
    const std::string id = attribute(atts, "id");
    if (d.node_index.count(id)) return d.stop(d.where + ": GraphML node '" + one_line(id, 60) + "' is defined twice");
    d.node_index[id] = static_cast<int>(d.node_ids.size());
    d.current = static_cast<int>(d.node_ids.size());
    d.node_ids.push_back(id);
    d.xs.emplace_back();
    d.ys.emplace_back();
  } else if (tag == "data") {
    d.in_data = d.current >= 0;
    d.data_key = attribute(atts, "key");
    d.text.clear();
  } else if (tag == "edge") {
    d.raw_edges.emplace_back(attribute(atts, "source"), attribute(atts, "target"));
  }
}

void XMLCALL on_end(void* user, const XML_Char* name) {
  auto& d = *static_cast<GraphmlDocument*>(user);
  --d.depth;
  const std::string tag = local(name);
  if (tag == "data" && d.in_data) {
    if (d.data_key == d.key_x && !d.key_x.empty()) d.xs[d.current] = trim(d.text);
    if (d.data_key == d.key_y && !d.key_y.empty()) d.ys[d.current] = trim(d.text);
    d.in_data = false;
  } else if (tag == "default" && d.in_default) {
    if (d.open_key == d.key_x) d.default_x = trim(d.text);
    if (d.open_key == d.key_y) d.default_y = trim(d.text);
    d.in_default = false;
  } else if (tag == "key") {
    d.open_key.clear();
  } else if (tag == "node") {
    d.current = -1;
  }
}

void XMLCALL on_text(void* user, const XML_Char* s, int len) {
  auto& d = *static_cast<GraphmlDocument*>(user);
  if (d.in_data || d.in_default) {
    if (d.text.size() + static_cast<std::size_t>(len) > 8192)
      return d.stop(d.where + ": a GraphML data value longer than 8192 characters");
    d.text.append(s, static_cast<std::size_t>(len));
  }
}

// An entity declaration is how an XML bomb starts (a billion laughs): refused, with its DTD.
void XMLCALL on_entity(void* user, const XML_Char*, int, const XML_Char*, int, const XML_Char*, const XML_Char*,
                       const XML_Char*, const XML_Char*) {
  auto& d = *static_cast<GraphmlDocument*>(user);
  d.stop(d.where + ": XML entity declarations are refused (GraphML needs none; an XML bomb?)");
}

}  // namespace

std::vector<Point> parse_graphml(const std::string& text, const std::string& where, Rings* holes) {
  if (trim(text).empty()) throw Error(where + ": empty file");
  GraphmlDocument doc;
  doc.where = where;
  std::unique_ptr<std::remove_pointer_t<XML_Parser>, decltype(&XML_ParserFree)> parser(XML_ParserCreate(nullptr),
                                                                                       &XML_ParserFree);
  if (!parser) throw Error(where + ": cannot start the XML parser");
  doc.parser = parser.get();
  XML_SetUserData(parser.get(), &doc);
  XML_SetElementHandler(parser.get(), on_start, on_end);
  XML_SetCharacterDataHandler(parser.get(), on_text);
  XML_SetEntityDeclHandler(parser.get(), on_entity);
  // Fed in pieces: XML_Parse takes an int length.
  constexpr std::size_t kChunk = std::size_t{1} << 24;
  for (std::size_t at = 0; at < text.size() || at == 0; at += kChunk) {
    const std::size_t len = std::min(kChunk, text.size() - at);
    const bool last = at + len >= text.size();
    if (XML_Parse(parser.get(), text.data() + at, static_cast<int>(len), last ? XML_TRUE : XML_FALSE) != XML_STATUS_OK) {
      if (!doc.error.empty()) throw Error(doc.error);
      throw Error(where + ": malformed GraphML (line " + std::to_string(XML_GetCurrentLineNumber(parser.get())) + ": " +
                  XML_ErrorString(XML_GetErrorCode(parser.get())) + ")");
    }
    if (last) break;
  }
  const bool seen_graphml = doc.seen_graphml;
  const std::string& key_x = doc.key_x;
  const std::string& key_y = doc.key_y;
  std::vector<std::string>& node_ids = doc.node_ids;
  std::unordered_map<std::string, int>& node_index = doc.node_index;
  std::vector<std::optional<Rational>> xs(node_ids.size()), ys(node_ids.size());
  for (std::size_t i = 0; i < node_ids.size(); ++i) {
    const std::string at = where + ": node '" + one_line(node_ids[i], 60) + "'";
    const std::optional<std::string>& x = doc.xs[i] ? doc.xs[i] : doc.default_x;
    const std::optional<std::string>& y = doc.ys[i] ? doc.ys[i] : doc.default_y;
    if (x) xs[i] = parse_decimal(*x, at);
    if (y) ys[i] = parse_decimal(*y, at);
  }
  const std::vector<std::pair<std::string, std::string>>& raw_edges = doc.raw_edges;
  if (!seen_graphml) throw Error(where + ": not a GraphML document");
  if (key_x.empty() || key_y.empty())
    throw Error(where + ": GraphML has no vertex-coordinate-x / vertex-coordinate-y keys");
  const int n = static_cast<int>(node_ids.size());
  for (int i = 0; i < n; ++i)
    if (!xs[i] || !ys[i]) throw Error(where + ": GraphML node '" + node_ids[i] + "' has no coordinates");
  std::vector<std::vector<int>> adjacent(n);
  for (const auto& [s, t] : raw_edges) {
    auto a = node_index.find(s), b = node_index.find(t);
    if (a == node_index.end() || b == node_index.end())
      throw Error(where + ": GraphML edge refers to an unknown node '" +
                  (a == node_index.end() ? s : t) + "'");
    adjacent[a->second].push_back(b->second);
    adjacent[b->second].push_back(a->second);
  }
  if (n == 0) throw Error(where + ": GraphML has no nodes");
  for (int i = 0; i < n; ++i)
    if (adjacent[i].size() != 2)
      throw Error(where + ": GraphML node '" + node_ids[i] + "' has " +
                  std::to_string(adjacent[i].size()) +
                  " edges; a floor-plan boundary needs exactly 2 at every node");
  // Walk every cycle, in the order of its first node.
  std::vector<std::vector<Point>> cycles;
  std::vector<int> first_node;
  std::vector<bool> seen(n, false);
  for (int start = 0; start < n; ++start) {
    if (seen[start]) continue;
    std::vector<Point> ring;
    int prev = -1, cur = start;
    while (!seen[cur]) {
      seen[cur] = true;
      ring.push_back({*xs[cur], *ys[cur]});
      const int next = adjacent[cur][0] != prev ? adjacent[cur][0] : adjacent[cur][1];
      prev = cur;
      cur = next;
    }
    cycles.push_back(std::move(ring));
    first_node.push_back(start);
  }
  if (cycles.size() > 1 && !holes)
    throw Error(where + ": GraphML edges form " + std::to_string(cycles.size()) +
                " cycles (the outer wall and holes); holes are not supported here");
  // The outer wall is the cycle enclosing the others: the one of largest area (exact).
  std::size_t outer = 0;
  Rational best = -1;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const std::vector<Point>& r = cycles[c];
    Rational twice = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point& a = r[i];
      const Point& b = r[(i + 1) % r.size()];
      twice += a.x * b.y - a.y * b.x;
    }
    if (abs(twice) > best) best = abs(twice), outer = c;
  }
  for (std::size_t c = 0; c < cycles.size(); ++c)
    if (c != outer) holes->push_back(std::move(cycles[c]));
  return std::move(cycles[outer]);
}

}  // namespace guardspeed
