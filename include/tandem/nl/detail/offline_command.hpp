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
///
/// Where each part is: the words and the names of the vocabulary found, and a word in a place
/// slot that names nothing, in `offline_text.hpp`; exceptions over a quantifier ("every place
/// except a") in `offline_exceptions.hpp`; the words it refuses rather than drop (a restart,
/// "not both", "or" with "and") in `offline_unsure.hpp`; the constructions and formula builders in
/// `offline_construction.hpp`; the passes before statements are read ("once", "never stop",
/// "in any order", the split) in `offline_statements.hpp`; a statement's queries in
/// `offline_statement.hpp`, its readers in `offline_read_reaction.hpp` (conditions, reactions,
/// waits) and `offline_read_visit.hpp` (counts, avoidance, sequences), tried in the table's
/// order by `offline_read.hpp`; composition in `offline_compose.hpp`. This header reads each
/// statement, qualifies the statements that name no place by the places named in the others,
/// and composes the command.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/detail/offline_compose.hpp>
#include <tandem/nl/detail/offline_construction.hpp>
#include <tandem/nl/detail/offline_exceptions.hpp>
#include <tandem/nl/detail/offline_read.hpp>
#include <tandem/nl/detail/offline_read_reaction.hpp>
#include <tandem/nl/detail/offline_read_visit.hpp>
#include <tandem/nl/detail/offline_statement.hpp>
#include <tandem/nl/detail/offline_statements.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/detail/offline_unsure.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::detail {

/// Translates a command by the constructions (see the file comment). In a household
/// vocabulary, `OfflineTranslator::read` gives the grammar the commands this reader reads
/// wrong ("on the way" kept for ever, a return dropped) before it asks here. `quantified` are
/// the names a quantifier ranges over ("every place except a"); empty: every name of
/// `vocabulary`.
inline ltl::Formula translate_constructions(std::string_view text,
                                            const std::vector<std::string>& vocabulary,
                                            const std::vector<std::string>& quantified = {}) {
  std::vector<Item> items = lex_text(text, vocabulary, command_lexicon());
  resolve_exceptions(items, quantified.empty() ? vocabulary : quantified, text);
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
  refuse_unsure(items, text);  // after "once" is read as a condition or a count
  resolve_on_the_way(items);
  resolve_pronoun_clauses(items);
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
  std::vector<Construction> optional_visits;  // "you may go to a": no obligation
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
    if (negated && !last_prop.empty() && !props.empty() &&
        std::find(props.begin(), props.end(), last_prop) == props.end())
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
    // "go to b, but stay out of it until you have reached c", "do not go there until a": the
    // place kept out of, named by a pronoun, is the one named before.
    if (negated && props.size() == 1 && !last_prop.empty() && last_prop != props[0]) {
      std::optional<std::size_t> negp, until, pronoun;
      for (std::size_t k = 0; k < stmt.size(); ++k) {
        const Sym t = stmt[k].sym;
        const std::string& w = stmt[k].text;
        if (!negp && (t == Sym::neg || t == Sym::never || t == Sym::avoid)) {
          negp = k;
          // "do not go there": the pronoun is in the phrase.
          if (t == Sym::avoid && w.size() > 6 && w.compare(w.size() - 6, 6, " there") == 0)
            pronoun = k + 1;
          continue;
        }
        if (negp && !until && (t == Sym::until || t == Sym::before)) until = k;
        if (negp && !until && !pronoun && (w == "it" || w == "there" || w == "one")) pronoun = k;
      }
      if (pronoun && until && stmt_has_prop_after(stmt, *until)) {
        const Item place = place_item(last_prop, stmt[*negp].column);
        if (*pronoun == *negp + 1 && stmt[*negp].sym == Sym::avoid)
          stmt.insert(stmt.begin() + static_cast<std::ptrdiff_t>(*pronoun), place);
        else
          stmt[*pronoun] = place;
        props.insert(props.begin(), last_prop);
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
        const bool early_word =
            w.find("early") != std::string::npos || w.find("soon") != std::string::npos ||
            w.find("turn") != std::string::npos || w == "prematurely" || w == "ahead of time" ||
            w.find("other way") != std::string::npos || w == "vice versa" ||
            w.find("reverse") != std::string::npos || w.find("opposite") != std::string::npos ||
            w == "backwards" || w.find("earlier") != std::string::npos ||
            w.find("ahead") != std::string::npos;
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
          // "..., do not visit any twice or early": one visit each, too.
          for (std::size_t k = neg_at; k < end; ++k)
            if ((stmt[k].sym == Sym::number && stmt[k].value == 2) || stmt[k].sym == Sym::revisit)
              strict_all = true;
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
                 (i.sym == Sym::number && (i.text == "twice" || i.text == "thrice" ||
                                           i.text.find("the once") != std::string::npos));
        })) {
      const Item place = place_item(named[0], stmt.empty() ? 0 : stmt.front().column);
      std::vector<Item> counted = stmt;
      std::size_t at = 0;
      while (at < counted.size() && (is_light(counted[at].sym) || counted[at].sym == Sym::visit ||
                                     counted[at].sym == Sym::neg || counted[at].sym == Sym::never ||
                                     counted[at].sym == Sym::and_ || counted[at].sym == Sym::but_))
        ++at;
      counted.insert(counted.begin() + static_cast<std::ptrdiff_t>(at), place);
      auto cs = read_statement(counted);
      if (!cs.empty() && cs[0].kind == Construction::Kind::count) {
        // "visit d, but never more than once": the visit asked for by a verb (with no modal:
        // "you can go to d, but only once at most" allows it; "b: one visit max." asks for
        // none) is one visit at least.
        const bool asked = std::any_of(all.begin(), all.end(), [&](const Construction& c) {
          if (c.kind != Construction::Kind::visit || c.disjunctive || c.chain[0].size() != 1 ||
              c.chain[0][0] != named[0] || c.statement < 1 || c.statement > stmts.size())
            return false;
          const auto& from = stmts[c.statement - 1];
          auto has_sym = [&from](Sym s) {
            return std::any_of(from.begin(), from.end(), [s](const Item& i) { return i.sym == s; });
          };
          return has_sym(Sym::visit) && !has_sym(Sym::modal);
        });
        if (asked && cs[0].min <= 0 && cs[0].max >= 1) cs[0].min = 1;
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
        all.push_back(construction_of(Construction::Kind::visit, props));
      }
      last_prop = props.back();
      continue;
    }
    // "the same goes for c": the construction of the statement before, of other places.
    const auto same_phrase = std::find_if(stmt.begin(), stmt.end(), [](const Item& i) {
      return i.sym == Sym::filler && command_lexicon().same_as_before.count(i.text) != 0;
    });
    // "do the same for room 2." with nothing said before it: no statement to repeat.
    if (same_phrase != stmt.end() && all.empty() && stmt_index == 1)
      throw TranslationError(std::string(text),
                             "\"" + same_phrase->text + "\" (column " +
                                 std::to_string(same_phrase->column) +
                                 ") refers to no statement before it; say what to do");
    if (!all.empty() && same_phrase != stmt.end()) {
      const Construction::Kind k = all.back().kind;
      if ((k == Construction::Kind::patrol || k == Construction::Kind::avoid ||
           k == Construction::Kind::visit || k == Construction::Kind::count) &&
          all.back().chain[0].size() == 1 && all.back().statement + 1 == stmt_index) {
        for (const auto& p : props) {
          Construction same = all.back();
          same.chain = {{p}};
          same.statement = 0;
          all.push_back(same);
        }
        last_prop = props.back();
        continue;
      }
    }
    auto cs = read_statement(stmt);
    // "you do not have to go to a", "you are free to visit a": a visit allowed, not asked
    // for (kept only if the command asks for nothing else).
    if (cs.size() == 1 && cs[0].kind == Construction::Kind::visit && !cs[0].disjunctive &&
        std::any_of(stmt.begin(), stmt.end(), [](const Item& i) {
          return i.sym == Sym::modal &&
                 (i.text.rfind("not ", 0) == 0 || i.text.find("free to") != std::string::npos ||
                  i.text == "optional" || i.text == "welcome to" || i.text == "no need to" ||
                  i.text.find("as often as") != std::string::npos ||
                  i.text.find("as many times") != std::string::npos || i.text == "may") &&
                 i.text != "not optional";
        })) {
      optional_visits.insert(optional_visits.end(), cs.begin(), cs.end());
      for (const auto& it : stmt)
        if (it.sym == Sym::prop) last_prop = it.prop;
      continue;
    }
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
  if (all.empty()) all = optional_visits;
  if (all.empty())
    throw TranslationError(std::string(text), vocabulary.empty()
                                                  ? std::string("no place or task is named")
                                                  : "no place or task of the vocabulary (" +
                                                        vocabulary_list(vocabulary) + ") is named");
  return compose(all);
}

}  // namespace tandem::nl::detail
