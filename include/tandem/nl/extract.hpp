// SPDX-License-Identifier: MIT
#pragma once
/// \file Finding the formula in a chatty model answer: code fences, `Logical Command for
/// AI: "..."`, JSON `{"ltl": "..."}`, labelled lines ("LTL: ..."), or the bare text.
///
/// `formula_candidates(answer)` lists the texts that may be the formula, most likely first,
/// without duplicates; the caller parses them in order (infix, then LBT prefix) and keeps
/// the first that parses and uses only the allowed propositions. Extraction never parses,
/// so it needs no grammar.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/detail/text.hpp>

namespace tandem::nl {

/// The texts in `answer` that may be the formula, most likely first, no duplicates.
std::vector<std::string> formula_candidates(std::string_view answer);

/// `text` without surrounding blanks, matching quotes or backticks, and a final `.`/`,`/`;`.
std::string clean_candidate(std::string_view text);

// Implementation

namespace detail::extract {

using text::ends_with;
using text::ifind;
using text::lines_of;
using text::lower_ascii;
using text::starts_with;
using text::trim;

/// Strips one pair of matching quotes (" ' ` and the curly “ ” ‘ ’) around `s`.
inline std::string_view strip_quotes(std::string_view s) {
  struct Pair {
    std::string_view open, close;
  };
  static constexpr Pair pairs[] = {{"\"", "\""},
                                   {"'", "'"},
                                   {"`", "`"},
                                   {"\xE2\x80\x9C", "\xE2\x80\x9D"},
                                   {"\xE2\x80\x98", "\xE2\x80\x99"}};
  for (const auto& p : pairs) {
    if (s.size() >= p.open.size() + p.close.size() + 1 && starts_with(s, p.open) &&
        ends_with(s, p.close)) {
      std::string_view inner = s.substr(p.open.size(), s.size() - p.open.size() - p.close.size());
      // `"desk a" & F b` starts and ends with a quote but is not one quoted string.
      if (p.open == "\"" && inner.find('"') != std::string_view::npos) continue;
      return trim(inner);
    }
  }
  return s;
}

/// The text of a JSON string literal starting at `s[pos] == '"'`, unescaped (\uXXXX
/// escapes are written as UTF-8); `end` receives the index after the closing quote.
inline bool json_string_at(std::string_view s, std::size_t pos, std::string& out,
                           std::size_t& end) {
  if (pos >= s.size() || s[pos] != '"') return false;
  out.clear();
  for (std::size_t i = pos + 1; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"') {
      end = i + 1;
      return true;
    }
    if (c != '\\') {
      out += c;
      continue;
    }
    if (++i >= s.size()) return false;
    switch (s[i]) {
      case 'n':
        out += '\n';
        break;
      case 't':
        out += '\t';
        break;
      case 'r':
        out += '\r';
        break;
      case 'b':
      case 'f':
        break;
      case 'u': {
        if (i + 4 >= s.size()) return false;
        unsigned cp = 0;
        for (std::size_t k = 1; k <= 4; ++k) {
          const char h = s[i + k];
          cp <<= 4;
          if (h >= '0' && h <= '9') {
            cp |= static_cast<unsigned>(h - '0');
          } else if (h >= 'a' && h <= 'f') {
            cp |= static_cast<unsigned>(h - 'a' + 10);
          } else if (h >= 'A' && h <= 'F') {
            cp |= static_cast<unsigned>(h - 'A' + 10);
          } else {
            return false;
          }
        }
        i += 4;
        if (cp < 0x80) {
          out += static_cast<char>(cp);
        } else if (cp < 0x800) {
          out += static_cast<char>(0xC0 | (cp >> 6));
          out += static_cast<char>(0x80 | (cp & 0x3F));
        } else {
          out += static_cast<char>(0xE0 | (cp >> 12));
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (cp & 0x3F));
        }
        break;
      }
      default:
        out += s[i];  // \" \\ \/
    }
  }
  return false;
}

/// Does `s` look like a formula rather than prose (an operator sign or a temporal letter)?
inline bool looks_like_formula(std::string_view s) {
  if (s.find_first_of("&|!~()") != std::string_view::npos) return true;
  if (s.find("\xC2\xAC") != std::string_view::npos) return true;  // ¬
  if (s.find("\xE2\x88") != std::string_view::npos) return true;  // ∧ ∨ and friends
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c != 'F' && c != 'G' && c != 'X' && c != 'U' && c != 'W' && c != 'R') continue;
    const bool left_ok = i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]));
    const bool right_ok = i + 1 == s.size() || !std::isalpha(static_cast<unsigned char>(s[i + 1]));
    if (left_ok && right_ok) return true;
  }
  return false;
}

class CandidateList {
 public:
  void add(std::string_view text) {
    std::string c = clean_candidate(text);
    if (c.empty()) return;
    if (std::find(items_.begin(), items_.end(), c) == items_.end()) items_.push_back(std::move(c));
  }
  std::vector<std::string> take() { return std::move(items_); }

 private:
  std::vector<std::string> items_;
};

inline void add_marked(std::string_view answer, CandidateList& out) {
  // `Logical Command for AI: "e & g"` (the paper's appendix B) and similar markers.
  static constexpr std::string_view markers[] = {"logical command for ai:", "logical command:"};
  for (std::string_view marker : markers) {
    std::size_t pos = 0;
    while ((pos = ifind(answer, marker, pos)) != std::string_view::npos) {
      pos += marker.size();
      std::string_view rest = answer.substr(pos);
      rest = rest.substr(0, rest.find('\n'));
      rest = trim(rest);
      // Quoted: from the first quote to the last quote of the line.
      static constexpr std::string_view opens[] = {"\"", "\xE2\x80\x9C", "'", "`"};
      static constexpr std::string_view closes[] = {"\"", "\xE2\x80\x9D", "'", "`"};
      bool quoted = false;
      for (std::size_t k = 0; k < 4 && !quoted; ++k) {
        if (!starts_with(rest, opens[k])) continue;
        const auto close = rest.rfind(closes[k]);
        if (close != std::string_view::npos && close >= opens[k].size()) {
          out.add(rest.substr(opens[k].size(), close - opens[k].size()));
          quoted = true;
        }
      }
      if (!quoted) out.add(rest);
    }
  }
}

inline void add_json(std::string_view answer, CandidateList& out) {
  static constexpr std::string_view keys[] = {"\"ltl\"", "\"formula\"", "\"ltl_formula\"",
                                              "\"answer\"", "\"preference\""};
  for (std::string_view key : keys) {
    std::size_t pos = 0;
    while ((pos = ifind(answer, key, pos)) != std::string_view::npos) {
      std::size_t i = pos + key.size();
      pos = i;
      while (i < answer.size() && std::isspace(static_cast<unsigned char>(answer[i]))) ++i;
      if (i >= answer.size() || answer[i] != ':') continue;
      ++i;
      while (i < answer.size() && std::isspace(static_cast<unsigned char>(answer[i]))) ++i;
      std::string value;
      std::size_t end = 0;
      if (json_string_at(answer, i, value, end)) out.add(value);
    }
  }
}

inline void add_fenced(std::string_view answer, CandidateList& out) {
  std::size_t pos = 0;
  while ((pos = answer.find("```", pos)) != std::string_view::npos) {
    std::size_t body = pos + 3;
    const auto close = answer.find("```", body);
    if (close == std::string_view::npos) break;
    std::string_view inside = answer.substr(body, close - body);
    pos = close + 3;
    // An info string (```ltl) runs to the end of the first line.
    const auto nl = inside.find('\n');
    if (nl != std::string_view::npos) {
      std::string_view info = trim(inside.substr(0, nl));
      if (info.find_first_of(" &|!()") == std::string_view::npos) inside = inside.substr(nl + 1);
    }
    inside = trim(inside);
    if (inside.find('\n') == std::string_view::npos) {
      out.add(inside);
      continue;
    }
    for (std::string_view line : lines_of(inside))
      if (looks_like_formula(line)) out.add(line);
    out.add(inside);
  }
  // Inline code: `F (a & F b)`.
  pos = 0;
  while ((pos = answer.find('`', pos)) != std::string_view::npos) {
    if (answer.substr(pos, 3) == "```") {
      const auto close = answer.find("```", pos + 3);
      if (close == std::string_view::npos) break;
      pos = close + 3;
      continue;
    }
    const auto close = answer.find('`', pos + 1);
    if (close == std::string_view::npos) break;
    std::string_view inside = answer.substr(pos + 1, close - pos - 1);
    if (inside.find('\n') == std::string_view::npos) out.add(inside);
    pos = close + 1;
  }
}

inline void add_labelled(std::string_view answer, CandidateList& out) {
  static constexpr std::string_view labels[] = {
      "ltl formula", "ltl", "formula", "answer", "output", "translation", "result", "final answer"};
  for (std::string_view line : lines_of(answer)) {
    std::string_view t = trim(line);
    // Markdown decoration: "**LTL:** F a", "- Formula: ...".
    while (!t.empty() && (t.front() == '*' || t.front() == '-' || t.front() == '#'))
      t = trim(t.substr(1));
    for (std::string_view label : labels) {
      if (lower_ascii(t.substr(0, label.size())) != label) continue;
      std::string_view rest = t.substr(label.size());
      while (!rest.empty() && (rest.front() == '*' || rest.front() == ' ')) rest.remove_prefix(1);
      if (rest.empty() || (rest.front() != ':' && rest.front() != '=')) continue;
      rest.remove_prefix(1);
      while (!rest.empty() && (rest.front() == '*' || rest.front() == ' ')) rest.remove_prefix(1);
      out.add(rest);
      break;
    }
  }
}

}  // namespace detail::extract

inline std::string clean_candidate(std::string_view text) {
  std::string_view s = detail::extract::trim(text);
  for (int round = 0; round < 3; ++round) {
    const std::string_view before = s;
    s = detail::extract::trim(detail::extract::strip_quotes(s));
    if (!s.empty() && (s.back() == '.' || s.back() == ',' || s.back() == ';')) {
      s.remove_suffix(1);
      s = detail::extract::trim(s);
    }
    if (detail::extract::starts_with(s, "$") && detail::extract::ends_with(s, "$") && s.size() > 2)
      s = detail::extract::trim(s.substr(1, s.size() - 2));
    if (s == before) break;
  }
  return std::string(s);
}

inline std::vector<std::string> formula_candidates(std::string_view answer) {
  detail::extract::CandidateList out;
  detail::extract::add_marked(answer, out);
  detail::extract::add_json(answer, out);
  detail::extract::add_fenced(answer, out);
  detail::extract::add_labelled(answer, out);
  const std::string_view whole = detail::extract::trim(answer);
  if (whole.find('\n') == std::string_view::npos) {
    out.add(whole);
  } else {
    // Prose around the formula: lines that look like formulas first, then the rest.
    const auto lines = detail::extract::lines_of(whole);
    for (std::string_view line : lines)
      if (detail::extract::looks_like_formula(line)) out.add(line);
    for (std::string_view line : lines) out.add(line);
  }
  return out.take();
}

}  // namespace tandem::nl
