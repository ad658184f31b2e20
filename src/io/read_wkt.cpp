// WKT POLYGON((x y, x y, ...), (hole), ...): the outer ring, then holes. MULTIPOLYGON(((...))) with one
// part is read as its polygon.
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

std::vector<Point> parse_wkt(const std::string& text, const std::string& where, Rings* holes,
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
                "' is not supported (expected POLYGON or a one-part MULTIPOLYGON)");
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
  if (multi) c.expect('(');
  c.expect('(');
  std::vector<Point> outer;
  for (int r = 0;; ++r) {
    c.expect('(');
    std::vector<Point> ring;
    const std::string label = r == 0 ? "" : "hole " + std::to_string(r) + " ";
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
    if (r == 0) outer = std::move(ring);
    else holes->push_back(std::move(ring));
    if (!c.accept(',')) break;
    if (!holes) throw Error(holes_message(where));
  }
  c.expect(')');
  if (multi) {
    if (c.accept(','))
      throw Error(where + ": WKT MULTIPOLYGON has more than one part; guardspeed plans one floor plan");
    c.expect(')');
  }
  c.skip_space();
  if (c.i != text.size()) throw Error(where + ": unexpected text after the WKT polygon");
  return outer;
}

}  // namespace guardspeed
