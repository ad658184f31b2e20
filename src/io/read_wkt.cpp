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

std::vector<Point> parse_wkt(const std::string& text, const std::string& where, Rings* holes) {
  WktCursor c{text, where};
  c.skip_space();
  if (c.i == text.size()) throw Error(where + ": empty file");
  std::string tag = c.word();
  for (auto& ch : tag) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (tag != "POLYGON" && tag != "MULTIPOLYGON")
    throw Error(where + ": WKT geometry '" + tag + "' is not supported (expected POLYGON or a one-part MULTIPOLYGON)");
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
      c.skip_space();
      if (c.i < text.size() && text[c.i] != ',' && text[c.i] != ')')
        throw Error(at + ": malformed WKT coordinate (more than two values?)");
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
