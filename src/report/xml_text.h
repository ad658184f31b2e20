#pragma once
/// @file xml_text.h
/// Text made safe inside SVG (XML): markup characters as entities, and the control characters
/// XML 1.0 forbids (a file name can hold them) as '?', so the picture stays well-formed.
#include <string>

namespace guardspeed {

inline std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else if (ch == '"') out += "&quot;";
    else if ((c < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') || c == 0x7f) out += '?';
    else out += ch;
  }
  return out;
}

}  // namespace guardspeed
