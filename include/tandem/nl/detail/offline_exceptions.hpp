// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline command grammar's exceptions: "visit every place except a", "all of them
/// apart from b", "everywhere but c".
///
/// An exception (`Sym::except`: "except", "apart from", "other than", "every place but")
/// after a quantifier over places (`Sym::each`, with or without a place noun) leaves the
/// exception's places out: the quantifier and its exception become the list of the other
/// places, read as the verb's object ("visit b and c and d"). The places quantified over are
/// the vocabulary's places when the quantifier names a place noun ("every place", "all the
/// locations"), else the places named before it ("go to a, b and c, all of them except b"),
/// else the vocabulary's. An exception that follows no quantifier ("go to a other than b"), an
/// exception that is not one of the places, or one that leaves none is refused with a
/// `TranslationError` naming the word and its column: read as filler, it would be visited.
/// An exception word before no place ("b never occurs other than right after a") is left to
/// the readers of reactions.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/translator.hpp>

namespace tandem::nl::detail {

/// Rewrites each exception over a quantifier in `items` (see the file comment); `places` are
/// the vocabulary's places, in its order.
inline void resolve_exceptions(std::vector<Item>& items, const std::vector<std::string>& places,
                               std::string_view text) {
  auto refuse = [&text](const Item& at, const std::string& why) {
    throw TranslationError(std::string(text), "\"" + at.text + "\" (column " +
                                                  std::to_string(at.column) + "): " + why);
  };
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].sym != Sym::except) continue;
    // The places excepted: a list of propositions (with articles and place nouns).
    std::vector<std::string> excepted;
    std::size_t end = k + 1;
    for (std::size_t j = k + 1; j < items.size(); ++j) {
      const Sym s = items[j].sym;
      if (s == Sym::article || s == Sym::place_noun) continue;
      if (s == Sym::prop) {
        excepted.push_back(items[j].prop);
        end = j + 1;
        continue;
      }
      if ((s == Sym::and_ || s == Sym::or_ || s == Sym::comma) && !excepted.empty() &&
          j + 1 < items.size() &&
          (items[j + 1].sym == Sym::prop || items[j + 1].sym == Sym::article ||
           items[j + 1].sym == Sym::place_noun))
        continue;
      break;
    }
    if (excepted.empty()) {
      // "b never occurs other than right after a": no place excepted here. Of a phrase that
      // joined a noun and "but" ("every place but", one column), the "but" is a conjunction.
      const bool joined = k > 0 && items[k - 1].column == items[k].column;
      items[k].sym = joined ? Sym::but_ : Sym::filler;
      continue;
    }
    // The quantifier before it: "every place", "all of the locations", "all of them".
    std::size_t q = k;
    if (q > 0 && items[q - 1].sym == Sym::comma) --q;  // "all of them, except b"
    bool noun = false;
    while (q > 0 && (items[q - 1].sym == Sym::article || items[q - 1].sym == Sym::place_noun ||
                     items[q - 1].sym == Sym::prep || items[q - 1].sym == Sym::pronoun)) {
      noun = noun || items[q - 1].sym == Sym::place_noun;
      --q;
    }
    // A place noun of the same phrase ("everywhere except": each, place noun, except).
    for (std::size_t j = q; j < k; ++j) noun = noun || items[j].sym == Sym::place_noun;
    if (q == 0 || items[q - 1].sym != Sym::each)
      refuse(items[k],
             "an exception is read only after \"every place\" or \"all of them\"; name the "
             "places that are meant instead");
    --q;
    std::vector<std::string> domain;
    if (!noun)
      for (std::size_t j = 0; j < q; ++j)
        if (items[j].sym == Sym::prop &&
            std::find(domain.begin(), domain.end(), items[j].prop) == domain.end())
          domain.push_back(items[j].prop);
    const bool named_before = !domain.empty();
    if (!named_before) domain = places;
    // "every room except room 2" in a vocabulary of rooms and other places: the noun names
    // some of the places only, which these constructions do not tell apart.
    for (std::size_t j = q; j < k && !named_before; ++j) {
      if (items[j].sym != Sym::place_noun) continue;
      std::string noun_word = items[j].text;
      if (noun_word.size() > 1 && noun_word.back() == 's') noun_word.pop_back();
      for (const auto& p : places) {
        const std::vector<std::string> words = name_words(p);
        if (!words.empty() && words.front() == noun_word)
          refuse(items[j], "names some of the places only; name the places that are meant");
      }
    }
    // A quantifier over a tour of the sentences before, in a constraint on it ("go to d, then
    // c, then h. Visit each one (except h) only one time before the next"): the constraint's
    // readers read it whole (the exception left as before).
    if (named_before) {
      std::size_t from = q, to = k;
      while (from > 0 && items[from - 1].sym != Sym::stop) --from;
      while (to < items.size() && items[to].sym != Sym::stop) ++to;
      const bool earlier = std::none_of(items.begin() + static_cast<std::ptrdiff_t>(from),
                                        items.begin() + static_cast<std::ptrdiff_t>(q),
                                        [](const Item& i) { return i.sym == Sym::prop; });
      const bool constraint = std::any_of(
          items.begin() + static_cast<std::ptrdiff_t>(from),
          items.begin() + static_cast<std::ptrdiff_t>(to), [](const Item& i) {
            const Sym s = i.sym;
            return s == Sym::number || s == Sym::times || s == Sym::only || s == Sym::at_least ||
                   s == Sym::at_most || s == Sym::exactly || s == Sym::more_than ||
                   s == Sym::fewer_than || s == Sym::revisit || s == Sym::before ||
                   s == Sym::until || s == Sym::first || s == Sym::in_order;
          });
      if (earlier && constraint) {
        items[k].sym = Sym::filler;
        continue;
      }
    }
    if (domain.empty()) refuse(items[q], "the quantifier names no places to leave some out of");
    for (const auto& x : excepted)
      if (std::find(domain.begin(), domain.end(), x) == domain.end())
        refuse(items[k], "the exception " + x + " is not one of the places quantified over");
    // An exception mentioned before in the same sentence ("go to a and b, all of them but b")
    // contradicts the list it is taken from.
    for (std::size_t j = q; j-- > 0 && items[j].sym != Sym::stop;)
      if (items[j].sym == Sym::prop &&
          std::find(excepted.begin(), excepted.end(), items[j].prop) != excepted.end())
        refuse(items[k], "the exception " + items[j].prop + " is also asked for before it");
    std::vector<Item> rest;
    for (const auto& p : domain) {
      if (std::find(excepted.begin(), excepted.end(), p) != excepted.end()) continue;
      if (!rest.empty()) rest.push_back({Sym::and_, "", 0, "and", items[q].column});
      rest.push_back({Sym::prop, p, 0, p, items[q].column});
    }
    if (rest.empty()) refuse(items[k], "the exceptions leave no place");
    // The vocabulary's places have no order of mention: in a sentence of order ("visit
    // every place except a, then a"), read as a list they would be a tour. (The places named
    // before keep the order they were named in.)
    if (rest.size() > 1 && !named_before) {
      std::size_t from = q;
      while (from > 0 && items[from - 1].sym != Sym::stop) --from;
      for (std::size_t j = from; j < items.size() && items[j].sym != Sym::stop; ++j) {
        const Sym s = items[j].sym;
        if (s == Sym::then || s == Sym::before || s == Sym::after || s == Sym::in_order ||
            s == Sym::first || s == Sym::preceded)
          refuse(items[j],
                 "the places of a quantifier with an exception have no order; say "
                 "the order of the visits in other words");
      }
    }
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(q),
                items.begin() + static_cast<std::ptrdiff_t>(end));
    items.insert(items.begin() + static_cast<std::ptrdiff_t>(q), rest.begin(), rest.end());
    k = q + rest.size() - 1;
  }
}

}  // namespace tandem::nl::detail
