// SPDX-License-Identifier: MIT
#pragma once
/// \file What the offline command grammar refuses instead of guessing.
///
/// Words it knows but cannot read are refused with a `TranslationError` that names them and
/// their column, where dropping them would give a formula of another meaning:
/// - a restart or correction ("go to a, no wait, go to b", "or rather", "sorry", "go to room
///   2, no, room 3"): read as filler, both the corrected and the correcting words would be
///   asked for;
/// - a question ("you never go into the hall, do you?"; a request, "could you ...?", is read)
///   and a time or a duration ("for half an hour", "tomorrow");
/// - "not both" and "it must never happen that ...": no construction reads them;
/// - "from then on" after no trigger ("going to a rules out d from then on"): with one ("if
///   you go to c, avoid a from then on") the reactions read it;
/// - "or" together with "and" or "then" over places in one sentence with no prohibition ("go
///   to a and b or c", "go to a, then b or c"): the constructions join every place by one of
///   them.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/translator.hpp>

namespace tandem::nl::detail {

/// Refuses the items the constructions cannot read (see the file comment) and drops the
/// marks of "from then on" said of a trigger.
inline void refuse_unsure(std::vector<Item>& items, std::string_view text) {
  auto refuse = [&text](const Item& at, const std::string& why) {
    throw TranslationError(std::string(text),
                           "\"" + at.text + "\" (column " + std::to_string(at.column) + ") " + why);
  };
  for (const auto& it : items)
    if (it.sym == Sym::unsure)
      refuse(it, "is not read by the offline translator; say the command without it");
  // One sentence at a time.
  std::size_t from = 0;
  while (from < items.size()) {
    std::size_t to = from;
    while (to < items.size() && items[to].sym != Sym::stop) ++to;
    auto in = [&](auto pred) {
      return std::any_of(items.begin() + static_cast<std::ptrdiff_t>(from),
                         items.begin() + static_cast<std::ptrdiff_t>(to), pred);
    };
    for (std::size_t k = from; k < to; ++k) {
      if (items[k].sym != Sym::thereafter) continue;
      const bool trigger = in([&](const Item& i) {
        return (i.sym == Sym::if_ || i.sym == Sym::whenever || i.sym == Sym::once_conj ||
                i.sym == Sym::after || i.sym == Sym::iff) &&
               i.column != items[k].column;
      });
      if (!trigger) refuse(items[k], "is said of no condition (\"if you go to a, ...\")");
    }
    // A question ("you never go into the hall, do you?") is no command; a request is ("could
    // you go to a?", "would one of you ...?").
    if (to < items.size() && items[to].text == "?") {
      // Its first word: "you", "is", "what" ("so, ..." and "and" set aside); a place ("then...
      // b???") or a verb starts no question.
      std::size_t first = from;
      while (first < to) {
        const Sym s = items[first].sym;
        if (s == Sym::comma || s == Sym::and_ || s == Sym::but_) {
          ++first;
        } else if (s == Sym::filler && first + 1 < to && items[first + 1].sym == Sym::comma) {
          first += 2;
        } else {
          break;
        }
      }
      const Sym s = first < to ? items[first].sym : Sym::prop;
      if (s == Sym::you || s == Sym::filler || s == Sym::me || s == Sym::word)
        refuse(items[to], "ends a question, not a command; say what the robots should do");
    }
    // A correction: a negation alone between commas ("go to room 2, no, room 3").
    for (std::size_t k = from + 1; k + 1 < to; ++k)
      if (items[k].sym == Sym::neg && items[k - 1].sym == Sym::comma &&
          items[k + 1].sym == Sym::comma)
        refuse(items[k], "between commas reads as a correction; say the command without it");
    const bool prohibition = in([](const Item& i) {
      return i.sym == Sym::neg || i.sym == Sym::never || i.sym == Sym::avoid;
    });
    // "or" between places, and "and" or "then" between places, in the sentence.
    auto between_places = [&](Sym s) -> const Item* {
      for (std::size_t k = from; k < to; ++k) {
        if (items[k].sym != s) continue;
        bool before = false, after = false;
        for (std::size_t j = k; j-- > from;) before = before || items[j].sym == Sym::prop;
        for (std::size_t j = k + 1; j < to; ++j) after = after || items[j].sym == Sym::prop;
        if (before && after) return &items[k];
      }
      return nullptr;
    };
    if (!prohibition) {
      const Item* o = between_places(Sym::or_);
      if (o != nullptr &&
          (between_places(Sym::and_) != nullptr || between_places(Sym::then) != nullptr))
        refuse(*o,
               "with \"and\" or \"then\" in one sentence is read two ways; say which places "
               "go together");
    }
    from = to + 1;
  }
  std::erase_if(items, [](const Item& i) { return i.sym == Sym::thereafter; });
}

}  // namespace tandem::nl::detail
