// SPDX-License-Identifier: MIT
#pragma once
/// \file An incremental reader of server-sent events (the `text/event-stream` format that
/// OpenAI-compatible servers stream chat completions in).
///
/// Bytes come in as the network delivers them: a line may be split across reads, and a
/// `\r\n` may be split between its two characters. Lines end with `\n`, `\r\n` or `\r`;
/// `data:` lines accumulate (joined with `\n`) until a blank line ends the event; lines that
/// start with `:` are comments (keep-alive pings); other fields (`event:`, `id:`,
/// `retry:`) are ignored.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

namespace tandem::llm_client {

class SseParser {
 public:
  /// Reads `bytes`; calls `on_event(std::string_view data)` for every completed event.
  template <class OnEvent>
  void feed(std::string_view bytes, OnEvent&& on_event) {
    for (char c : bytes) {
      if (after_cr_ && c == '\n') {  // the second half of a "\r\n"
        after_cr_ = false;
        continue;
      }
      after_cr_ = false;
      if (c == '\r' || c == '\n') {
        after_cr_ = c == '\r';
        line_done(on_event);
        continue;
      }
      line_ += c;
    }
  }

  /// The stream ended: completes a last event that had no blank line after it.
  template <class OnEvent>
  void finish(OnEvent&& on_event) {
    if (!line_.empty()) line_done(on_event);
    dispatch(on_event);
  }

  /// Bytes of the line being read (not yet ended).
  std::size_t pending() const noexcept { return line_.size(); }

 private:
  template <class OnEvent>
  void line_done(OnEvent& on_event) {
    std::string line;
    line.swap(line_);
    if (line.empty()) {
      dispatch(on_event);
      return;
    }
    if (line.front() == ':') return;  // a comment: keep-alive ping
    const auto colon = line.find(':');
    std::string_view field = std::string_view(line).substr(0, colon);
    std::string_view value;
    if (colon != std::string::npos) {
      value = std::string_view(line).substr(colon + 1);
      if (!value.empty() && value.front() == ' ') value.remove_prefix(1);
    }
    if (field != "data") return;
    if (has_data_) data_ += '\n';
    data_.append(value);
    has_data_ = true;
  }

  template <class OnEvent>
  void dispatch(OnEvent& on_event) {
    if (!has_data_) return;
    std::string data;
    data.swap(data_);
    has_data_ = false;
    on_event(std::string_view(data));
  }

  std::string line_;
  std::string data_;
  bool has_data_ = false;
  bool after_cr_ = false;
};

}  // namespace tandem::llm_client
