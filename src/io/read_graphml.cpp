// GraphML floor plans: nodes with x/y data, undirected edges forming cycles in any order: the
// outer wall (the cycle of largest area) and holes.
#include <cctype>
#include <map>
#include <optional>
#include <unordered_map>

#include "error.h"
#include "io/parse_number.h"
#include "io/readers.h"

namespace guardspeed {

namespace {

/// One XML start tag: its name and attributes (entities are not expanded; none are needed).
struct Tag {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool self_closing = false;
  bool closing = false;
};

class XmlScanner {
 public:
  XmlScanner(const std::string& text, const std::string& where) : s_(text), where_(where) {}

  /// Advances to the next tag; returns false at the end. Text between tags goes to `text_`.
  bool next(Tag& tag) {
    for (;;) {
      const std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) return false;
      text_ = s_.substr(i_, lt - i_);
      if (s_.compare(lt, 4, "<!--") == 0) {
        i_ = find_or_throw("-->", lt) + 3;
        continue;
      }
      if (s_.compare(lt, 2, "<?") == 0 || s_.compare(lt, 2, "<!") == 0) {
        i_ = find_or_throw(">", lt) + 1;
        continue;
      }
      const std::size_t gt = find_or_throw(">", lt);
      parse_tag(s_.substr(lt + 1, gt - lt - 1), tag);
      i_ = gt + 1;
      return true;
    }
  }
  const std::string& text_before() const { return text_; }

 private:
  std::size_t find_or_throw(const char* what, std::size_t from) const {
    const std::size_t p = s_.find(what, from);
    if (p == std::string::npos) throw Error(where_ + ": malformed GraphML (unterminated tag)");
    return p;
  }
  void parse_tag(std::string body, Tag& tag) const {
    tag = Tag{};
    if (!body.empty() && body[0] == '/') {
      tag.closing = true;
      body.erase(0, 1);
    }
    if (!body.empty() && body.back() == '/') {
      tag.self_closing = true;
      body.pop_back();
    }
    std::size_t k = 0;
    while (k < body.size() && !std::isspace(static_cast<unsigned char>(body[k]))) ++k;
    tag.name = body.substr(0, k);
    while (k < body.size()) {
      while (k < body.size() && std::isspace(static_cast<unsigned char>(body[k]))) ++k;
      const std::size_t eq = body.find('=', k);
      if (eq == std::string::npos) break;
      std::string key = body.substr(k, eq - k);
      while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
      std::size_t q = eq + 1;
      while (q < body.size() && std::isspace(static_cast<unsigned char>(body[q]))) ++q;
      if (q >= body.size() || (body[q] != '"' && body[q] != '\''))
        throw Error(where_ + ": malformed GraphML attribute '" + key + "'");
      const std::size_t close = body.find(body[q], q + 1);
      if (close == std::string::npos) throw Error(where_ + ": malformed GraphML attribute");
      tag.attributes[key] = body.substr(q + 1, close - q - 1);
      k = close + 1;
    }
  }

  const std::string& s_;
  const std::string& where_;
  std::size_t i_ = 0;
  std::string text_;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

std::vector<Point> parse_graphml(const std::string& text, const std::string& where, Rings* holes) {
  if (trim(text).empty()) throw Error(where + ": empty file");
  XmlScanner xml(text, where);
  std::string key_x, key_y;
  std::vector<std::string> node_ids;
  std::unordered_map<std::string, int> node_index;
  std::vector<std::optional<Rational>> xs, ys;
  std::vector<std::pair<int, int>> edges;
  std::vector<std::pair<std::string, std::string>> raw_edges;
  bool seen_graphml = false;
  int current = -1;
  std::string data_key;
  for (Tag tag; xml.next(tag);) {
    if (tag.name == "graphml" && !tag.closing) seen_graphml = true;
    if (tag.closing) {
      if (tag.name == "data" && current >= 0 && !data_key.empty()) {
        const std::string at = where + ": node '" + node_ids[current] + "'";
        if (data_key == key_x) xs[current] = parse_decimal(trim(xml.text_before()), at);
        if (data_key == key_y) ys[current] = parse_decimal(trim(xml.text_before()), at);
        data_key.clear();
      }
      if (tag.name == "node") current = -1;
      continue;
    }
    if (tag.name == "key") {
      const std::string& name = tag.attributes["attr.name"];
      if (name == "vertex-coordinate-x" || name == "x") key_x = tag.attributes["id"];
      if (name == "vertex-coordinate-y" || name == "y") key_y = tag.attributes["id"];
    } else if (tag.name == "node") {
      const std::string id = tag.attributes["id"];
      if (node_index.count(id)) throw Error(where + ": GraphML node '" + id + "' is defined twice");
      node_index[id] = static_cast<int>(node_ids.size());
      node_ids.push_back(id);
      xs.emplace_back();
      ys.emplace_back();
      current = tag.self_closing ? -1 : node_index[id];
    } else if (tag.name == "data") {
      data_key = tag.self_closing ? "" : tag.attributes["key"];
    } else if (tag.name == "edge") {
      raw_edges.emplace_back(tag.attributes["source"], tag.attributes["target"]);
    }
  }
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
