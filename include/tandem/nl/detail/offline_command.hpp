// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline translator's command grammar: statements, constructions, composition.
///
/// A command is split into statements (at sentence ends, at "but"/"while", and where a new
/// clause starts: ", never ...", "and you must ..."). Each statement is read as one
/// construction over its grounded propositions, tried in this order:
///
/// | construction     | English (examples)                                  | meaning              |
/// |------------------|-----------------------------------------------------|----------------------|
/// | count            | "visit a at least 3 times", "at most twice", "once" | k separate visits    |
/// | reaction         | "whenever a, go to b", "once you reach a, b too"    | G(a -> F b)          |
/// |                  | "b immediately after a", "right after a, b"         | G(a -> X b)          |
/// |                  | "once you have seen a, never go to b"               | G(a -> X G !b)       |
/// |                  | "a right before b"                                  | G(X b -> a)          |
/// | wait             | "stay at a until b", "do not leave a before b"      | a U b                |
/// | avoid until      | "do not go to a until you see b"                    | !a U b               |
/// | only after       | "visit b only after a"                              | !b U a & F b         |
/// | gate             | "you may go to b only after a", "once a, you can b" | !b U a               |
/// | bound delay      | "b right after a, and only right after a"           | G(a <-> X b)         |
/// | avoidance        | "never visit a", "avoid a and b"                    | G !a & G !b          |
/// | patrol           | "keep visiting a", "patrol a and b forever"         | G F a & G F b        |
/// | sequence         | "a, then b", "b after a", "first a, finally b"      | F(a & F b)           |
/// | ordered sequence | "visit a before b"                                  | !b U a & F b         |
/// | visit            | "go to a and b"                                     | F a & F b            |
///
/// Statements are conjoined. Facts combine across statements:
/// - a chain of "not x until y" constraints is a tour ("do not visit c until b, do not visit b
///   until a": c is visited last), and "only once" on places of an ordered tour makes it
///   strict (each place is one visit, before the next place);
/// - an avoidance of a place that is visited later is scoped to the visit it accompanies
///   ("go to a while avoiding b, then go to b": `!b U a`, not `G !b`), and of a place visited
///   before, it is one visit ("then go to b while avoiding a": a once before b);
/// - a statement that starts with "then" continues the sequence before it; a statement with
///   no place qualifies the places named ("..., and repeat forever", "..., but not more than
///   3 times", "in this order:", "never the other way round", "..., never go to b otherwise").
/// The benchmark `bench_translate --confusion` shows what wrong answers mean by pattern.

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/reader.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::detail {

/// The largest count of visits the command grammar reads ("visit a at most 100 times").
inline constexpr int max_offline_count = 100;

/// The meaning of one statement, before composition.
struct Construction {
  enum class Kind {
    visit,
    sequence,
    avoid,
    patrol,
    count,
    reaction,
    wait,
    avoid_until,
    once_before,  ///< a visited once (one stay) before b: !a U (a U (!a U b))
  };
  enum class Response { eventually, next, avoid_after, iff_next, iff_eventually, before_next };
  Kind kind = Kind::visit;
  std::vector<std::vector<std::string>> chain;  ///< sequence: sets in time order; else chain[0]
  bool ordered = false;                         ///< sequence: no later place before an earlier one
  bool strict = false;       ///< sequence: each place (but the last) visited once before the next
  bool disjunctive = false;  ///< visit: one of the places
  std::string a, b;          ///< reaction: trigger, response; wait: a U b; avoid_until: !a U b
  std::vector<std::string> responses;  ///< reaction: every response place
  Response response = Response::eventually;
  int min = -1, max = -1;     ///< count: visits (-1: no bound)
  bool once_mark = false;     ///< count: "only once" / "exactly once"
  bool continues = false;     ///< visit: "then go to b" after an earlier statement
  std::size_t statement = 0;  ///< the statement it was read from (1-based; 0: none yet)
};

/// The formula builders of the constructions.
namespace build {

inline ltl::Formula ap(const std::string& name) { return ltl::Formula::ap(name); }

/// At least `k` separate visits (maximal runs) of `p`.
inline ltl::Formula at_least(ltl::Formula p, int k) {
  if (k <= 0) return ltl::Formula::tt();
  if (k == 1) return ltl::finally(p);
  return ltl::finally(p & ltl::until(p, (!p) & at_least(p, k - 1)));
}

inline ltl::Formula count(ltl::Formula p, int min, int max) {
  ltl::Formula f = ltl::Formula::tt();
  if (min > 0) f = f & at_least(p, min);
  if (max >= 0) f = f & !at_least(p, max + 1);
  return f;
}

/// F(s1 & F(s2 & ...)) over sets: every place of a set before every place of the next.
inline ltl::Formula sequence(const std::vector<std::vector<std::string>>& chain, std::size_t i) {
  if (i >= chain.size()) return ltl::Formula::tt();
  const ltl::Formula rest = sequence(chain, i + 1);
  std::vector<ltl::Formula> parts;
  for (const auto& p : chain[i]) parts.push_back(ltl::finally(ap(p) & rest));
  return ltl::conjunction(parts);
}

/// A tour given by order edges (x before y): `!y U x` for each edge; every last place
/// (no successor) visited; with `strict`, a place with one successor y is one visit before
/// y (`!x U (x U (!x U y))`).
inline ltl::Formula tour(const std::vector<std::string>& nodes,
                         const std::vector<std::pair<std::string, std::string>>& edges,
                         bool strict) {
  std::vector<ltl::Formula> parts;
  for (const auto& [x, y] : edges) parts.push_back(ltl::until(!ap(y), ap(x)));
  // Whether y is reachable from x by two edges or more (then x -> y is implied).
  auto implied = [&edges](const std::string& x, const std::string& y) {
    std::vector<std::string> todo, seen;
    for (const auto& [u, v] : edges)
      if (u == x && v != y) todo.push_back(v);
    while (!todo.empty()) {
      const std::string n = todo.back();
      todo.pop_back();
      if (n == y) return true;
      if (n == x || std::find(seen.begin(), seen.end(), n) != seen.end()) continue;
      seen.push_back(n);
      for (const auto& [u, v] : edges)
        if (u == n) todo.push_back(v);
    }
    return false;
  };
  for (const auto& n : nodes) {
    std::vector<std::string> succ;
    for (const auto& [x, y] : edges)
      if (x == n && std::find(succ.begin(), succ.end(), y) == succ.end() && !implied(x, y))
        succ.push_back(y);
    if (succ.empty()) parts.push_back(ltl::finally(ap(n)));
    if (strict && succ.size() == 1) {
      const auto x = ap(n);
      parts.push_back(ltl::until(!x, ltl::until(x, ltl::until(!x, ap(succ[0])))));
    }
  }
  return ltl::conjunction(parts);
}

}  // namespace build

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
      // "go to a, then... b": a sentence does not end on a connective.
      const auto lh = last_heavy();
      if (lh && next && *next == Sym::prop &&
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
          subject_clause = t == Sym::neg || t == Sym::never || t == Sym::avoid || t == Sym::only;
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
    if ((it.sym == Sym::neg || it.sym == Sym::never || it.sym == Sym::avoid) && has_prop &&
        has_verb) {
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

/// The reading of one statement.
class StatementReader {
 public:
  explicit StatementReader(const std::vector<Item>& items) : items_(items) {
    for (const auto& it : items_)
      if (it.sym == Sym::filler && (it.text == "order" || it.text == "sequence" ||
                                    it.text == "succession" || it.text == "sequential"))
        free_order_ = true;  // an order noun made free by resolve_free_order
    for (std::size_t k = 0; k < items_.size(); ++k)
      if (items_[k].sym == Sym::prop) {
        positions_.push_back(k);
        if (std::find(props_.begin(), props_.end(), items_[k].prop) == props_.end())
          props_.push_back(items_[k].prop);
      }
  }

  std::vector<Construction> read() const {
    if (props_.empty()) return {};
    if (auto c = read_count()) return *c;
    if (auto c = read_negative_condition()) return {*c};
    // "once you reach a, stay there until b": the stay, not a reaction.
    if (has(Sym::stay) && (has(Sym::until) || has(Sym::before)))
      if (auto c = read_wait()) return {*c};
    if (auto c = read_reaction()) return {*c};
    if (auto c = read_wait()) return {*c};
    if (auto c = read_avoid_until()) return *c;
    if (auto c = read_avoid()) return *c;
    if (has(Sym::repeat) || has(Sym::always)) {
      Construction c;
      c.kind = Construction::Kind::patrol;
      c.chain = {props_};
      return {c};
    }
    if (auto c = read_sequence()) return {*c};
    Construction c;
    c.kind = Construction::Kind::visit;
    c.chain = {props_};
    c.disjunctive = has(Sym::or_) && !has(Sym::and_);
    return {c};
  }

 private:
  bool has(Sym s) const { return find(s).has_value(); }
  std::optional<std::size_t> find(Sym s, std::size_t from = 0) const {
    for (std::size_t k = from; k < items_.size(); ++k)
      if (items_[k].sym == s) return k;
    return std::nullopt;
  }
  /// The first proposition at or after `k`.
  std::optional<std::string> prop_after(std::size_t k) const {
    for (std::size_t j = k; j < items_.size(); ++j)
      if (items_[j].sym == Sym::prop) return items_[j].prop;
    return std::nullopt;
  }
  /// The last proposition before `k`.
  std::optional<std::string> prop_before(std::size_t k) const {
    for (std::size_t j = std::min(k, items_.size()); j-- > 0;)
      if (items_[j].sym == Sym::prop) return items_[j].prop;
    return std::nullopt;
  }
  /// The distinct propositions in [from, to).
  std::vector<std::string> props_in(std::size_t from, std::size_t to) const {
    std::vector<std::string> out;
    for (std::size_t j = from; j < to && j < items_.size(); ++j)
      if (items_[j].sym == Sym::prop &&
          std::find(out.begin(), out.end(), items_[j].prop) == out.end())
        out.push_back(items_[j].prop);
    return out;
  }
  bool is_count_marker(std::size_t k) const {
    const Sym s = items_[k].sym;
    return s == Sym::at_least || s == Sym::at_most || s == Sym::exactly || s == Sym::more_than ||
           s == Sym::fewer_than || s == Sym::number;
  }
  /// A negation at `negp` of a visit again: "never return to a", "do not visit a again".
  bool negated_revisit(std::size_t negp) const {
    for (std::size_t j = negp + 1; j < items_.size(); ++j) {
      const Sym s = items_[j].sym;
      if (s == Sym::revisit) return true;
      if (s == Sym::repeat && items_[j].text == "again") return true;
      if (s == Sym::stop || s == Sym::comma || s == Sym::then || s == Sym::until ||
          s == Sym::before || s == Sym::after)
        return false;
    }
    return false;
  }
  bool any_of(std::initializer_list<Sym> syms) const {
    for (Sym s : syms)
      if (has(s)) return true;
    return false;
  }

  std::optional<std::vector<Construction>> read_count() const {
    int min = -1;
    int max = -1;
    bool found = false;
    bool once = false;
    for (std::size_t k = 0; k < items_.size() && !found; ++k) {
      const Sym s = items_[k].sym;
      auto number_after = [&](std::size_t from) -> std::optional<int> {
        for (std::size_t j = from; j < items_.size() && j < from + 3; ++j)
          if (items_[j].sym == Sym::number) return items_[j].value;
        // "once at most", "3 times exactly".
        for (std::size_t j = from - 1; j-- > 0 && j + 4 >= from;)
          if (items_[j].sym == Sym::number) return items_[j].value;
        return std::nullopt;
      };
      // A negation in the same clause: "do not visit a more than once".
      bool negated = false;
      for (std::size_t j = k; j-- > 0;) {
        const Sym t = items_[j].sym;
        if (t == Sym::neg || t == Sym::never) negated = true;
        if (negated || t == Sym::comma || t == Sym::and_ || t == Sym::then || t == Sym::but_ ||
            t == Sym::until || t == Sym::before || t == Sym::after)
          break;
      }
      if (s == Sym::at_least || s == Sym::at_most || s == Sym::exactly || s == Sym::more_than ||
          s == Sym::fewer_than) {
        auto n = number_after(k + 1);
        if (!n) continue;
        found = true;
        if (s == Sym::at_least && items_[k].text.find("more than") != std::string::npos) {
          (negated ? max : min) = negated ? *n - 1 : *n;  // "more than once": at least 2
          break;
        }
        if (s == Sym::at_least) min = *n;
        if (s == Sym::at_most) max = *n;
        if (s == Sym::exactly) min = max = *n;
        if (s == Sym::more_than) (negated ? max : min) = negated ? *n : *n + 1;
        if (s == Sym::fewer_than) (negated ? min : max) = negated ? *n : *n - 1;
        once = s == Sym::exactly && *n == 1;
      } else if (s == Sym::number) {
        // "3 or more", "twice or fewer", "only once", "once", "two times".
        std::size_t j = k + 1;
        while (j < items_.size() && items_[j].sym == Sym::times) ++j;
        const int n = items_[k].value;
        if (j < items_.size() && (items_[j].sym == Sym::at_most || items_[j].sym == Sym::at_least ||
                                  items_[j].sym == Sym::exactly)) {
          continue;  // "once at most": read at the marker
        } else if (j < items_.size() && items_[j].sym == Sym::or_more) {
          (negated ? max : min) = negated ? n - 1 : n;  // "do not go to a 4 or more times"
        } else if (j < items_.size() && items_[j].sym == Sym::or_fewer) {
          max = n;
        } else {
          const bool counted = number_word_value(items_[k].text) < 0 || items_[k].text == "twice" ||
                               items_[k].text == "thrice" ||
                               (k + 1 < items_.size() && items_[k + 1].sym == Sym::times);
          if (!counted) continue;
          if (negated) {
            // "not twice": at most once more than ... read as fewer than n.
            max = n - 1;
          } else {
            min = max = n;
            once = n == 1;
          }
        }
        found = true;
      }
    }
    if (!found) return std::nullopt;
    // "a can be visited three times but not more": a permission of up to three.
    if (min == max && min > 0 && has_permission() && !has(Sym::exactly)) min = -1;
    std::vector<Construction> out;
    const bool sequence_words =
        any_of({Sym::then, Sym::after, Sym::before, Sym::in_order, Sym::first, Sym::until});
    if (props_.size() >= 2 && (has(Sym::neg) || has(Sym::never) || has(Sym::avoid)) &&
        sequence_words) {
      // "do not visit b until you have visited a exactly once": the constraint, and the
      // count on the place it follows.
      auto au = read_avoid_until();
      if (!au) return std::nullopt;
      std::optional<std::string> counted;
      for (std::size_t k = 0; k < items_.size(); ++k)
        if (items_[k].sym == Sym::prop)
          counted = items_[k].prop;
        else if (is_count_marker(k))
          break;
      if (counted) {
        Construction c;
        c.kind = Construction::Kind::count;
        c.chain = {{*counted}};
        c.min = min;
        c.max = max;
        c.once_mark = once || (max == 1 && min <= 1);
        au->push_back(c);
      }
      return au;
    }
    if (props_.size() >= 2 && sequence_words) {
      // "visit a only once, then b": the places of a strict tour.
      auto seq = read_sequence();
      if (seq) {
        Construction c = *seq;
        if (min <= 1 && max == 1) c.strict = c.ordered = true;
        return std::vector<Construction>{c};
      }
    }
    // "visit a once without visiting b": the count is of the places before the negation, the
    // places after it are avoided.
    std::vector<std::string> counted = props_;
    std::optional<std::size_t> negation;
    for (std::size_t k = 0; k < items_.size() && !negation; ++k)
      if (items_[k].sym == Sym::neg || items_[k].sym == Sym::never || items_[k].sym == Sym::avoid)
        negation = k;
    if (negation) {
      auto head = props_in(0, *negation);
      auto tail = props_in(*negation, items_.size());
      std::erase_if(tail, [&head](const std::string& p) {
        return std::find(head.begin(), head.end(), p) != head.end();
      });
      bool count_in_head = false;
      for (std::size_t k = 0; k < *negation; ++k)
        count_in_head = count_in_head || is_count_marker(k);
      if (!head.empty() && !tail.empty() && count_in_head) {
        counted = head;
        Construction v;
        v.kind = Construction::Kind::avoid;
        v.chain = {tail};
        out.push_back(v);
      }
    }
    for (const auto& p : counted) {
      Construction c;
      c.kind = Construction::Kind::count;
      c.chain = {{p}};
      c.min = min;
      c.max = max;
      c.once_mark = once || (max == 1 && min <= 1);
      out.push_back(c);
    }
    return out;
  }

  /// "if you have not been to a yet, do not go to b": not b until a.
  std::optional<Construction> read_negative_condition() const {
    if (props_.size() != 2) return std::nullopt;
    std::size_t k = 0;
    while (k < items_.size() && is_light(items_[k].sym)) ++k;
    if (k >= items_.size() || (items_[k].sym != Sym::if_ && items_[k].text != "as long as"))
      return std::nullopt;
    std::size_t j = k + 1;
    bool negated = false;
    while (j < items_.size() && items_[j].sym != Sym::prop) {
      negated = negated || items_[j].sym == Sym::neg || items_[j].sym == Sym::never;
      ++j;
    }
    if (!negated || j >= items_.size()) return std::nullopt;
    bool second_negation = false;
    for (std::size_t m = j + 1; m < items_.size(); ++m)
      second_negation = second_negation || items_[m].sym == Sym::neg ||
                        items_[m].sym == Sym::never || items_[m].sym == Sym::avoid;
    if (!second_negation) return std::nullopt;
    Construction c;
    c.kind = Construction::Kind::avoid_until;
    c.b = items_[j].prop;
    c.a = props_[0] == c.b ? props_[1] : props_[0];
    // "if you do not go to a, do not go to b next": b only right after a.
    for (const auto& it : items_)
      if (it.sym == Sym::immediately || (it.sym == Sym::then && it.text == "next")) {
        c.kind = Construction::Kind::reaction;
        std::swap(c.a, c.b);
        c.response = Construction::Response::before_next;
        c.responses = {c.b};
        break;
      }
    return c;
  }

  /// "can", "may", "allowed": a permission, no obligation.
  bool has_permission() const {
    for (const auto& it : items_) {
      const std::string& w = it.text;
      if (w == "can" || w == "may" || w == "could" || w == "allowed" || w == "permitted" ||
          w == "allowed to" || w == "permitted to" || w == "able to" || w == "you are allowed to" ||
          w == "free to")
        return true;
    }
    return false;
  }

  std::optional<Construction> read_reaction() const {
    if (props_.size() < 2) return std::nullopt;
    // "once you have visited a, you can visit b": a gate (read_avoid_until), no reaction.
    if ((has_permission() || has(Sym::only)) && !has(Sym::neg) && !has(Sym::never) &&
        !has(Sym::avoid) && (has(Sym::once_conj) || has(Sym::after)) && !has(Sym::whenever) &&
        !has(Sym::immediately))
      return std::nullopt;
    // "after leaving a, do not go back to it before b": one visit, not a reaction.
    for (std::size_t k = 0; k < items_.size(); ++k)
      if (items_[k].sym == Sym::revisit && k > 0) {
        bool negated = false;
        for (std::size_t j = k; j-- > 0 && !negated;) {
          if (items_[j].sym == Sym::comma || items_[j].sym == Sym::stop) break;
          negated = items_[j].sym == Sym::neg || items_[j].sym == Sym::never;
        }
        const auto object = prop_after(k + 1);
        std::optional<std::size_t> object_at;
        for (std::size_t j = k + 1; j < items_.size() && !object_at; ++j)
          if (items_[j].sym == Sym::prop) object_at = j;
        const bool bare = !object || (object_at && *object_at > k + 2) || *object == props_[0];
        if (negated && bare) return std::nullopt;
      }
    auto trig = find(Sym::whenever);
    if (!trig) trig = find(Sym::once_conj);
    if (!trig) trig = find(Sym::if_);
    const bool imm = has(Sym::immediately);
    const bool iff = has(Sym::iff);
    auto after_pos = find(Sym::after);
    auto before_pos = find(Sym::before);
    Construction c;
    c.kind = Construction::Kind::reaction;
    if (iff) trig = find(Sym::iff);
    if (!trig) {
      // "every visit to a", "each visit to a"
      for (std::size_t k = 0; k + 1 < items_.size() && !trig; ++k)
        if (items_[k].sym == Sym::each &&
            (items_[k + 1].sym == Sym::visit || items_[k + 1].sym == Sym::revisit ||
             items_[k + 1].sym == Sym::times || items_[k + 1].text == "occurrence" ||
             items_[k + 1].text == "appearance" || items_[k + 1].text == "sighting" ||
             items_[k + 1].text == "observation" || items_[k + 1].text == "encounter" ||
             items_[k + 1].text == "detection" ||
             (items_[k + 1].sym == Sym::prop &&
              (items_[k].text == "every" || items_[k].text == "each") && props_.size() >= 2 &&
              items_[k + 1].prop == props_[0])))
          trig = k;
    }
    auto preceded = find(Sym::preceded);
    auto then_pos = find(Sym::then);
    // A trigger with no place after it ("b right after a, every time") is no trigger.
    if (trig && !prop_after(*trig + 1) && !iff) trig.reset();
    if (imm && preceded && then_pos && props_.size() == 2) {
      // "(every) a is immediately followed by b, and (every) b is immediately preceded by a"
      c.a = props_[0];
      c.b = props_[1];
      c.response = Construction::Response::iff_next;
      c.responses = {c.b};
      return c;
    }
    // "visit b right after a, and only right after a", "b right after a, and only then":
    // every a is followed by b and every b follows an a.
    if (!trig && imm && has(Sym::only) && props_.size() == 2 && !before_pos) {
      std::size_t afters = 0;
      for (const auto& it : items_) afters += it.sym == Sym::after ? 1U : 0U;
      bool only_then = false;
      for (std::size_t k = 0; k + 1 < items_.size(); ++k)
        only_then = only_then || (items_[k].sym == Sym::only && items_[k + 1].sym == Sym::then);
      if (after_pos && (afters >= 2 || only_then)) {
        auto earlier = prop_after(*after_pos + 1);
        std::optional<std::string> later = prop_before(*after_pos);
        if (earlier && later && *earlier != *later) {
          c.a = *earlier;
          c.b = *later;
          c.response = Construction::Response::iff_next;
          c.responses = {c.b};
          return c;
        }
      }
    }
    // "a must always be followed by b", "a implies b", "a is followed immediately by b".
    if (!trig && then_pos && !iff && !preceded) {
      const std::string& t = items_[*then_pos].text;
      const bool follow = t.find("follow") != std::string::npos;
      const bool implies =
          t == "implies" || t == "imply" || t == "triggers" || t == "trigger" || t == "leads to" ||
          t == "lead to" || t == "results in" || t == "causes" || t == "entails" ||
          t == "means that" || t == "requires" || t == "calls for" || t == "is followed by" ||
          t == "means" || t == "mean" || t == "obligates" || t == "necessitates" ||
          t == "demands" || t == "forces" || t == "obliges" || t == "commits you to";
      // "a visit to a must be followed by a visit to b": a rule about every visit.
      bool modal_before = false;
      for (std::size_t k = 0; k < *then_pos; ++k)
        modal_before = modal_before || items_[k].sym == Sym::modal;
      modal_before = modal_before || t.rfind("must ", 0) == 0 || t.rfind("should ", 0) == 0 ||
                     t.rfind("has to ", 0) == 0 || t.rfind("have to ", 0) == 0;
      const bool every =
          has(Sym::always) || has(Sym::each) || has(Sym::whenever) || (follow && modal_before);
      if (implies || (follow && (every || imm))) {
        std::optional<std::string> first = prop_before(*then_pos);
        if (first) {
          c.a = *first;
          for (const auto& p : props_in(*then_pos, items_.size()))
            if (p != c.a) c.responses.push_back(p);
          if (!c.responses.empty()) {
            c.b = c.responses.front();
            c.response = imm ? Construction::Response::next : Construction::Response::eventually;
            // "visiting a means you can never visit b after that"
            for (std::size_t k = *then_pos; k < items_.size(); ++k)
              if (items_[k].sym == Sym::neg || items_[k].sym == Sym::never ||
                  items_[k].sym == Sym::avoid)
                c.response = Construction::Response::avoid_after;
            return c;
          }
        }
      }
    }
    // "you have to visit b after a, every time", "always visit b sometime after a": a rule
    // about every visit to a (the time word names no place).
    if (!trig && !imm && after_pos && props_.size() == 2 && !has(Sym::only) && !before_pos &&
        !has(Sym::neg) && !has(Sym::never) && !has(Sym::avoid) &&
        (has(Sym::always) || has(Sym::whenever) || has(Sym::each))) {
      auto earlier = prop_after(*after_pos + 1);
      std::optional<std::string> later = prop_before(*after_pos);
      if (earlier && later && *earlier != *later) {
        c.a = *earlier;
        c.b = *later;
        c.response = Construction::Response::eventually;
        c.responses = {c.b};
        return c;
      }
    }
    // "b only happens right after a": every b comes right after an a.
    if (!trig && imm && after_pos && has(Sym::only) && !before_pos) {
      auto earlier = prop_after(*after_pos + 1);
      std::optional<std::string> later = prop_before(*after_pos);
      if (earlier && later && *earlier != *later) {
        c.a = *earlier;
        c.b = *later;
        c.response = Construction::Response::before_next;
        c.responses = {c.b};
        return c;
      }
    }
    if (!trig && imm && preceded && then_pos && props_.size() == 2) {
      // "a is immediately followed by b, and b is immediately preceded by a"
      c.a = props_[0];
      c.b = props_[1];
      c.response = Construction::Response::iff_next;
      c.responses = {c.b};
      return c;
    }
    if (!trig && imm && preceded) {
      // "b is immediately preceded by a": every b comes right after an a.
      auto earlier = prop_after(*preceded + 1);
      std::optional<std::string> later = prop_before(*preceded);
      if (!earlier || !later || *earlier == *later) return std::nullopt;
      c.a = *earlier;
      c.b = *later;
      c.response = Construction::Response::before_next;
      c.responses = {c.b};
      return c;
    }
    if (!trig && imm && then_pos && (has(Sym::always) || has(Sym::each))) {
      // "a is always immediately followed by b"
      c.a = props_[0];
      for (const auto& p : props_)
        if (p != c.a) c.responses.push_back(p);
      c.b = c.responses.front();
      c.response = Construction::Response::next;
      return c;
    }
    if (!trig && imm && after_pos && !before_pos) trig = after_pos;
    if (!trig && after_pos && !has(Sym::only) &&
        (has(Sym::neg) || has(Sym::never) || has(Sym::avoid)))
      trig = after_pos;  // "after a, never b"
    if (!trig && imm && before_pos && after_pos) {
      // "a right before b and b right after a": a exactly when b comes next.
      auto later = prop_after(*before_pos + 1);
      if (!later) return std::nullopt;
      c.b = *later;
      for (const auto& p : props_)
        if (p != *later) {
          c.a = p;
          break;
        }
      if (c.a.empty()) return std::nullopt;
      c.response = Construction::Response::iff_next;
      c.responses = {c.b};
      return c;
    }
    if (!trig && imm && before_pos) {
      // "a right before b": every b comes right after an a.
      auto later = prop_after(*before_pos + 1);
      if (!later) return std::nullopt;
      c.b = *later;
      for (const auto& p : props_)
        if (p != *later) {
          c.a = p;
          break;
        }
      if (c.a.empty()) return std::nullopt;
      c.response = Construction::Response::before_next;
      c.responses = {c.b};
      return c;
    }
    if (!trig) return std::nullopt;
    auto t = prop_after(*trig + 1);
    if (!t) return std::nullopt;
    c.a = *t;
    for (const auto& p : props_)
      if (p != c.a) c.responses.push_back(p);
    if (c.responses.empty()) return std::nullopt;
    c.b = c.responses.front();
    if (iff) {
      // "b exactly when a": the trigger of the statement is the other place; "you go to b
      // next if and only if you are at a" is the next step.
      bool next_word = imm;
      for (const auto& it : items_)
        next_word =
            next_word || (it.sym == Sym::then && (it.text == "next" || it.text == "the next"));
      if (next_word && !imm) {
        c.response = Construction::Response::iff_next;
        c.responses = {c.b};
        // The place of the next step is the one nearest the word "next".
        std::size_t np = 0;
        for (std::size_t k = 0; k < items_.size(); ++k)
          if (items_[k].sym == Sym::then &&
              (items_[k].text == "next" || items_[k].text == "the next"))
            np = k;
        std::size_t best = items_.size();
        std::string near;
        for (std::size_t k = 0; k < items_.size(); ++k)
          if (items_[k].sym == Sym::prop) {
            const std::size_t d = k > np ? k - np : np - k;
            if (d < best) {
              best = d;
              near = items_[k].prop;
            }
          }
        if (props_.size() == 2 && !near.empty()) {
          c.b = near;
          c.a = near == props_[0] ? props_[1] : props_[0];
          c.responses = {c.b};
          return c;
        }
      }
      c.response = imm ? Construction::Response::iff_next : Construction::Response::iff_eventually;
      std::swap(c.a, c.b);
      if (imm && props_.size() == 2) {
        // The place nearest the word of immediacy is the one of the next step.
        const std::size_t ip = *find(Sym::immediately);
        std::size_t best = items_.size();
        std::string near;
        for (std::size_t k = 0; k < items_.size(); ++k)
          if (items_[k].sym == Sym::prop) {
            const std::size_t d = k > ip ? k - ip : ip - k;
            if (d < best) {
              best = d;
              near = items_[k].prop;
            }
          }
        c.b = near;
        c.a = near == props_[0] ? props_[1] : props_[0];
      }
      c.responses = {c.b};
      return c;
    }
    // "whenever you visit a, go to b next": "next" in a reaction is the next step.
    if (!imm)
      for (const auto& it : items_)
        if (it.sym == Sym::then && (it.text == "next" || it.text == "the next"))
          c.response = Construction::Response::next;
    if (has(Sym::neg) || has(Sym::never) || has(Sym::avoid))
      c.response = Construction::Response::avoid_after;
    else if (imm)
      c.response = Construction::Response::next;
    return c;
  }

  std::optional<Construction> read_wait() const {
    if (props_.size() < 2) return std::nullopt;
    auto stay = find(Sym::stay);
    const bool negated_leave = has(Sym::leave) && (has(Sym::neg) || has(Sym::never));
    if (!stay && negated_leave) stay = find(Sym::leave);
    const bool negated = has(Sym::neg) || has(Sym::never) || has(Sym::avoid);
    if (!stay && !negated) {
      // "a until b", "a must hold until b", "keep visiting a until b": a place that holds
      // until another (no negation: that is avoidance).
      auto u = find(Sym::until);
      if (u && *u > 0 && !has(Sym::before) && !has(Sym::after)) {
        std::optional<std::string> held = prop_before(*u);
        auto b = prop_after(*u + 1);
        if (held && b && *held != *b) {
          Construction c;
          c.kind = Construction::Kind::wait;
          c.a = *held;
          c.b = *b;
          return c;
        }
      }
    }
    if (!stay) return std::nullopt;
    auto until = find(Sym::until);
    if (!until) until = find(Sym::before);
    if (!until && items_[*stay].text.rfind("wait", 0) == 0)
      for (std::size_t k = *stay + 1; k < items_.size() && !until; ++k)
        if (items_[k].text == "for" && prop_before(k) && prop_after(k + 1))
          until = k;  // "wait at a for b"
    if (!until) return std::nullopt;
    auto a = prop_after(*stay + 1);
    auto b = prop_after(*until + 1);
    if (a && b && *a == *b && *stay > 0) {
      // "go to a and stay there until b": the place before "stay".
      if (auto before = prop_before(*stay)) a = before;
    }
    if (!a || !b || *a == *b) {
      // "until b, stay at a".
      if (b && *until < *stay) a = prop_after(*stay + 1);
      if (!a || !b || *a == *b) return std::nullopt;
    }
    Construction c;
    c.kind = Construction::Kind::wait;
    c.a = *a;
    c.b = *b;
    return c;
  }

  std::optional<std::vector<Construction>> read_avoid_until() const {
    if (props_.size() < 2) return std::nullopt;
    auto negp = find(Sym::neg);
    if (!negp) negp = find(Sym::never);
    if (!negp) negp = find(Sym::avoid);
    if (negp && negated_revisit(*negp)) return std::nullopt;  // "never return to a before b"
    auto only = find(Sym::only);
    auto after_pos = find(Sym::after);
    // "you can go to a only after b", "a may only be visited after b": a permission, no
    // obligation to visit.
    const bool permission = has_permission();
    // "once you have visited a, you can visit b", "after a you may go to b": a gate.
    auto gate = after_pos;
    if (!gate && (permission || only)) gate = find(Sym::once_conj);
    if ((only || permission) && gate && !negp) {
      // "visit b only after a", "only after a, visit b", "c only after b, b only after a".
      std::vector<Construction> out;
      std::vector<std::string> pending;
      for (std::size_t k = 0; k < items_.size(); ++k) {
        const Sym s = items_[k].sym;
        if (s == Sym::prop) {
          if (std::find(pending.begin(), pending.end(), items_[k].prop) == pending.end())
            pending.push_back(items_[k].prop);
        } else if (s == Sym::after || ((permission || only) && s == Sym::once_conj)) {
          auto release = prop_after(k + 1);
          if (!release) break;
          std::size_t r = k + 1;
          while (r < items_.size() && items_[r].sym != Sym::prop) ++r;
          std::erase(pending, *release);
          if (pending.empty()) {
            // "only after a, visit b": the places after the release, up to the next marker.
            for (std::size_t j = r + 1; j < items_.size() && items_[j].sym != Sym::after; ++j)
              if (items_[j].sym == Sym::prop) pending.push_back(items_[j].prop);
          }
          for (const auto& p : pending) {
            if (p == *release) continue;
            Construction c;
            c.kind = Construction::Kind::avoid_until;
            c.a = p;
            c.b = *release;
            out.push_back(c);
            if (permission) continue;
            Construction v;
            v.kind = Construction::Kind::visit;
            v.chain = {{p}};
            out.push_back(v);
          }
          pending.clear();
          k = r;
        }
      }
      if (out.empty()) return std::nullopt;
      return out;
    }
    if (!negp) return std::nullopt;
    if (!has(Sym::until) && !has(Sym::before)) return std::nullopt;
    // Every "x until/before y" pair: "do not visit b before a or c before b".
    std::vector<Construction> out;
    std::vector<std::string> pending;
    bool any_marker = false;
    std::size_t last_release = 0;
    for (std::size_t k = 0; k < items_.size(); ++k) {
      const Sym s = items_[k].sym;
      if (s == Sym::prop) {
        if (std::find(pending.begin(), pending.end(), items_[k].prop) == pending.end())
          pending.push_back(items_[k].prop);
      } else if (s == Sym::until || s == Sym::before) {
        auto release = prop_after(k + 1);
        if (!release) break;
        any_marker = true;
        last_release = k;
        if (pending.empty() && k < *negp) {
          // "until you reach b, do not go to a"
          pending = props_in(*negp, items_.size());
        }
        for (const auto& p : pending) {
          if (p == *release) continue;
          Construction c;
          c.kind = Construction::Kind::avoid_until;
          c.a = p;
          c.b = *release;
          out.push_back(c);
        }
        pending.clear();
        // Skip the release itself.
        while (k + 1 < items_.size() && items_[k + 1].sym != Sym::prop) ++k;
        ++k;
      }
    }
    if (!any_marker || out.empty()) return std::nullopt;
    // "do not go to b until a, then go to b", "..., eventually go to b": places named after
    // the last release are visited.
    // Only an obligation: a "then" or a verb of visiting after the release, no negation and
    // no permission ("then you may go to a" is no obligation).
    if (!pending.empty()) {
      bool visit_word = false, blocked = false;
      for (std::size_t j = last_release + 1; j < items_.size(); ++j) {
        const Sym t = items_[j].sym;
        const std::string& w = items_[j].text;
        if (t == Sym::then || t == Sym::visit) visit_word = true;
        if (t == Sym::neg || t == Sym::never || t == Sym::avoid || w == "may" || w == "can" ||
            w == "could" || w == "might" || w == "allowed" || w == "permitted" || w == "fine" ||
            w == "free" || w == "allowed to" || w == "permitted to" || w == "able to" ||
            w == "you are allowed to" || w == "okay" || w == "ok")
          blocked = true;
      }
      if (visit_word && !blocked) {
        Construction v;
        v.kind = Construction::Kind::visit;
        v.chain = {pending};
        out.push_back(v);
      }
    }
    return out;
  }

  std::optional<std::vector<Construction>> read_avoid() const {
    std::optional<std::size_t> negp;
    for (std::size_t k = 0; k < items_.size(); ++k) {
      const Sym s = items_[k].sym;
      if (s == Sym::neg || s == Sym::never || s == Sym::avoid) {
        negp = k;
        break;
      }
    }
    if (!negp) return std::nullopt;
    std::vector<std::string> before = props_in(0, *negp);
    std::vector<std::string> after = props_in(*negp, items_.size());
    if (negated_revisit(*negp)) {
      // The places revisited: up to "before b" / "until b".
      std::size_t end = *negp + 1;
      while (end < items_.size() && items_[end].sym != Sym::before &&
             items_[end].sym != Sym::until && items_[end].sym != Sym::stop)
        ++end;
      after = props_in(*negp, end);
      // "..., without returning to any previous location": every place named before.
      if (after.empty()) after = before;
    }
    if (negated_revisit(*negp) && !after.empty()) {
      // "without revisiting a", "never return to a", "do not visit a again": a is one
      // visit (a strict tour when the places are ordered).
      std::vector<Construction> out;
      if (auto seq = read_sequence()) {
        out.push_back(*seq);
      } else if (!before.empty()) {
        Construction v;
        v.kind = Construction::Kind::visit;
        v.chain = {before};
        out.push_back(v);
      }
      for (const auto& p : after) {
        Construction c;
        c.kind = Construction::Kind::count;
        c.chain = {{p}};
        c.max = 1;
        c.once_mark = true;
        out.push_back(c);
      }
      return out;
    }
    if (after.empty()) {
      // "a is to be avoided", "a: never".
      after = before;
      before.clear();
    }
    std::vector<Construction> out;
    Construction c;
    c.kind = Construction::Kind::avoid;
    c.chain = {after};
    out.push_back(c);
    if (!before.empty()) {
      Construction v;
      v.kind = Construction::Kind::visit;
      v.chain = {before};
      out.push_back(v);
    }
    return out;
  }

  std::optional<Construction> read_sequence() const {
    if (props_.size() < 2) return std::nullopt;
    if (!any_of({Sym::then, Sym::after, Sym::before, Sym::in_order, Sym::first, Sym::until,
                 Sym::preceded}))
      return std::nullopt;
    // "before going to b, go to a": a leading "before" clause names the later places.
    {
      std::optional<std::size_t> lead;
      for (std::size_t k = 0; k < items_.size() && !lead; ++k) {
        if (items_[k].sym == Sym::before) lead = k;
        if (items_[k].sym == Sym::prop) break;
      }
      if (lead) {
        std::size_t comma = *lead + 1;
        while (comma < items_.size() && items_[comma].sym != Sym::comma) ++comma;
        auto later = props_in(*lead + 1, comma);
        auto earlier = props_in(comma, items_.size());
        std::erase_if(earlier, [&later](const std::string& p) {
          return std::find(later.begin(), later.end(), p) != later.end();
        });
        if (!later.empty() && !earlier.empty()) {
          Construction c;
          c.kind = Construction::Kind::sequence;
          c.chain = {earlier, later};
          c.ordered = true;
          return c;
        }
      }
    }
    // "go to b, making sure you have gone to a first": a place marked first that is not
    // named first comes before the others.
    for (std::size_t k = 1; k < items_.size(); ++k) {
      if (items_[k].sym != Sym::first || has(Sym::then) || has(Sym::before) || has(Sym::after))
        continue;
      std::size_t j = k;
      while (j > 0 && is_light(items_[j - 1].sym) && items_[j - 1].sym != Sym::word) --j;
      if (j == 0 || items_[j - 1].sym != Sym::prop || items_[j - 1].prop == props_[0]) continue;
      Construction c;
      c.kind = Construction::Kind::sequence;
      std::vector<std::string> rest;
      for (const auto& p : props_)
        if (p != items_[j - 1].prop) rest.push_back(p);
      c.chain = {{items_[j - 1].prop}, rest};
      c.ordered = true;
      return c;
    }
    // Segments between order words; each order word relates its neighbours.
    struct Segment {
      std::vector<std::string> props;
      Sym link = Sym::then;  // how this segment relates to the previous one
    };
    std::vector<Segment> segs(1);
    bool positive_before = false;
    for (std::size_t k = 0; k < items_.size(); ++k) {
      const Sym s = items_[k].sym;
      if (s == Sym::then && k > 0 && items_[k - 1].sym == Sym::only) positive_before = true;
      // if (s == Sym::in_order) positive_before = true;
      if (s == Sym::then || s == Sym::after || s == Sym::before || s == Sym::until ||
          s == Sym::preceded) {
        if (!segs.back().props.empty()) segs.push_back({});
        segs.back().link = s == Sym::until ? Sym::before : s == Sym::preceded ? Sym::after : s;
        if (s == Sym::before) positive_before = true;
      } else if (s == Sym::prop) {
        auto& ps = segs.back().props;
        if (std::find(ps.begin(), ps.end(), items_[k].prop) == ps.end())
          ps.push_back(items_[k].prop);
      }
    }
    if (segs.back().props.empty()) segs.pop_back();
    // "visit a, b and c, then d", "go to a, then b, c and d": a list in a chain of "then"s is
    // visited in the order of mention (a set only next to "before"/"after": "a and b
    // before c"), unless the list is marked free ("a and b in any order, then c").
    {
      std::vector<Segment> split;
      for (std::size_t i = 0; i < segs.size(); ++i) {
        const bool then_link =
            segs[i].link == Sym::then && (i + 1 >= segs.size() || segs[i + 1].link == Sym::then);
        const bool first_then = i == 0 && segs.size() > 1 && segs[1].link == Sym::then;
        if (segs[i].props.size() > 1 && (then_link || first_then) && !has(Sym::each) &&
            !free_order_) {
          for (std::size_t j = 0; j < segs[i].props.size(); ++j)
            split.push_back({{segs[i].props[j]}, j == 0 ? segs[i].link : Sym::then});
        } else {
          split.push_back(segs[i]);
        }
      }
      segs = std::move(split);
    }
    std::vector<std::vector<std::string>> chain;
    // Build the time order: "then"/"before" append after the previous segment, "after"
    // puts the segment before it (when the "after" segment is not the first one).
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      if (i > 0 && segs[i].link == Sym::after) {
        auto it = std::find(order.begin(), order.end(), i - 1);
        order.insert(it, i);
      } else {
        order.push_back(i);
      }
    }
    for (std::size_t i : order) chain.push_back(segs[i].props);
    if (chain.size() == 1) {
      // "a and b in this order", "a and b, after that": the order of mention.
      chain.clear();
      for (const auto& p : props_) chain.push_back({p});
    }
    // A place mentioned twice keeps its first position.
    std::set<std::string> seen;
    std::vector<std::vector<std::string>> clean;
    for (auto& set : chain) {
      std::vector<std::string> s;
      for (auto& p : set)
        if (seen.insert(p).second) s.push_back(p);
      if (!s.empty()) clean.push_back(std::move(s));
    }
    if (clean.size() < 2) {
      // "visit both a and b, with a visited before b": the relation stated last wins.
      seen.clear();
      clean.clear();
      for (std::size_t i = chain.size(); i-- > 0;) {
        std::vector<std::string> s;
        for (auto& p : chain[i])
          if (seen.insert(p).second) s.push_back(p);
        if (!s.empty()) clean.insert(clean.begin(), std::move(s));
      }
    }
    if (clean.size() < 2) return std::nullopt;
    Construction c;
    c.kind = Construction::Kind::sequence;
    c.chain = std::move(clean);
    c.ordered = positive_before;
    return c;
  }

  const std::vector<Item>& items_;
  bool free_order_ = false;
  std::vector<std::size_t> positions_;
  std::vector<std::string> props_;
};

/// "go to a while avoiding b and c, then go to b while avoiding c, then go to c": a place
/// avoided and visited later in the same command is avoided only until the place being
/// visited while avoiding it (of the same statement, else the one visited just before; else
/// the next one visited): `!b U a`, not `G !b` (which the later visit contradicts).
inline void scope_avoidance(std::vector<Construction>& cs) {
  using K = Construction::Kind;
  auto visited_places = [](const Construction& c) {
    std::vector<std::string> out;
    if (c.kind == K::visit && !c.disjunctive) out = c.chain[0];
    if (c.kind == K::sequence)
      for (const auto& set : c.chain) out.insert(out.end(), set.begin(), set.end());
    if (c.kind == K::avoid_until) out.push_back(c.b);
    if (c.kind == K::wait) out.push_back(c.b);
    if (c.kind == K::count && (c.min >= 1 || c.once_mark)) out.push_back(c.chain[0][0]);
    return out;
  };
  std::vector<Construction> added;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (cs[i].kind != K::avoid) continue;
    std::vector<std::string> keep;
    for (const auto& x : cs[i].chain[0]) {
      bool later = false;
      for (std::size_t j = 0; j < cs.size() && !later; ++j) {
        if (cs[j].statement <= cs[i].statement || j == i) continue;
        const auto v = visited_places(cs[j]);
        later = std::find(v.begin(), v.end(), x) != v.end();
      }
      std::optional<std::string> target;
      auto pick = [&](const Construction& c) {
        const auto v = visited_places(c);
        for (std::size_t k = v.size(); k-- > 0;)
          if (v[k] != x) return std::optional<std::string>(v[k]);
        return std::optional<std::string>();
      };
      if (later) {
        for (std::size_t j = 0; j < cs.size() && !target; ++j)
          if (j != i && cs[j].statement == cs[i].statement) target = pick(cs[j]);
        for (std::size_t j = i; j-- > 0 && !target;)
          if (cs[j].statement < cs[i].statement) target = pick(cs[j]);
        for (std::size_t j = i + 1; j < cs.size() && !target; ++j)
          if (cs[j].statement > cs[i].statement) {
            const auto v = visited_places(cs[j]);
            for (const auto& p : v)
              if (p != x) {
                target = p;
                break;
              }
          }
      }
      bool earlier = false;
      if (!later)
        for (std::size_t j = 0; j < cs.size() && !earlier; ++j) {
          if (cs[j].statement >= cs[i].statement) continue;
          const auto v = visited_places(cs[j]);
          earlier = std::find(v.begin(), v.end(), x) != v.end();
        }
      if (earlier) {
        // "go to a, then go to b while avoiding a": a is not visited again before b.
        for (std::size_t j = 0; j < cs.size() && !target; ++j)
          if (j != i && cs[j].statement == cs[i].statement) target = pick(cs[j]);
        for (std::size_t j = i; j-- > 0 && !target;)
          if (cs[j].statement + 1 == cs[i].statement) target = pick(cs[j]);
        if (target) {
          Construction o;
          o.kind = K::once_before;
          o.a = x;
          o.b = *target;
          added.push_back(o);
          continue;
        }
      }
      if (!target) {
        keep.push_back(x);
        continue;
      }
      Construction u;
      u.kind = K::avoid_until;
      u.a = x;
      u.b = *target;
      added.push_back(u);
    }
    cs[i].chain[0] = keep;
  }
  std::erase_if(cs, [](const Construction& c) { return c.kind == K::avoid && c.chain[0].empty(); });
  cs.insert(cs.end(), added.begin(), added.end());
}

/// "go to a while avoiding b. then go to b": a visit that starts with "then" continues the
/// last sequence (or visit) before it, unless it names a place of it.
inline void continue_sequences(std::vector<Construction>& cs) {
  using K = Construction::Kind;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (!cs[i].continues) continue;
    cs[i].continues = false;
    const std::string p = cs[i].chain[0][0];
    const bool counted = cs[i].kind == K::count;
    for (std::size_t j = i; j-- > 0;) {
      auto& prev = cs[j];
      if (prev.kind == K::count && prev.once_mark) {
        // "go to a exactly once while avoiding b, then go to b": a sequence from a (the
        // count makes it strict in compose).
        if (prev.chain[0][0] == p) break;
        Construction seq;
        seq.kind = K::sequence;
        seq.chain = {{prev.chain[0][0]}, {p}};
        if (counted)
          cs.insert(cs.begin() + static_cast<std::ptrdiff_t>(i), seq);
        else
          cs[i] = seq;
        ++i;
        break;
      }
      if (!((prev.kind == K::visit && !prev.disjunctive) || prev.kind == K::sequence)) continue;
      bool named = false;
      for (const auto& set : prev.chain)
        named = named || std::find(set.begin(), set.end(), p) != set.end();
      if (named) break;
      if (prev.kind == K::visit) {
        prev.kind = K::sequence;
        prev.chain = {prev.chain[0]};
      }
      prev.chain.push_back({p});
      if (!counted) {
        cs.erase(cs.begin() + static_cast<std::ptrdiff_t>(i));
        --i;
      }
      break;
    }
  }
}

/// Composes the statements' constructions into one formula (see the file comment).
inline ltl::Formula compose(std::vector<Construction> cs) {
  using K = Construction::Kind;
  // "visit a then b, never return to a": a place of a sequence marked as one visit makes
  // the sequence a strict tour.
  for (const auto& m : cs) {
    if (m.kind != K::count || !m.once_mark) continue;
    for (auto& c : cs) {
      if (c.kind != K::sequence || c.chain.size() < 2) continue;
      for (std::size_t i = 0; i + 1 < c.chain.size(); ++i)
        if (std::find(c.chain[i].begin(), c.chain[i].end(), m.chain[0][0]) != c.chain[i].end())
          c.ordered = c.strict = true;
    }
  }
  std::vector<ltl::Formula> parts;
  // Order edges of tours: x before y.
  std::vector<std::pair<std::string, std::string>> edges;
  std::vector<std::string> nodes;
  auto node = [&nodes](const std::string& p) {
    if (std::find(nodes.begin(), nodes.end(), p) == nodes.end()) nodes.push_back(p);
  };
  std::size_t avoid_until_count = 0;
  bool strict_tour = false;
  for (const auto& c : cs) {
    if (c.kind == K::avoid_until) {
      ++avoid_until_count;
      node(c.b);
      node(c.a);
      edges.emplace_back(c.b, c.a);
    }
    if (c.kind == K::sequence && (c.ordered || c.strict)) {
      for (std::size_t i = 0; i + 1 < c.chain.size(); ++i)
        for (const auto& x : c.chain[i])
          for (const auto& y : c.chain[i + 1]) {
            node(x);
            node(y);
            edges.emplace_back(x, y);
          }
      strict_tour = strict_tour || c.strict;
    }
  }
  std::set<std::string> once_marked;
  for (const auto& c : cs)
    if (c.kind == K::count && c.once_mark && !edges.empty() &&
        std::find(nodes.begin(), nodes.end(), c.chain[0][0]) != nodes.end())
      once_marked.insert(c.chain[0][0]);
  if (!once_marked.empty()) strict_tour = true;
  const bool tour = strict_tour || avoid_until_count >= 2 ||
                    std::any_of(cs.begin(), cs.end(), [](const Construction& c) {
                      return c.kind == K::sequence && (c.ordered || c.strict);
                    });
  if (tour && !edges.empty()) {
    parts.push_back(build::tour(nodes, edges, strict_tour));
  } else {
    for (const auto& c : cs)
      if (c.kind == K::avoid_until) parts.push_back(ltl::until(!build::ap(c.a), build::ap(c.b)));
  }
  for (const auto& c : cs) {
    switch (c.kind) {
      case K::avoid_until:
        break;
      case K::once_before: {
        const auto x = build::ap(c.a);
        parts.push_back(ltl::until(!x, ltl::until(x, ltl::until(!x, build::ap(c.b)))));
        break;
      }
      case K::visit: {
        std::vector<ltl::Formula> fs;
        for (const auto& p : c.chain[0]) fs.push_back(ltl::finally(build::ap(p)));
        parts.push_back(c.disjunctive ? ltl::disjunction(fs) : ltl::conjunction(fs));
        break;
      }
      case K::sequence:
        if (!(tour && (c.ordered || c.strict))) parts.push_back(build::sequence(c.chain, 0));
        break;
      case K::avoid:
        for (const auto& p : c.chain[0]) parts.push_back(ltl::globally(!build::ap(p)));
        break;
      case K::patrol:
        for (const auto& p : c.chain[0]) parts.push_back(ltl::globally(ltl::finally(build::ap(p))));
        break;
      case K::count:
        if (once_marked.count(c.chain[0][0]) == 0)
          parts.push_back(build::count(build::ap(c.chain[0][0]), c.min, c.max));
        break;
      case K::wait:
        parts.push_back(ltl::until(build::ap(c.a), build::ap(c.b)));
        break;
      case K::reaction: {
        using R = Construction::Response;
        const auto a = build::ap(c.a);
        for (const auto& r : c.responses) {
          const auto b = build::ap(r);
          switch (c.response) {
            case R::eventually:
              parts.push_back(ltl::globally(ltl::implies(a, ltl::finally(b))));
              break;
            case R::next:
              parts.push_back(ltl::globally(ltl::implies(a, ltl::next(b))));
              break;
            case R::avoid_after:
              parts.push_back(ltl::globally(ltl::implies(a, ltl::next(ltl::globally(!b)))));
              break;
            case R::iff_next:
              parts.push_back(ltl::globally(ltl::equiv(a, ltl::next(b))));
              break;
            case R::iff_eventually:
              parts.push_back(ltl::globally(ltl::equiv(a, ltl::finally(b))));
              break;
            case R::before_next:
              parts.push_back(ltl::globally(ltl::implies(ltl::next(b), a)));
              break;
          }
        }
        break;
      }
    }
  }
  return ltl::conjunction(parts);
}

/// Finds a word in a place slot that is not a name of the vocabulary ("go to the garage").
/// With an empty vocabulary, such words become propositions instead (joined by '_').
inline void ground_slots(std::vector<Item>& items, const std::vector<std::string>& vocabulary,
                         std::string_view text) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    // A run of unknown words (with a vocabulary) or of unknown words and place nouns (without
    // one: "the server room" is the proposition server_room).
    if (items[k].sym != Sym::word && !(vocabulary.empty() && items[k].sym == Sym::place_noun))
      continue;
    std::optional<Sym> prev;
    bool after_article = false;
    for (std::size_t j = k; j-- > 0;) {
      const Sym s = items[j].sym;
      if (s == Sym::article || s == Sym::place_noun) {
        after_article = true;
        continue;
      }
      prev = s;
      break;
    }
    std::size_t end = k;
    while (end < items.size() && (items[end].sym == Sym::word || items[end].sym == Sym::place_noun))
      ++end;
    const std::optional<Sym> next =
        end < items.size() ? std::optional<Sym>(items[end].sym) : std::nullopt;
    const bool verb_slot =
        prev && (*prev == Sym::prep || *prev == Sym::visit || *prev == Sym::revisit ||
                 *prev == Sym::avoid || *prev == Sym::stay || *prev == Sym::leave);
    // After a connective, a bare unknown word is more likely a verb ("and return"): with a
    // vocabulary it is a name only after an article ("and the garage").
    const bool list_slot =
        prev && (vocabulary.empty() || after_article) &&
        (*prev == Sym::then || *prev == Sym::and_ || *prev == Sym::comma || *prev == Sym::until ||
         *prev == Sym::before || *prev == Sym::after || *prev == Sym::or_);
    const bool next_is_boundary =
        !next || *next == Sym::stop || *next == Sym::comma || *next == Sym::and_ ||
        *next == Sym::or_ || *next == Sym::then || *next == Sym::but_ || *next == Sym::until ||
        *next == Sym::before || *next == Sym::after || *next == Sym::number ||
        *next == Sym::times || *next == Sym::at_least || *next == Sym::at_most ||
        *next == Sym::exactly || *next == Sym::repeat || *next == Sym::immediately;
    // Only the last word of a noun phrase is a name: "go to the garage", "then the garage."
    // Adverbs (-ly) and participles (-ed, -ing) are never names.
    const std::string& last = items[end - 1].text;
    auto ends_with = [&last](std::string_view suf) {
      return last.size() > suf.size() + 2 &&
             last.compare(last.size() - suf.size(), suf.size(), suf) == 0;
    };
    if (ends_with("ly") || ends_with("ed") || ends_with("ing")) continue;
    if (!((verb_slot || list_slot) && next_is_boundary)) continue;
    if (!vocabulary.empty()) {
      std::string words;
      for (std::size_t j = k; j < end; ++j) words += (j > k ? " " : "") + items[j].text;
      throw TranslationError(std::string(text), "\"" + words + "\" (column " +
                                                    std::to_string(items[k].column) +
                                                    ") is not a name of the vocabulary (" +
                                                    vocabulary_list(vocabulary) + ")");
    }
    std::string name;
    for (std::size_t j = k; j < end; ++j) name += (j > k ? "_" : "") + items[j].text;
    items[k].sym = Sym::prop;
    items[k].prop = name;
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(k + 1),
                items.begin() + static_cast<std::ptrdiff_t>(end));
  }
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

/// A place the text leaves implicit ("stay there", "..., but not more than 3 times"), read
/// as if named at `column`.
inline Item place_item(const std::string& name, std::size_t column) {
  Item it;
  it.sym = Sym::prop;
  it.prop = name;
  it.text = name;
  it.column = column;
  return it;
}

/// Translates a command (see the file comment).
/// In a household vocabulary (one with tasks or objects), a command that keeps out of a place
/// "on the way" or returns to a place ("..., then come back to room 1") is the grammar's
/// (nl/grammar/reader.hpp): its reading, or its refusal. This reader reads "on the way" as
/// for ever and drops a return. Letters and places alone (the navigation sets) stay here.
inline std::optional<ltl::Formula> household_route(std::string_view text,
                                                   const std::vector<std::string>& names) {
  thread_local std::vector<std::string> cached_names;
  thread_local Vocabulary cached;
  if (names != cached_names) {
    cached = Vocabulary::from_names(names);
    cached_names = names;
  }
  if (cached.names(EntryKind::task).empty() && cached.names(EntryKind::object).empty())
    return std::nullopt;
  const grammar::Lexed lx = grammar::lex_command(text, cached);
  const bool marker = std::any_of(lx.edges.begin(), lx.edges.end(), [](const grammar::LexEdge& e) {
    return e.term == static_cast<int>(grammar::Term::on_the_way) ||
           e.term == static_cast<int>(grammar::Term::go_back);
  });
  if (!marker) return std::nullopt;
  return grammar::read_command(text, cached).best.formula;
}

inline ltl::Formula translate_command(std::string_view text,
                                      const std::vector<std::string>& vocabulary) {
  if (auto routed = household_route(text, vocabulary)) return *routed;
  std::vector<Item> items = lex_text(text, vocabulary, command_lexicon());
  // A count builds a formula of its size (and an automaton of about as many states): large
  // counts are refused, not built for seconds.
  for (const auto& it : items)
    if (it.sym == Sym::number && it.value > max_offline_count)
      throw TranslationError(std::string(text), "the count " + std::to_string(it.value) +
                                                    " (column " + std::to_string(it.column) +
                                                    ") is more than the offline translator " +
                                                    "counts (at most " +
                                                    std::to_string(max_offline_count) + ")");
  resolve_never_stop(items);
  resolve_free_order(items);
  resolve_once(items);
  ground_slots(items, vocabulary, text);
  std::vector<Construction> all;
  auto stmts = split_statements(items);
  std::vector<std::string> named;  // every place of the command, in order of mention
  for (const auto& it : items)
    if (it.sym == Sym::prop && std::find(named.begin(), named.end(), it.prop) == named.end())
      named.push_back(it.prop);
  bool ordered_all = false;  // "never visit a place out of order"
  bool strict_all = false;   // "visit each place only once", "never revisit any of them"
  std::string last_prop;     // of the statements read so far
  std::vector<std::string> only_as_response;  // "never go to b otherwise"
  bool patrol_all = false;                    // "..., and repeat forever"
  bool order_visits = false;                  // "in this order:" with no place
  std::size_t stmt_index = 0;
  // Marks the constructions read since the last call with the statement they came from.
  auto stamp = [&all, &stmt_index] {
    for (auto& c : all)
      if (c.statement == 0) c.statement = stmt_index;
  };
  for (auto& stmt : stmts) {
    stamp();
    ++stmt_index;
    auto has = [&stmt](Sym sym) {
      return std::any_of(stmt.begin(), stmt.end(), [sym](const Item& i) { return i.sym == sym; });
    };
    std::vector<std::string> props;
    for (const auto& it : stmt)
      if (it.sym == Sym::prop && std::find(props.begin(), props.end(), it.prop) == props.end())
        props.push_back(it.prop);
    const bool negated = has(Sym::neg) || has(Sym::never) || has(Sym::avoid);
    // "do not go to b until then", "..., not before that": the release is the place of the
    // statement before.
    if (negated && !last_prop.empty() && !props.empty())
      for (std::size_t k = 0; k < stmt.size(); ++k) {
        if (stmt[k].sym != Sym::until && stmt[k].sym != Sym::before) continue;
        std::size_t j = k + 1;
        while (j < stmt.size() && stmt[j].sym != Sym::prop && stmt[j].sym != Sym::then &&
               stmt[j].sym != Sym::stop && stmt[j].sym != Sym::comma)
          ++j;
        if (j >= stmt.size() || stmt[j].sym != Sym::prop) {
          Item release = stmt[k];
          release.sym = Sym::prop;
          release.prop = last_prop;
          if (j < stmt.size() && stmt[j].sym == Sym::then)
            stmt[j] = release;
          else
            stmt.insert(stmt.begin() + static_cast<std::ptrdiff_t>(k + 1), release);
          if (std::find(props.begin(), props.end(), last_prop) == props.end())
            props.push_back(last_prop);
          break;
        }
      }
    // "stay at a and do not leave before b", "go to a and stay there until b": the place
    // held is the one named before.
    if (props.size() == 1 && ((negated && has(Sym::leave)) || has(Sym::stay)) &&
        !last_prop.empty() && last_prop != props[0] && (has(Sym::until) || has(Sym::before))) {
      for (std::size_t k = 0; k < stmt.size(); ++k)
        if (stmt[k].sym == Sym::leave || stmt[k].sym == Sym::stay) {
          stmt.insert(stmt.begin() + static_cast<std::ptrdiff_t>(k + 1),
                      place_item(last_prop, stmt[k].column));
          props.insert(props.begin(), last_prop);
          break;
        }
    }
    // "..., and never go to b otherwise", "never visit b at any other time": b only as the
    // response of a reaction (see below).
    if (negated && props.size() <= 1) {
      bool otherwise = false;
      for (std::size_t k = 0; k < stmt.size(); ++k) {
        const std::string& w = stmt[k].text;
        otherwise = otherwise || w == "otherwise" || w == "else" ||
                    w.find("other time") != std::string::npos ||
                    ((w == "other" || w == "any other") && k + 1 < stmt.size() &&
                     (stmt[k + 1].text == "time" || stmt[k + 1].text == "times" ||
                      stmt[k + 1].text == "case" || stmt[k + 1].text == "cases" ||
                      stmt[k + 1].text == "moment"));
      }
      if (otherwise) {
        only_as_response.push_back(props.empty() ? std::string() : props[0]);
        continue;
      }
    }
    // "go to a, but not before c": the place a negated release is said of is the one
    // named last.
    if (negated && !last_prop.empty() && !props.empty()) {
      std::size_t k = 0;
      while (k < stmt.size() && is_light(stmt[k].sym)) ++k;
      std::size_t release = k + 2;  // "not until (you visit) a"
      while (release < stmt.size() &&
             (is_light(stmt[release].sym) || stmt[release].sym == Sym::visit) &&
             stmt[release].sym != Sym::prop)
        ++release;
      if (release < stmt.size() && (stmt[k].sym == Sym::neg || stmt[k].sym == Sym::never) &&
          (stmt[k + 1].sym == Sym::before || stmt[k + 1].sym == Sym::until) &&
          stmt[release].sym == Sym::prop && stmt[release].prop != last_prop) {
        Item subject = stmt[release];
        subject.prop = last_prop;
        subject.text = last_prop;
        stmt.insert(stmt.begin() + static_cast<std::ptrdiff_t>(k + 1), subject);
        props.insert(props.begin(), last_prop);
      }
    }
    // "b after h, not before", "do not visit c or d early": a negated release that names
    // no place, at the end, is the order of the places named (every place in its turn).
    if (negated && !props.empty()) {
      std::size_t end = stmt.size();
      while (end > 0 && (is_light(stmt[end - 1].sym) || stmt[end - 1].sym == Sym::comma)) --end;
      if (end > 0 && (stmt[end - 1].sym == Sym::before || stmt[end - 1].sym == Sym::until)) {
        const std::string& w = stmt[end - 1].text;
        const bool early_word = w.find("early") != std::string::npos ||
                                w.find("soon") != std::string::npos ||
                                w.find("turn") != std::string::npos || w == "prematurely" ||
                                w == "ahead of time" || w.find("other way") != std::string::npos ||
                                w == "vice versa" || w.find("reverse") != std::string::npos ||
                                w.find("opposite") != std::string::npos || w == "backwards";
        std::size_t negp = end - 1;
        while (negp > 0 && is_light(stmt[negp - 1].sym)) --negp;
        const bool not_before =
            negp > 0 && (stmt[negp - 1].sym == Sym::neg || stmt[negp - 1].sym == Sym::never);
        if (not_before && !early_word && !last_prop.empty()) {
          // "b after h, not before": the relation before it, ordered.
          stmt.resize(negp - 1);
          ordered_all = true;
        } else if (early_word) {
          // "go to b, a and c in order, do not visit a or c early": the head alone.
          std::size_t neg_at = end - 1;
          while (neg_at > 0 && stmt[neg_at].sym != Sym::neg && stmt[neg_at].sym != Sym::never &&
                 stmt[neg_at].sym != Sym::avoid)
            --neg_at;
          ordered_all = true;
          const bool head =
              std::any_of(stmt.begin(), stmt.begin() + static_cast<std::ptrdiff_t>(neg_at),
                          [](const Item& i) { return i.sym == Sym::prop; });
          if (!head) continue;
          stmt.resize(neg_at);
          props.clear();
          for (const auto& it : stmt)
            if (it.sym == Sym::prop &&
                std::find(props.begin(), props.end(), it.prop) == props.end())
              props.push_back(it.prop);
        }
      }
    }
    // "visit h, c and b in this order without visiting any place early", "go to a, b, c in
    // order, no revisits": a negated tail that names no place constrains every place named
    // before it (the order, or one visit each); the places are read without it.
    if (negated && !props.empty()) {
      std::size_t negp = 0;
      while (negp < stmt.size() && stmt[negp].sym != Sym::neg && stmt[negp].sym != Sym::never &&
             stmt[negp].sym != Sym::avoid)
        ++negp;
      bool tail_props = false, order_cue = false, once_cue = false;
      for (std::size_t k = negp; k < stmt.size(); ++k) {
        const Sym s = stmt[k].sym;
        tail_props = tail_props || s == Sym::prop;
        order_cue = order_cue || s == Sym::before || s == Sym::until || s == Sym::in_order ||
                    s == Sym::first || s == Sym::preceded || s == Sym::after;
        once_cue = once_cue || s == Sym::revisit || (s == Sym::repeat && stmt[k].text == "again") ||
                   (s == Sym::number && stmt[k].value == 1 && stmt[k].text != "one") ||
                   (s == Sym::at_least && stmt[k].value == 2) ||
                   (s == Sym::number && stmt[k].value == 2) ||
                   (s == Sym::repeat && stmt[k].text.rfind("repeat", 0) == 0);
      }
      bool head_props = false;
      for (std::size_t k = 0; k < negp; ++k) head_props = head_props || stmt[k].sym == Sym::prop;
      if (head_props && !tail_props && (order_cue || once_cue)) {
        if (once_cue)
          strict_all = true;
        else
          ordered_all = true;
        stmt.resize(negp);
      }
    }
    // "visit a, but not more than 3 times", "go to a, and do so at least twice": a count
    // with no place qualifies the visit of the one place named.
    if (props.empty() && named.size() == 1 &&
        std::any_of(stmt.begin(), stmt.end(), [](const Item& i) {
          return i.sym == Sym::at_least || i.sym == Sym::at_most || i.sym == Sym::exactly ||
                 i.sym == Sym::more_than || i.sym == Sym::fewer_than || i.sym == Sym::times ||
                 (i.sym == Sym::number && (i.text == "twice" || i.text == "thrice"));
        })) {
      const Item place = place_item(named[0], stmt.empty() ? 0 : stmt.front().column);
      std::vector<Item> counted = stmt;
      std::size_t at = 0;
      while (at < counted.size() && (is_light(counted[at].sym) || counted[at].sym == Sym::visit ||
                                     counted[at].sym == Sym::neg || counted[at].sym == Sym::never ||
                                     counted[at].sym == Sym::and_ || counted[at].sym == Sym::but_))
        ++at;
      counted.insert(counted.begin() + static_cast<std::ptrdiff_t>(at), place);
      auto cs = StatementReader(counted).read();
      if (!cs.empty() && cs[0].kind == Construction::Kind::count) {
        std::erase_if(all, [&named](const Construction& c) {
          return c.kind == Construction::Kind::visit && c.chain[0].size() == 1 &&
                 c.chain[0][0] == named[0];
        });
        all.insert(all.end(), cs.begin(), cs.end());
        continue;
      }
    }
    // "a, b and c are dangerous: do not go there": a prohibition with no place, after places
    // named without a verb, avoids them.
    if (props.empty() && negated && stmt_index >= 2 && !all.empty() &&
        all.back().kind == Construction::Kind::visit && !all.back().disjunctive &&
        !has(Sym::before) && !has(Sym::until) && !has(Sym::after) && !has(Sym::in_order)) {
      const auto& prev = stmts[stmt_index - 2];
      const bool verb = std::any_of(prev.begin(), prev.end(), [](const Item& i) {
        return i.sym == Sym::visit || i.sym == Sym::stay || i.sym == Sym::revisit ||
               i.sym == Sym::repeat;
      });
      if (!verb) {
        all.back().kind = Construction::Kind::avoid;
        continue;
      }
    }
    // "follow this exact order: a, b, c", "go to a. go to b. go to c. in that order": an order
    // with no place orders the visits of the statements next to it.
    if (props.empty() && !negated && has(Sym::in_order) &&
        std::none_of(stmt.begin(), stmt.end(), [](const Item& i) {
          return i.text.find("not") != std::string::npos ||
                 i.text.find("matter") != std::string::npos ||
                 i.text.find("any") != std::string::npos ||
                 i.text.find("up to") != std::string::npos;
        })) {
      order_visits = true;
      continue;
    }
    // "visit a, b and c, and repeat forever": a repetition with no place repeats the
    // visits named before it.
    if (props.empty() && !negated && (has(Sym::repeat) || has(Sym::always)) &&
        !has(Sym::once_conj) && !has(Sym::whenever)) {
      patrol_all = true;
      continue;
    }
    if (props.empty()) {
      // A constraint on every place named: "never visit a place out of order", "visit each
      // of them only once".
      bool once = false;
      for (std::size_t k = 0; k < stmt.size(); ++k) {
        const Item& i = stmt[k];
        // "at least once" is no "once": a visit, not one visit only.
        const bool at_least_before = k > 0 && stmt[k - 1].sym == Sym::at_least;
        once = once ||
               (i.sym == Sym::number && i.value == 1 && i.text != "one" && !at_least_before) ||
               i.sym == Sym::revisit || (i.sym == Sym::repeat && i.text == "again") ||
               (i.sym == Sym::at_least && i.value == 2);
      }
      // "do not visit any place twice", "no location may be visited twice": once each.
      const bool not_twice = negated && std::any_of(stmt.begin(), stmt.end(), [](const Item& i) {
                               return (i.sym == Sym::number && i.value == 2) ||
                                      (i.sym == Sym::repeat && i.text.rfind("repeat", 0) == 0);
                             });
      if (not_twice) strict_all = true;
      if (once && (negated || has(Sym::only) || has(Sym::exactly) || has(Sym::at_most)))
        strict_all = true;
      else if (once && has(Sym::each))
        strict_all = true;
      else if (negated && (has(Sym::before) || has(Sym::until) || has(Sym::in_order) ||
                           has(Sym::preceded) || has(Sym::after)))
        ordered_all = true;
      continue;
    }
    // "a must be visited first", "a comes first": before every other place named; "do not
    // go to b first": b is not the first of two places.
    if (props.size() == 1 && has(Sym::first) && !has(Sym::then) && !has(Sym::before) &&
        !has(Sym::after) && named.size() >= 2) {
      for (const auto& q : named) {
        if (q == props[0]) continue;
        if (negated && named.size() != 2) break;
        Construction c;
        c.kind = Construction::Kind::avoid_until;
        c.a = negated ? props[0] : q;
        c.b = negated ? q : props[0];
        all.push_back(c);
      }
      if (!negated) {
        Construction v;
        v.kind = Construction::Kind::visit;
        v.chain = {props};
        all.push_back(v);
      }
      last_prop = props.back();
      continue;
    }
    auto cs = StatementReader(stmt).read();
    // "go to a while avoiding b, then go to b": a statement that starts with "then" and
    // visits one place continues the last sequence (or visit) of the statements before.
    if (cs.size() == 1 &&
        ((cs[0].kind == Construction::Kind::visit && !cs[0].disjunctive) ||
         (cs[0].kind == Construction::Kind::count && cs[0].once_mark)) &&
        cs[0].chain[0].size() == 1) {
      std::size_t k = 0;
      while (k < stmt.size() && is_light(stmt[k].sym)) ++k;
      if (k < stmt.size() && stmt[k].sym == Sym::then) cs[0].continues = true;
    }
    all.insert(all.end(), cs.begin(), cs.end());
    for (const auto& it : stmt)
      if (it.sym == Sym::prop) last_prop = it.prop;
  }
  stamp();
  // "go to a and stay there until b": the stay (a U b) holds a from the start; the visit of
  // a is part of it.
  std::vector<std::string> held;
  for (const auto& w : all)
    if (w.kind == Construction::Kind::wait) held.push_back(w.a);
  std::erase_if(all, [&held](const Construction& c) {
    return c.kind == Construction::Kind::visit && !c.disjunctive && c.chain[0].size() == 1 &&
           std::find(held.begin(), held.end(), c.chain[0][0]) != held.end();
  });
  if (order_visits) {
    // The plain visits, in the order of mention, become one sequence.
    std::vector<std::string> places;
    std::size_t visits = 0;
    for (const auto& c : all)
      if (c.kind == Construction::Kind::visit && !c.disjunctive) {
        ++visits;
        places.insert(places.end(), c.chain[0].begin(), c.chain[0].end());
      }
    if (places.size() >= 2 && visits == all.size()) {
      Construction seq;
      seq.kind = Construction::Kind::sequence;
      for (const auto& p : places) seq.chain.push_back({p});
      seq.statement = stmt_index;
      all = {seq};
    }
  }
  if (patrol_all)
    for (auto& c : all)
      if ((c.kind == Construction::Kind::visit && !c.disjunctive) ||
          c.kind == Construction::Kind::sequence) {
        std::vector<std::string> places;
        for (const auto& set : c.chain) places.insert(places.end(), set.begin(), set.end());
        c.kind = Construction::Kind::patrol;
        c.chain = {places};
      }
  for (const auto& p : only_as_response) {
    bool used = false;
    for (auto& c : all)
      if (c.kind == Construction::Kind::reaction && (c.b == p || p.empty()) &&
          c.responses.size() == 1 && c.response == Construction::Response::next) {
        c.response = Construction::Response::iff_next;  // b exactly right after a
        used = true;
      }
    if (!used && !p.empty()) {
      Construction v;  // no reaction to restrict: the place is avoided
      v.kind = Construction::Kind::avoid;
      v.chain = {{p}};
      v.statement = stmt_index;
      all.push_back(v);
    }
  }
  scope_avoidance(all);
  continue_sequences(all);
  if (ordered_all || strict_all) {
    bool any_sequence = false;
    for (auto& c : all)
      if (c.kind == Construction::Kind::sequence) {
        any_sequence = true;
        c.ordered = true;
        c.strict = c.strict || strict_all;
      }
    if (!any_sequence)
      for (auto& c : all)
        if (c.kind == Construction::Kind::visit && !c.disjunctive && c.chain[0].size() >= 2) {
          std::vector<std::vector<std::string>> chain;
          for (const auto& p : c.chain[0]) chain.push_back({p});
          c.kind = Construction::Kind::sequence;
          c.chain = std::move(chain);
          c.ordered = true;
          c.strict = strict_all;
          break;
        }
  }
  if (all.empty())
    throw TranslationError(std::string(text), vocabulary.empty()
                                                  ? std::string("no place or task is named")
                                                  : "no place or task of the vocabulary (" +
                                                        vocabulary_list(vocabulary) + ") is named");
  return compose(all);
}

}  // namespace tandem::nl::detail
