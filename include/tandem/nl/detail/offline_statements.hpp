// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline command grammar's passes over a command's items before they are read:
/// "once", "never stop" and free order nouns ("in any order") resolved, and the command
/// split into statements.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/detail/offline_text.hpp>

namespace tandem::nl::detail {

/// True for the symbols that only decorate a phrase.
inline bool is_light(Sym s) {
  return s == Sym::filler || s == Sym::article || s == Sym::modal || s == Sym::you ||
         s == Sym::prep || s == Sym::place_noun || s == Sym::word || s == Sym::pronoun;
}

inline bool starts_clause(Sym s) {
  return s == Sym::neg || s == Sym::never || s == Sym::avoid || s == Sym::always ||
         s == Sym::repeat || s == Sym::stay || s == Sym::leave || s == Sym::modal ||
         s == Sym::you || s == Sym::once_conj || s == Sym::whenever || s == Sym::if_;
}

inline bool is_subordinator(Sym s) {
  return s == Sym::once_conj || s == Sym::whenever || s == Sym::if_ || s == Sym::after ||
         s == Sym::before || s == Sym::until || s == Sym::iff;
}

/// Reads the count word "once": a conjunction ("once you reach a") or a count ("visit a
/// once"); rewrites items in place.
inline void resolve_once(std::vector<Item>& items) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].sym == Sym::number && items[k].text == "only once") {
      // "visit b, but only once a is visited": "only after".
      for (std::size_t j = k + 1; j < items.size(); ++j) {
        if (items[j].sym == Sym::filler) continue;
        if (items[j].sym == Sym::prop || items[j].sym == Sym::you || items[j].sym == Sym::article)
          items[k].sym = Sym::after;
        break;
      }
      continue;
    }
    if (items[k].sym != Sym::number || items[k].text != "once") continue;
    // A count when a count word, only, or a proposition precedes it, or nothing follows.
    std::optional<Sym> prev;
    for (std::size_t j = k; j-- > 0;)
      if (items[j].sym != Sym::filler) {
        prev = items[j].sym;
        break;
      }
    std::optional<Sym> next;
    for (std::size_t j = k + 1; j < items.size(); ++j)
      if (items[j].sym != Sym::filler) {
        next = items[j].sym;
        break;
      }
    const bool count_context =
        prev && (*prev == Sym::only || *prev == Sym::exactly || *prev == Sym::at_least ||
                 *prev == Sym::at_most || *prev == Sym::more_than || *prev == Sym::prop ||
                 *prev == Sym::each || *prev == Sym::fewer_than || *prev == Sym::times);
    const bool ends = !next || *next == Sym::stop || *next == Sym::comma || *next == Sym::and_ ||
                      *next == Sym::then || *next == Sym::but_ || *next == Sym::or_more ||
                      *next == Sym::or_fewer || *next == Sym::before || *next == Sym::after ||
                      *next == Sym::until || *next == Sym::only || *next == Sym::in_order ||
                      *next == Sym::neg || *next == Sym::never || *next == Sym::each;
    const bool clause_follows =
        next && (*next == Sym::you || *next == Sym::visit || *next == Sym::revisit ||
                 *next == Sym::prop || *next == Sym::stay || *next == Sym::article);
    if (clause_follows || !(count_context || ends)) items[k].sym = Sym::once_conj;
  }
}

/// "head to b; on the way, stay out of c", "avoid a on your way to d": in a sentence with a
/// prohibition, "on the way" is a release (`until`: the place gone to, named after it or
/// before); in one without, a new conjunct.
inline void resolve_on_the_way(std::vector<Item>& items) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].sym != Sym::but_ || command_lexicon().route_phrases.count(items[k].text) == 0)
      continue;
    std::size_t from = k, to = k;
    while (from > 0 && items[from - 1].sym != Sym::stop) --from;
    while (to < items.size() && items[to].sym != Sym::stop) ++to;
    const bool prohibition =
        std::any_of(items.begin() + static_cast<std::ptrdiff_t>(from),
                    items.begin() + static_cast<std::ptrdiff_t>(to), [](const Item& i) {
                      return i.sym == Sym::neg || i.sym == Sym::never || i.sym == Sym::avoid;
                    });
    if (prohibition) items[k].sym = Sym::until;
  }
}

/// A subordinate clause that names its place by a pronoun: "go to h, and once you have been
/// there, go to d" (then: the place named before, then d); "visit d if you like, but if you
/// do, avoid c" (the trigger is the place named before).
inline void resolve_pronoun_clauses(std::vector<Item>& items) {
  const Lexicon& lex = command_lexicon();
  auto pro_word = [&lex](const std::string& w) { return lex.back_references.count(w) != 0; };
  std::string last_prop;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].sym == Sym::prop) last_prop = items[k].prop;
    const Sym s = items[k].sym;
    if (last_prop.empty() ||
        (s != Sym::once_conj && s != Sym::after && s != Sym::if_ && s != Sym::whenever))
      continue;
    // The clause: light words up to a pronoun, or up to a comma or the end of a sentence.
    std::size_t end = k + 1;
    std::optional<std::size_t> pronoun;
    bool does = false;
    while (end < items.size() && end <= k + 6) {
      const Item& i = items[end];
      if (i.sym == Sym::comma || i.sym == Sym::stop || i.sym == Sym::prop) break;
      if (!is_light(i.sym) && i.sym != Sym::visit && i.sym != Sym::revisit) break;
      does = does || lex.do_forms.count(i.text) != 0;
      if (pro_word(i.text) && i.sym != Sym::modal) {
        pronoun = end;
        break;
      }
      ++end;
    }
    const bool closed =
        pronoun || (end < items.size() && items[end].sym == Sym::comma && end > k + 1);
    if (!closed) continue;
    const std::size_t last = pronoun ? *pronoun : end - 1;
    // A place must follow the clause (what happens then).
    bool place_after = false;
    for (std::size_t j = last + 1; j < items.size() && items[j].sym != Sym::stop; ++j)
      place_after = place_after || items[j].sym == Sym::prop;
    if (!place_after) continue;
    if (s == Sym::once_conj || s == Sym::after) {
      // Only a clause that starts a clause of its own: "go to b after you have been there"
      // names b's release, not a step.
      std::optional<Sym> prev;
      for (std::size_t j = k; j-- > 0 && !prev;)
        if (!is_light(items[j].sym)) prev = items[j].sym;
      if (prev && *prev != Sym::comma && *prev != Sym::and_ && *prev != Sym::stop) continue;
      if (!pronoun && !does && last == k) continue;
      items[k].sym = Sym::then;
      for (std::size_t j = k + 1; j <= last; ++j) items[j].sym = Sym::filler;
      continue;
    }
    // "if you do", "every time you go there": the trigger is the place named before.
    if (!does && !pronoun) continue;
    Item place;
    place.sym = Sym::prop;
    place.prop = last_prop;
    place.text = last_prop;
    place.column = items[k].column;
    for (std::size_t j = k + 1; j <= last; ++j) items[j].sym = Sym::filler;
    items.insert(items.begin() + static_cast<std::ptrdiff_t>(k + 1), place);
    ++k;
  }
}

/// "is", "are", "be", ...: a prohibition after one is said of the clause before it.
inline bool is_copula(std::string_view w) {
  return w == "is" || w == "are" || w == "be" || w == "was" || w == "were" || w == "being";
}

/// Whether a clause is a subject ("visiting a before b", "a before b"), not an imperative
/// ("visit a, then b, making sure that b is"): its first word of weight is a place or a verb
/// in -ing.
inline bool gerund_subject(const std::vector<Item>& clause) {
  for (const auto& i : clause) {
    if (is_light(i.sym) && i.sym != Sym::word) continue;
    if (i.sym == Sym::prop) return true;
    return i.sym == Sym::visit && i.text.size() > 4 &&
           i.text.compare(i.text.size() - 3, 3, "ing") == 0;
  }
  return false;
}

/// "do not ever stop visiting a", "you must not cease to patrol b", "there is no end to
/// visiting c": a negated verb of stopping is repetition.
inline void resolve_never_stop(std::vector<Item>& items) {
  auto stop_verb = [](const std::string& w) {
    for (std::string_view v : {"stop", "cease", "quit", "end", "halt", "pause", "finish", "rest"})
      if (w == v || w == std::string(v) + "s" || w == std::string(v) + "ing" ||
          w == std::string(v) + "ping" || w == std::string(v) + "ed" ||
          w == std::string(v).substr(0, v.size() - 1) + "ing")
        return true;
    return w == "give up" || w == "giving up";
  };
  const bool repeated =
      std::any_of(items.begin(), items.end(), [](const Item& i) { return i.sym == Sym::repeat; });
  // "go to d via a and b", "reach d by way of a": the places passed come first.
  for (std::size_t k = 1; k + 1 < items.size(); ++k) {
    const bool via = items[k].text == "via" || items[k].text == "by way of";
    if (!via || items[k - 1].sym != Sym::prop) continue;
    std::size_t end = k + 1;
    while (end < items.size() && (items[end].sym == Sym::prop || items[end].sym == Sym::comma ||
                                  items[end].sym == Sym::and_ || items[end].sym == Sym::article))
      ++end;
    while (end > k + 1 && items[end - 1].sym != Sym::prop) --end;
    if (end == k + 1) continue;
    std::vector<Item> moved(items.begin() + static_cast<std::ptrdiff_t>(k + 1),
                            items.begin() + static_cast<std::ptrdiff_t>(end));
    Item then = items[k];
    then.sym = Sym::then;
    moved.push_back(then);
    moved.push_back(items[k - 1]);
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(k - 1),
                items.begin() + static_cast<std::ptrdiff_t>(end));
    items.insert(items.begin() + static_cast<std::ptrdiff_t>(k - 1), moved.begin(), moved.end());
    k = k - 1 + moved.size();
  }
  // "go from a to b to c": a route, in order.
  bool route = false;
  for (std::size_t k = 0; k + 1 < items.size(); ++k) {
    if (items[k].text == "from" && items[k + 1].sym == Sym::prop) route = true;
    if (route && items[k].sym == Sym::prep && items[k].text == "to" && k > 0 &&
        items[k - 1].sym == Sym::prop && items[k + 1].sym == Sym::prop)
      items[k].sym = Sym::then;
    if (items[k].sym == Sym::stop) route = false;
  }
  for (std::size_t k = 0; k < items.size(); ++k) {
    // "go around a and b continuously": a round, not a detour.
    if (repeated && items[k].sym == Sym::avoid && items[k].text == "go around")
      items[k].sym = Sym::visit;
    // "continue to b": on to a place (not "continue to visit b", a repetition).
    if (items[k].sym == Sym::repeat && items[k].text == "continue to" && k + 1 < items.size() &&
        (items[k + 1].sym == Sym::prop || (items[k + 1].sym == Sym::article &&
                                           k + 2 < items.size() && items[k + 2].sym == Sym::prop)))
      items[k].sym = Sym::then;
    if (items[k].sym != Sym::neg && items[k].sym != Sym::never) continue;
    for (std::size_t j = k + 1; j < items.size() && j <= k + 5; ++j) {
      if (stop_verb(items[j].text)) {
        items[k].sym = Sym::repeat;
        items[j].sym = Sym::filler;
        for (std::size_t m = k + 1; m < j; ++m)
          if (items[m].sym == Sym::comma || items[m].sym == Sym::never) items[m].sym = Sym::filler;
        break;
      }
      if (!is_light(items[j].sym) && items[j].sym != Sym::never && items[j].sym != Sym::comma)
        break;
    }
  }
}

/// Splits lexed items into statements (see the file comment).
inline std::vector<std::vector<Item>> split_statements(const std::vector<Item>& items) {
  std::vector<std::vector<Item>> out;
  std::vector<Item> cur;
  bool has_prop = false;
  bool pending_sub = false;
  bool sub_closed = false;  // the statement's subordinate clause has ended ("once a, b ...")
  auto flush = [&] {
    sub_closed = false;
    if (!cur.empty()) out.push_back(std::move(cur));
    cur.clear();
    has_prop = false;
    pending_sub = false;
  };
  auto only_light = [&cur] {
    return std::all_of(cur.begin(), cur.end(), [](const Item& i) { return is_light(i.sym); });
  };
  auto last_heavy = [&cur]() -> std::optional<Sym> {
    for (std::size_t j = cur.size(); j-- > 0;)
      if (!is_light(cur[j].sym)) return cur[j].sym;
    return std::nullopt;
  };
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Item& it = items[k];
    if (it.sym == Sym::stop) {
      // "Go to a. Then go to b.": a sentence that starts with an order word continues.
      std::optional<Sym> next;
      for (std::size_t j = k + 1; j < items.size(); ++j)
        if (!is_light(items[j].sym) && items[j].sym != Sym::stop && items[j].sym != Sym::comma) {
          next = items[j].sym;
          break;
        }
      if (has_prop && next && *next == Sym::then) continue;
      // "go to a, then... b": a sentence does not end on a connective (an adverb of time
      // ends one: "each time a, b next; b only right after a").
      const auto lh = last_heavy();
      std::string lh_text;
      for (std::size_t j = cur.size(); j-- > 0 && lh_text.empty();)
        if (!is_light(cur[j].sym)) lh_text = cur[j].text;
      const bool adverb = lh_text == "next" || lh_text == "the next" || lh_text == "later" ||
                          lh_text == "afterwards" || lh_text == "afterward" ||
                          lh_text == "thereafter" || lh_text == "subsequently";
      if (lh && next && *next == Sym::prop && !adverb &&
          (*lh == Sym::then || *lh == Sym::and_ || *lh == Sym::or_))
        continue;
      flush();
      continue;
    }
    if (it.sym == Sym::but_ && it.text == "yet" &&
        (k + 1 == items.size() || items[k + 1].sym == Sym::comma || items[k + 1].sym == Sym::stop ||
         (k > 0 && items[k - 1].sym == Sym::prop))) {
      continue;  // "if you have not been to a yet, ...": the adverb
    }
    if (it.sym == Sym::but_) {
      std::optional<Sym> next;
      for (std::size_t j = k + 1; j < items.size(); ++j)
        if (!is_light(items[j].sym) && items[j].sym != Sym::comma) {
          next = items[j].sym;
          break;
        }
      if (next && *next == Sym::only) continue;  // "go to b, but only after a"
      if (has_prop && pending_sub) {
        pending_sub = false;
      } else if (has_prop) {
        flush();
      }
      continue;
    }
    if (it.sym == Sym::comma || it.sym == Sym::and_) {
      std::optional<Sym> next;
      for (std::size_t j = k + 1; j < items.size(); ++j) {
        const Sym s = items[j].sym;
        if (s == Sym::comma || s == Sym::and_ || s == Sym::filler || s == Sym::article) continue;
        next = s;
        break;
      }
      // "..., and b cannot be visited": a place that is the subject of a negated clause.
      bool subject_clause = false;
      if (next && *next == Sym::prop) {
        std::size_t j = k + 1;
        while (j < items.size() && items[j].sym != Sym::prop) ++j;
        for (++j; j < items.size(); ++j) {
          const Sym t = items[j].sym;
          if (t == Sym::modal || t == Sym::filler) continue;
          // (or a rule about it: "..., and a is always followed at once by b")
          subject_clause =
              t == Sym::neg || t == Sym::never || t == Sym::avoid || t == Sym::only ||
              (t == Sym::always && j + 1 < items.size() &&
               (items[j + 1].sym == Sym::then || items[j + 1].sym == Sym::immediately));
          break;
        }
      }
      // "never go to a place before the one before it, and visit each once": a negated
      // clause on no place ends before a new verb.
      if (next && (*next == Sym::visit || *next == Sym::stay || *next == Sym::revisit) &&
          std::any_of(cur.begin(), cur.end(),
                      [](const Item& i) {
                        return i.sym == Sym::neg || i.sym == Sym::never || i.sym == Sym::avoid;
                      }) &&
          std::any_of(cur.begin(), cur.end(), [](const Item& i) {
            return i.sym == Sym::visit || i.sym == Sym::revisit || i.sym == Sym::stay ||
                   i.sym == Sym::prop;
          })) {
        flush();
        continue;
      }
      // "reaching b before a, or c before b, is not allowed": the prohibition after the
      // copula is said of this clause (see below), no new one.
      std::size_t h = k + 1;
      while (h < items.size() && (items[h].sym == Sym::comma || items[h].sym == Sym::filler)) ++h;
      if (next && h < items.size() && h > k + 1 && is_copula(items[h - 1].text) &&
          (items[h].sym == Sym::neg || items[h].sym == Sym::never || items[h].sym == Sym::avoid)) {
        cur.push_back(it);
        continue;
      }
      const bool cur_has_verb = std::any_of(cur.begin(), cur.end(), [](const Item& i) {
        return !is_light(i.sym) && i.sym != Sym::prop && i.sym != Sym::and_ &&
               i.sym != Sym::comma && i.sym != Sym::or_;
      });
      // "every a is followed at once by b, and each b comes right after an a": a rule about
      // every visit of a place starts a new statement.
      if (next && *next == Sym::each && has_prop && cur_has_verb) {
        std::size_t e = k + 1;
        while (e < items.size() && items[e].sym != Sym::each) ++e;
        std::size_t p = e + 1;
        while (p < items.size() && (items[p].sym == Sym::article || items[p].sym == Sym::filler))
          ++p;
        if (p < items.size() && items[p].sym == Sym::prop &&
            (items[e].text == "each" || items[e].text == "every")) {
          flush();
          continue;
        }
      }
      // "visit b after a, every time": a trailing time word belongs to the clause.
      bool time_tail = next && (*next == Sym::whenever || *next == Sym::always);
      for (std::size_t j = k + 1; j < items.size() && time_tail; ++j) {
        const Sym t = items[j].sym;
        if (t == Sym::stop) break;
        time_tail = is_light(t) || t == Sym::whenever || t == Sym::always || t == Sym::comma;
      }
      if (time_tail && has_prop) {
        cur.push_back(it);
        continue;
      }
      const bool subordinate_follows = next && (*next == Sym::after || *next == Sym::once_conj) &&
                                       cur_has_verb && k + 1 < items.size() &&
                                       items[k + 1].sym != Sym::after;
      if (has_prop && next &&
          (starts_clause(*next) || (subject_clause && cur_has_verb) || subordinate_follows)) {
        if (pending_sub) {
          pending_sub = false;
          sub_closed = true;
          cur.push_back(it);
          continue;
        }
        flush();
        continue;
      }
      cur.push_back(it);
      continue;
    }
    // "visiting a before b is not allowed", "reaching c before d, or b before c, is
    // forbidden": a prohibition after a copula negates the clause before it.
    if ((it.sym == Sym::neg || it.sym == Sym::never || it.sym == Sym::avoid) && has_prop && k > 1 &&
        is_copula(items[k - 1].text) && items[k - 2].sym != Sym::you &&
        items[k - 2].sym != Sym::me && !cur.empty() && cur.front().sym != Sym::neg &&
        gerund_subject(cur)) {
      Item negation = it;
      negation.sym = Sym::neg;
      cur.insert(cur.begin(), negation);
      // "..., as is visiting c before a": the next clause is prohibited too.
      std::size_t j = k + 1;
      while (j < items.size() && (items[j].sym == Sym::filler || items[j].sym == Sym::neg ||
                                  items[j].sym == Sym::avoid))
        ++j;
      if (j + 2 < items.size() && items[j].sym == Sym::comma && items[j + 1].text == "as" &&
          is_copula(items[j + 2].text)) {
        flush();
        cur.push_back(negation);
        k = j + 2;
      }
      continue;
    }
    const bool has_verb = !sub_closed && std::any_of(cur.begin(), cur.end(), [](const Item& i) {
      return !is_light(i.sym) && i.sym != Sym::prop && i.sym != Sym::and_ && i.sym != Sym::comma &&
             i.sym != Sym::or_;
    });
    // ("no b without a just before it", "never be at a without b right after it": one clause)
    const bool no_without =
        it.text == "without" && std::any_of(cur.begin(), cur.end(), [](const Item& i) {
          return i.sym == Sym::neg || i.sym == Sym::never;
        });
    if ((it.sym == Sym::neg || it.sym == Sym::never || it.sym == Sym::avoid) && has_prop &&
        has_verb && !no_without) {
      const auto lh = last_heavy();
      if (lh && *lh == Sym::prop) {
        if (pending_sub) {
          pending_sub = false;
        } else {
          // "..., making sure that b is not visited before a": the place is the subject of
          // the negated clause (no verb or preposition governs it), so it moves along.
          std::size_t p = cur.size();
          while (p > 0 && cur[p - 1].sym != Sym::prop) --p;
          std::size_t q = p - 1;
          while (q > 0 && cur[q - 1].sym == Sym::article) --q;
          const bool subject =
              q > 0 && (cur[q - 1].sym == Sym::comma || cur[q - 1].sym == Sym::filler ||
                        cur[q - 1].sym == Sym::word);
          std::vector<Item> carried;
          if (subject && p >= 2) {
            carried.assign(cur.begin() + static_cast<std::ptrdiff_t>(q), cur.end());
            cur.erase(cur.begin() + static_cast<std::ptrdiff_t>(q), cur.end());
          }
          flush();
          for (auto& c : carried) {
            if (c.sym == Sym::prop) has_prop = true;
            cur.push_back(std::move(c));
          }
        }
      }
    }
    // "go to a while avoiding b, then go to b": the avoidance ends at "then" (see
    // scope_avoidance).
    // (only when a place or a verb of visiting follows: "without visiting later ones early"
    // is no new statement)
    std::optional<Sym> after_then;
    for (std::size_t j = k + 1; j < items.size() && !after_then; ++j)
      if (!is_light(items[j].sym) || items[j].sym == Sym::prop) after_then = items[j].sym;
    if (it.sym == Sym::then && has_prop && !pending_sub && after_then &&
        (*after_then == Sym::prop || *after_then == Sym::visit || *after_then == Sym::then) &&
        std::any_of(cur.begin(), cur.end(),
                    [](const Item& i) {
                      return i.sym == Sym::neg || i.sym == Sym::never || i.sym == Sym::avoid;
                    }) &&
        std::none_of(cur.begin(), cur.end(), [](const Item& i) {
          return i.sym == Sym::until || i.sym == Sym::before || i.sym == Sym::after ||
                 i.sym == Sym::whenever || i.sym == Sym::once_conj || i.sym == Sym::if_;
        }))
      flush();
    if (is_subordinator(it.sym) && only_light()) pending_sub = true;
    cur.push_back(it);
    if (it.sym == Sym::prop) has_prop = true;
  }
  flush();
  return out;
}

/// Reads an order noun ("order", "sequence") that is negated or left free ("in any given
/// order", "regardless of the order", "the order is up to you") as no order at all.
inline void resolve_free_order(std::vector<Item>& items) {
  auto is_free_word = [](const std::string& t) {
    return t == "any" || t == "no" || t == "whatever" || t == "whichever" || t == "random" ||
           t == "regardless" || t == "irrespective" || t == "matter" || t == "free" ||
           t == "arbitrary" || t == "disregarding" || t == "ignoring" || t == "without" ||
           t == "unimportant" || t == "irrelevant" || t == "choice" || t == "choosing" ||
           t == "flexible" || t == "up" || t == "prefer" || t == "like" || t == "want" ||
           t == "wish" || t == "important" || t == "matters" || t == "either" || t == "not" ||
           t == "doesn't" || t == "unordered" || t == "up to you" || t == "is up to you";
  };
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].sym != Sym::in_order) continue;
    const std::string& t = items[k].text;
    auto ends = [&t](std::string_view w) {
      return t.size() >= w.size() && t.compare(t.size() - w.size(), w.size(), w) == 0;
    };
    const bool article = t.rfind("the ", 0) == 0 || t.rfind("this ", 0) == 0 ||
                         t.rfind("that ", 0) == 0 || t.find(' ') == std::string::npos;
    const bool noun = (article && (ends("order") || ends("sequence"))) || t == "succession" ||
                      t == "sequential" || t == "ordered" || t == "sequential order";
    if (!noun) continue;
    // "the order matters", "order is important": words of weight that free the order only
    // with a negation ("does not matter", "is not important").
    auto weighty = [](const std::string& w) {
      return w.find("matter") != std::string::npos || w.find("important") != std::string::npos;
    };
    auto negative = [](const std::string& w) {
      return w == "not" || w == "no" || w.rfind("not ", 0) == 0 ||
             w.find(" not ") != std::string::npos || w.rfind("no ", 0) == 0 ||
             w.find("unimportant") != std::string::npos;
    };
    bool free = false;
    bool weighed = false, negation = false;
    for (std::size_t j = k >= 4 ? k - 4 : 0; j < k && !free; ++j) {
      if (items[j].sym == Sym::prop || items[j].sym == Sym::stop) free = false;
      negation = negation || items[j].sym == Sym::neg || negative(items[j].text);
      if (weighty(items[j].text)) {
        weighed = true;
        continue;
      }
      free = items[j].sym != Sym::prop && is_free_word(items[j].text) && items[j].text != "not";
    }
    for (std::size_t j = k + 1; j < items.size() && j <= k + 4 && !free; ++j) {
      if (items[j].sym == Sym::prop || items[j].sym == Sym::stop || items[j].sym == Sym::comma)
        break;
      negation = negation || items[j].sym == Sym::neg || negative(items[j].text);
      if (weighty(items[j].text)) {
        weighed = true;
        continue;
      }
      free = is_free_word(items[j].text) || items[j].sym == Sym::neg;
    }
    if (weighed && negation) free = true;
    if (free) items[k].sym = Sym::filler;
  }
}

}  // namespace tandem::nl::detail
