// SPDX-License-Identifier: MIT
#pragma once
/// \file A fill-in HTML page: `{{name}}` is replaced by a value escaped for HTML text and
/// attribute values, `{{{name}}}` by markup the program built itself (an SVG picture, a table
/// made of filled-in rows). Text from outside (sentences, formulas, names) can only go in
/// through an escaped slot. A slot with no value, or a value with no slot, is a programming
/// error (std::logic_error), so a misspelt slot cannot leave a page half filled.

#include <cstddef>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "grid_world/tandem_grid/xml_text.hpp"

namespace tandem::cli {

class HtmlTemplate {
 public:
  explicit HtmlTemplate(std::string_view page) : page_(page) {}

  /// Text, escaped where it is put.
  HtmlTemplate& text(const std::string& slot, const std::string& value) {
    values_[slot] = {value, false};
    return *this;
  }
  /// Markup the program built (already escaped where it holds text).
  HtmlTemplate& markup(const std::string& slot, std::string value) {
    values_[slot] = {std::move(value), true};
    return *this;
  }

  [[nodiscard]] std::string render() const {
    std::string out;
    std::set<std::string> used;
    std::size_t i = 0;
    while (i < page_.size()) {
      const std::size_t open = page_.find("{{", i);
      if (open == std::string_view::npos) {
        out.append(page_.substr(i));
        break;
      }
      out.append(page_.substr(i, open - i));
      const bool raw = page_.compare(open, 3, "{{{") == 0;
      const std::string_view close_mark = raw ? "}}}" : "}}";
      const std::size_t name_at = open + (raw ? 3 : 2);
      const std::size_t close = page_.find(close_mark, name_at);
      if (close == std::string_view::npos)
        throw std::logic_error("html template: a slot opened at " + std::to_string(open) +
                               " is not closed");
      const std::string name(page_.substr(name_at, close - name_at));
      const auto it = values_.find(name);
      if (it == values_.end())
        throw std::logic_error("html template: no value for {{" + name + "}}");
      if (it->second.markup != raw)
        throw std::logic_error("html template: {{" + name + "}} is " +
                               (raw ? "a markup slot given text" : "a text slot given markup"));
      out += raw ? it->second.value : grid::xml_escape(it->second.value);
      used.insert(name);
      i = close + close_mark.size();
    }
    for (const auto& [name, v] : values_)
      if (used.count(name) == 0)
        throw std::logic_error("html template: a value for {{" + name + "}}, which it has not");
    return out;
  }

 private:
  struct Value {
    std::string value;
    bool markup = false;
  };
  std::string_view page_;
  std::map<std::string, Value> values_;
};

}  // namespace tandem::cli
