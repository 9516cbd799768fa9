// SPDX-License-Identifier: MIT
#pragma once
/// \file Text for XML and HTML (the SVG drawings and the demo's page): `<`, `>`, `&` and both
/// quotes become entities, so a name can stand in an element or in either kind of attribute.

#include <string>

namespace tandem::grid {

inline std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace tandem::grid
