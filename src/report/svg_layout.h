#pragma once
/// @file svg_layout.h
/// What the SVG writers share to keep everything inside the picture: a text width estimate that
/// errs wide (sans-serif, no font metrics at hand), round lengths for scale bars and ticks, and a
/// legend that measures itself before it is placed.
#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "report/xml_text.h"

namespace guardspeed {

inline std::string svg_num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// `v` printed with the printf format `format`, rounded up (glibc honours the rounding mode): a
/// proved speed never shows below its bound.
inline std::string format_up(const char* format, double v) {
  char buf[64];
  const int mode = std::fegetround();
  std::fesetround(FE_UPWARD);
  std::snprintf(buf, sizeof buf, format, v);
  std::fesetround(mode);
  return buf;
}

/// Width in px of `text` at `font_px`, an over-estimate for the common sans-serif faces
/// (DejaVu Sans is the widest of them): per-character advances in em, bold 10% wider.
inline double text_width(const std::string& text, double font_px, bool bold = false) {
  double em = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {  // one UTF-8 character: count its lead byte only
      if ((c & 0xC0) == 0xC0) em += 0.72;
    } else if (c == ' ') em += 0.34;
    else if (c == 'i' || c == 'l' || c == 'j' || c == '.' || c == ',' || c == ':' || c == ';' || c == '\'' ||
             c == '|' || c == '!')
      em += 0.34;
    else if (c == 'm' || c == 'w' || c == 'M' || c == 'W' || c == '@' || c == '%') em += 1.0;
    else if (c >= 'A' && c <= 'Z') em += 0.78;
    else if (c == '(' || c == ')' || c == '[' || c == ']' || c == '/' || c == 'f' || c == 't' || c == 'r')
      em += 0.46;
    else em += 0.66;  // lower case, digits, operators
  }
  return em * font_px * (bold ? 1.1 : 1.0);
}

/// The largest 1, 2 or 5 times a power of ten that is at most `limit` (> 0).
inline double round_length_below(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit) return m * p;
  return p / 2;
}

/// A length as text without trailing zeros ("0.05", "200", "1e+06").
inline std::string length_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// A legend: a bold title, lines of facts, entries (a swatch drawn in a 26 x 14 box, then its
/// label) and an optional scale bar, measured before it is drawn so the picture can make room.
class SvgLegend {
 public:
  static constexpr double kFont = 12, kLine = 16, kEntry = 20, kPad = 10;

  void title(const std::string& t) { title_ = t; }
  void fact(const std::string& line) {
    if (!line.empty()) facts_.push_back(line);
  }
  void entry(const std::string& swatch, const std::string& label) { entries_.push_back({swatch, label}); }
  /// A bar `px` long standing for `length` plan units, labelled with `unit`.
  void scale_bar(double px, double length, const std::string& unit) {
    bar_px_ = px;
    bar_label_ = length_text(length) + " " + unit;
  }

  double width() const {
    double w = text_width(title_, kFont, true);
    for (const std::string& f : facts_) w = std::max(w, text_width(f, kFont));
    for (const auto& e : entries_) w = std::max(w, 26 + text_width(e.second, kFont));
    if (bar_px_ > 0) w = std::max(w, bar_px_ + 8 + text_width(bar_label_, kFont));
    return w + 2 * kPad;
  }
  double height() const {
    return kPad + 18 + kLine * facts_.size() + 8 + kEntry * entries_.size() + (bar_px_ > 0 ? 34 : 0) + kPad;
  }

  /// Draws the legend with its top left corner at (x, y).
  void draw(std::ostream& out, double x, double y) const {
    const double lx = x + kPad;
    double ly = y + kPad + kFont;
    out << "<g id=\"legend\" font-size=\"" << kFont << "\">\n";
    out << "<text x=\"" << svg_num(lx) << "\" y=\"" << svg_num(ly) << "\" font-weight=\"bold\">" << xml_escape(title_)
        << "</text>\n";
    ly += 18;
    for (const std::string& line : facts_) {
      out << "<text x=\"" << svg_num(lx) << "\" y=\"" << svg_num(ly) << "\">" << xml_escape(line) << "</text>\n";
      ly += kLine;
    }
    ly += 8;
    for (const auto& [swatch, label] : entries_) {
      out << "<g transform=\"translate(" << svg_num(lx) << "," << svg_num(ly) << ")\">" << swatch
          << "<text x=\"26\" y=\"5\">" << xml_escape(label) << "</text></g>\n";
      ly += kEntry;
    }
    if (bar_px_ > 0) {
      ly += 10;
      out << "<g id=\"scale-bar\" transform=\"translate(" << svg_num(lx) << "," << svg_num(ly) << ")\">"
          << "<path d=\"M0,-5 V0 H" << svg_num(bar_px_) << " V-5\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"/>"
          << "<text x=\"" << svg_num(bar_px_ + 8) << "\" y=\"2\">" << xml_escape(bar_label_) << "</text></g>\n";
    }
    out << "</g>\n";
  }

 private:
  std::string title_;
  std::vector<std::string> facts_;
  std::vector<std::pair<std::string, std::string>> entries_;
  double bar_px_ = 0;
  std::string bar_label_;
};

/// The unit a scale bar names: the plan's (--units), or "units" when none was stated.
inline std::string unit_label(const std::string& units) { return units.empty() ? "units" : units; }

}  // namespace guardspeed
