// WKT POLYGON((x y, x y, ...), (hole), ...): the outer ring, then holes. MULTIPOLYGON(((...)), ...):
// one plan per part, named 1, 2, ... (a one-part MULTIPOLYGON is read as its polygon).
#include <cctype>

#include "error.h"
#include "io/parse_number.h"
#include "io/readers.h"

namespace guardspeed {

namespace {

struct WktCursor {
  const std::string& s;
  const std::string& where;
  std::size_t i = 0;
  void skip_space() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  bool accept(char c) {
    skip_space();
    if (i < s.size() && s[i] == c) {
      ++i;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!accept(c))
      throw Error(where + ": malformed WKT: expected '" + std::string(1, c) + "' at offset " +
                  std::to_string(i));
  }
  std::string word() {
    skip_space();
    const std::size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != ',' &&
           s[i] != '(' && s[i] != ')')
      ++i;
    return s.substr(b, i - b);
  }
};

}  // namespace

std::vector<RawPolygon> parse_wkt_plans(const std::string& text, const std::string& where,
                                        std::vector<std::string>* notes) {
  WktCursor c{text, where};
  c.skip_space();
  if (c.i == text.size()) throw Error(where + ": empty file");
  const auto upper = [](std::string w) {
    for (auto& ch : w) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return w;
  };
  std::string tag = upper(c.word());
  if (tag.rfind("SRID=", 0) == 0) {  // PostGIS EWKT: SRID=4326;POLYGON(...)
    const std::size_t semi = tag.find(';');
    if (semi == std::string::npos) throw Error(where + ": malformed EWKT: expected ';' after " + tag.substr(0, 20));
    if (notes)
      notes->push_back("EWKT " + tag.substr(0, std::min<std::size_t>(semi, 20)) +
                       " ignored: coordinates are planned as plane coordinates in their own units");
    tag = tag.substr(semi + 1);
    if (tag.empty()) tag = upper(c.word());
  }
  int dims = 2;
  std::string extra;  // "Z", "M" or "ZM"
  for (const char* suffix : {"ZM", "Z", "M"}) {
    const std::string sfx = suffix;
    if ((tag == "POLYGON" + sfx || tag == "MULTIPOLYGON" + sfx)) {
      tag.resize(tag.size() - sfx.size());
      extra = sfx;
      break;
    }
  }
  if (tag != "POLYGON" && tag != "MULTIPOLYGON")
    throw Error(where + ": WKT geometry '" + tag.substr(0, 40) +
                "' is not supported (expected POLYGON or MULTIPOLYGON)");
  if (extra.empty()) {
    const std::size_t before = c.i;
    const std::string next = upper(c.word());
    if (next == "Z" || next == "M" || next == "ZM") extra = next;
    else if (next == "EMPTY") throw Error(where + ": WKT " + tag + " EMPTY has no vertices: nothing to plan");
    else c.i = before;
  }
  if (!extra.empty()) {
    dims = extra == "ZM" ? 4 : 3;
    const std::size_t before = c.i;
    if (upper(c.word()) == "EMPTY") throw Error(where + ": WKT " + tag + " " + extra + " EMPTY has no vertices: nothing to plan");
    c.i = before;
    if (notes)
      notes->push_back("WKT " + tag + " " + extra + ": the " + (extra == "M" ? "measures (m)" : extra == "Z" ? "heights (z)" : "heights and measures (z, m)") +
                       " were dropped; the plan is the 2-D ring");
  }
  const bool multi = tag == "MULTIPOLYGON";
  // One polygon's rings: the outer ring, then holes; `part` names a MULTIPOLYGON's part in errors.
  const auto polygon = [&](const std::string& part) {
    RawPolygon plan;
    c.expect('(');
    for (int r = 0;; ++r) {
      c.expect('(');
      std::vector<Point> ring;
      const std::string label = part + (r == 0 ? "" : "hole " + std::to_string(r) + " ");
      do {
        const std::string at = where + ": " + label + "vertex " + std::to_string(ring.size());
        const std::string x = c.word(), y = c.word();
        if (x.empty() || y.empty()) throw Error(at + ": malformed WKT coordinate pair");
        ring.push_back({parse_decimal(x, at), parse_decimal(y, at)});
        for (int d = 2; d < dims; ++d) {  // z and m: checked as numbers, then dropped
          const std::string v = c.word();
          if (v.empty()) throw Error(at + ": WKT " + extra + " coordinate with fewer than " + std::to_string(dims) + " values");
          (void)parse_decimal(v, at);
        }
        c.skip_space();
        if (c.i < text.size() && text[c.i] != ',' && text[c.i] != ')')
          throw Error(at + ": malformed WKT coordinate: more than " + std::to_string(dims) +
                      " values (a 3-D ring is written POLYGON Z, with a measure POLYGON M or ZM)");
      } while (c.accept(','));
      c.expect(')');
      if (r == 0) plan.ring = std::move(ring);
      else plan.holes.push_back(std::move(ring));
      if (!c.accept(',')) break;
    }
    c.expect(')');
    return plan;
  };
  std::vector<RawPolygon> plans;
  if (!multi) {
    plans.push_back(polygon(""));
  } else {
    c.expect('(');
    do {
      const std::string name = std::to_string(plans.size() + 1);
      plans.push_back(polygon("part " + name + " "));
      plans.back().name = name;
    } while (c.accept(','));
    c.expect(')');
    if (plans.size() == 1) plans[0].name.clear();
  }
  c.skip_space();
  if (c.i != text.size()) throw Error(where + ": unexpected text after the WKT polygon");
  return plans;
}

std::vector<Point> parse_wkt(const std::string& text, const std::string& where, Rings* holes,
                             std::vector<std::string>* notes) {
  std::vector<RawPolygon> plans = parse_wkt_plans(text, where, notes);
  if (plans.size() != 1) throw Error(many_plans_message(where, plans));
  if (!plans[0].holes.empty() && !holes) throw Error(holes_message(where));
  if (holes) *holes = std::move(plans[0].holes);
  return std::move(plans[0].ring);
}

}  // namespace guardspeed
