#pragma once
// Escaping text for XML and HTML (the SVG metadata of the plots, report.html); private.

#include <string>
#include <string_view>

namespace shipman {

/// `s` with & < > " replaced by their entities.
inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace shipman
