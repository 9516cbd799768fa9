// SPDX-License-Identifier: MIT
#pragma once
/// \file The words `nl::explain` reads a formula with: each vocabulary entry as a noun
/// phrase ("the kitchen", "room 1", "desk A"), as a goal ("vacuum room 1", "do the dishes",
/// "pick up the book"), as what "never" forbids and as a condition, and the lists and counts
/// the clauses join them with ("a, b and c", "twice").

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::detail::explain {

/// The words of the vocabulary's entries, as the clauses use them.
class Words {
 public:
  explicit Words(const Vocabulary& v) : v_(v) {}

  /// The place of `name` in the vocabulary (its size for a name it does not have).
  std::size_t position(std::string_view name) const {
    const auto& es = v_.entries();
    for (std::size_t i = 0; i < es.size(); ++i)
      if (es[i].name == name) return i;
    return es.size();
  }

  EntryKind kind(std::string_view name) const {
    const VocabularyEntry* e = v_.find(name);
    return e != nullptr ? e->kind : EntryKind::place;
  }
  /// A place or object as a noun phrase: "the kitchen", "room 1", "desk A", "the book".
  std::string noun(std::string_view name) const {
    const VocabularyEntry* e = v_.find(name);
    std::vector<std::string> w =
        split(e != nullptr && !e->phrases.empty() ? std::string_view(e->phrases.front())
                                                  : std::string_view(name_text(name)));
    if (w.empty()) return std::string(name);
    const std::string& last = w.back();
    const bool numbered = std::all_of(last.begin(), last.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) != 0;
    });
    const bool lettered = last.size() == 1 && std::isalpha(static_cast<unsigned char>(last[0]));
    if (lettered && w.size() > 1)
      last_upper(w);
    else if (!numbered && !lettered && w.front() != "the" && w.front() != "my")
      w.insert(w.begin(), "the");
    return join(w);
  }
  /// What doing the entry is, as an imperative: "go to room 1", "vacuum room 1", "do the
  /// dishes", "pick up the book".
  std::string goal(std::string_view name) const {
    switch (kind(name)) {
      case EntryKind::place:
        return "go to " + noun(name);
      case EntryKind::object:
        return "pick up " + noun(name);
      case EntryKind::task:
        break;
    }
    const VocabularyEntry* e = v_.find(name);
    if (!e->verb.empty() && !e->place.empty()) return e->verb + " " + noun(e->place);
    // A task named by its thing: its first phrase that is a verb done to "the" thing
    // ("do the dishes", "take out the trash", "water the plants").
    for (const std::string& p : e->phrases) {
      const auto w = split(p);
      if (w.size() >= 3 && w[0] != "the" && std::find(w.begin(), w.end(), "of") == w.end() &&
          (w[1] == "the" || w[2] == "the"))
        return p;
    }
    if (!e->phrases.empty()) return e->phrases.front();
    return "do " + name_text(name);
  }
  /// A task of a preference: its goal, or "do a" for a name that is no task entry.
  std::string task(std::string_view name) const {
    return kind(name) == EntryKind::task ? goal(name) : "do " + noun(name);
  }
  /// What "never" forbids: "enter the kitchen", "vacuum room 1", "pick up the book".
  std::string entering(std::string_view name) const {
    return kind(name) == EntryKind::place ? "enter " + noun(name) : goal(name);
  }
  /// A condition: "you are in the kitchen", "you vacuum room 1", "you pick up the book".
  std::string condition(std::string_view name, bool negated = false) const {
    if (kind(name) == EntryKind::place)
      return std::string(negated ? "you are not in " : "you are in ") + noun(name);
    return (negated ? "you do not " : "you ") + goal(name);
  }

  static std::string name_text(std::string_view name) {
    std::string out;
    char prev = 0;
    for (char c : name) {
      const bool digit = std::isdigit(static_cast<unsigned char>(c)) != 0;
      if (c == '_' || c == '-' || c == '.') {
        c = ' ';
      } else if (prev != 0 && prev != ' ' &&
                 digit != (std::isdigit(static_cast<unsigned char>(prev)) != 0)) {
        out += ' ';
      }
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      prev = c;
    }
    return out;
  }

 private:
  static std::vector<std::string> split(std::string_view s) {
    std::vector<std::string> w;
    std::string cur;
    for (char c : s) {
      if (c == ' ') {
        if (!cur.empty()) w.push_back(std::move(cur));
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) w.push_back(std::move(cur));
    return w;
  }
  static void last_upper(std::vector<std::string>& w) {
    w.back()[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(w.back()[0])));
  }
  static std::string join(const std::vector<std::string>& w) {
    std::string s;
    for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
    return s;
  }

  const Vocabulary& v_;
};

/// "a", "a and b", "a, b and c".
inline std::string list(const std::vector<std::string>& items, std::string_view last = "and") {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i != 0) s += i + 1 == items.size() ? " " + std::string(last) + " " : ", ";
    s += items[i];
  }
  return s;
}

inline std::string times(int n) {
  if (n == 1) return "once";
  if (n == 2) return "twice";
  return std::to_string(n) + " times";
}

}  // namespace tandem::nl::detail::explain
