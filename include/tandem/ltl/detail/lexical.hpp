// SPDX-License-Identifier: MIT
#pragma once
/// \file The character classes of the formula syntax, shared by the parser and the printer
/// (internal), so that what the printer writes bare is exactly what the parser reads back.

#include <cstddef>
#include <string_view>

namespace tandem::ltl::detail {

/// A proposition starts with `[a-zA-Z_.]` ...
constexpr bool is_ident_start(char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.';
}
constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
/// ... and goes on with `[a-zA-Z0-9_.]`.
constexpr bool is_ident_char(char c) noexcept { return is_ident_start(c) || is_digit(c); }

/// ASCII case-insensitive equality with a lower-case `b`.
constexpr bool iequals(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (x != b[i]) return false;
  }
  return true;
}

}  // namespace tandem::ltl::detail
