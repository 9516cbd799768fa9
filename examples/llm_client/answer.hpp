// SPDX-License-Identifier: MIT
#pragma once
/// \file What an OpenAI-compatible server's answer says, read without trusting it: the
/// text of the first choice, the model, the server's own message in an error body, a
/// `Retry-After` of whole seconds, and whether bytes are UTF-8 (`OpenAiClient` reads its
/// answers with these).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <boost/json.hpp>
#include <boost/system/error_code.hpp>

namespace tandem::llm_client::detail {

namespace json = boost::json;

inline bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1;
      cp = c & 0x1FU;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      cp = c & 0x0FU;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      cp = c & 0x07U;
    } else {
      return false;
    }
    if (i + n >= s.size()) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3FU);
    }
    if ((n == 1 && cp < 0x80) || (n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000) ||
        cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += n + 1;
  }
  return true;
}

inline std::string shorten(std::string_view s, std::size_t max = 300) {
  std::string out(s.substr(0, max));
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.size() > max) out += "...";
  return out;
}

/// The server's message in an error body: `{"error": {"message": ...}}`,
/// `{"error": "..."}`, `{"message": ...}`, `{"detail": ...}`, else the body itself.
inline std::string server_message(std::string_view body) {
  boost::system::error_code ec;
  json::value v = json::parse(body, ec);
  if (!ec && v.is_object()) {
    const auto& o = v.as_object();
    auto text_of = [](const json::value& x) -> std::optional<std::string> {
      if (x.is_string()) return std::string(x.as_string());
      if (x.is_object()) {
        if (const auto* m = x.as_object().if_contains("message"); m && m->is_string())
          return std::string(m->as_string());
      }
      return std::nullopt;
    };
    for (const char* key : {"error", "message", "detail"})
      if (const auto* e = o.if_contains(key))
        if (auto t = text_of(*e)) return *t;
  }
  return shorten(body);
}

inline std::optional<std::chrono::milliseconds> parse_retry_after(std::string_view value) {
  while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
  while (!value.empty() && value.back() == ' ') value.remove_suffix(1);
  if (value.empty() || value.size() > 9) return std::nullopt;
  long long seconds = 0;
  for (char c : value) {
    if (c < '0' || c > '9') return std::nullopt;  // an HTTP date: use the backoff
    seconds = seconds * 10 + (c - '0');
  }
  return std::chrono::milliseconds(seconds * 1000);
}

/// The text of `choices[0]` of a parsed answer (`message.content`, or `delta.content` in a
/// stream chunk); appends to `text`, sets `finish` when the server gave a reason.
/// Returns false when there is no choice.
inline bool read_choice(const json::object& o, const char* part, std::string& text,
                        std::string& finish, bool& saw_content) {
  const auto* choices = o.if_contains("choices");
  if (choices == nullptr || !choices->is_array() || choices->as_array().empty()) return false;
  const auto& c0 = choices->as_array().front();
  if (!c0.is_object()) return false;
  const auto& choice = c0.as_object();
  if (const auto* m = choice.if_contains(part); m && m->is_object()) {
    if (const auto* content = m->as_object().if_contains("content");
        content && content->is_string()) {
      text.append(content->as_string().data(), content->as_string().size());
      saw_content = true;
    }
  } else if (const auto* t = choice.if_contains("text"); t && t->is_string()) {
    text.append(t->as_string().data(), t->as_string().size());  // a completions-style server
    saw_content = true;
  }
  if (const auto* f = choice.if_contains("finish_reason"); f && f->is_string())
    finish = std::string(f->as_string());
  return true;
}

inline std::string model_of(const json::object& o) {
  if (const auto* m = o.if_contains("model"); m && m->is_string())
    return std::string(m->as_string());
  return {};
}

}  // namespace tandem::llm_client::detail
