// SPDX-License-Identifier: MIT
#pragma once
/// \file The walk from a preference to its formula: the command lexer's edges (the
/// vocabulary's tasks and places, task verbs, numbers, lists), the preference lexicon's
/// words, the chart parse under `preference_rules()`, the clauses' meanings, the discourse
/// pass that resolves references and topics, the conjunction of task literals.
///
/// `read_preference(text, vocabulary)` returns the cheapest reading and, when the next
/// cheapest parse means something else, that one too. It refuses (a `TranslationError` that
/// names the word and its column) when no task is named, when a reference has nothing
/// before it, when a phrase could be several tasks ("the dusting" of three rooms), when a
/// task is given both to the person and to the robots, when a task is named and nothing
/// says who does it, when a verb of the vocabulary's tasks is left unread ("I'll vacuum
/// the lounge": no task is vacuuming the lounge), and when a negation is left unread.
///
/// The lexer is in preference_lexer.hpp, the rules' meanings in preference_meaning.hpp; this
/// header keeps the discourse pass (`resolve`) and the choice of the reading.

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/config.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/parse_walk.hpp>
#include <tandem/nl/grammar/preference_lexer.hpp>
#include <tandem/nl/grammar/preference_lexicon.hpp>
#include <tandem/nl/grammar/preference_meaning.hpp>
#include <tandem/nl/grammar/preference_rules.hpp>
#include <tandem/nl/grammar/reader.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

/// The parses the chart gives the preference reader: the cheapest whose meaning can be built
/// is read, and the next one that means something else is the other reading.
inline constexpr std::size_t preference_parses = 8;

/// The derivations the chart may keep in one round for one preference; past it the preference
/// is refused as too long or too ambiguous (tests/nl/chart_test.cpp checks the development
/// sentences need at most half of it parsed from `PNt::text`: 26,152 the longest; from the
/// reader's root, `PNt::sentence`, the longest keeps 7,895).
inline constexpr std::size_t preference_chart_budget = 60000;

/// One reading of a preference.
struct PreferenceReading {
  ltl::Formula formula;
  std::vector<RuleUse> derivation;   ///< the rules, outermost first
  std::vector<std::string> skipped;  ///< words no rule read
  double cost = 0;
};

/// The cheapest reading, and the next one when it means something else.
struct PreferenceReadings {
  PreferenceReading best;
  std::optional<PreferenceReading> other;
};

/// Reads `text` as a preference over `vocabulary` (which names tasks); throws
/// `TranslationError` naming the word and its column when it cannot be sure.
PreferenceReadings read_preference(std::string_view text, const Vocabulary& vocabulary);

// Implementation

namespace preference_detail {

/// The literals of a reading's clauses, in order of mention; throws `TranslationError`.
inline std::vector<std::pair<std::string, bool>> resolve(const std::vector<Clause>& clauses,
                                                         const PLexed& lx,
                                                         const Vocabulary& vocabulary,
                                                         const std::string& text) {
  std::vector<std::pair<std::string, bool>> verdicts;
  std::vector<std::size_t> verdict_words;  // the word of the clause that gave each verdict
  std::vector<std::string> last_group, flat;
  struct Topic {
    std::vector<std::string> names;
    std::vector<std::string> except;  ///< its exceptions ("vacuum A, B and C, apart from A")
    bool verbal;
    std::size_t word;
    std::optional<bool> ahead;  ///< what a clause before any task said ("It isn't me: the bins")
  };
  // A clause that says who does the tasks just named, said before any task is ("It isn't
  // me, ..."): it is about the tasks named next.
  std::optional<std::pair<bool, std::size_t>> ahead;
  std::vector<Topic> topics;
  auto refuse = [&](const std::string& why, std::size_t word) {
    throw TranslationError(text, why + " (" + where(lx, word) + ")");
  };
  auto place_of = [&vocabulary](const std::string& task) {
    const auto* e = vocabulary.find(task);
    return e != nullptr ? e->place : std::string();
  };
  // The verbs of the tasks named, by the word they were said at.
  std::vector<std::pair<std::size_t, std::string>> verbs_said;
  for (const auto& c : clauses)
    for (const auto* list : {&c.tasks, &c.except})
      for (const auto& i : *list)
        if (i.kind == TaskItem::Kind::named && !i.names.empty())
          if (const auto* e = vocabulary.find(i.names.front()); e != nullptr && !e->verb.empty())
            verbs_said.emplace_back(i.word, e->verb);
  // And the verbs said for tasks named before ("mop it", "rooms 1 and 2 I'll vacuum").
  for (const auto& c : clauses) {
    verbs_said.insert(verbs_said.end(), c.verbs.begin(), c.verbs.end());
    for (const auto& i : c.tasks)
      if (i.kind == TaskItem::Kind::reference && !i.verbs.empty())
        verbs_said.emplace_back(i.word, i.verbs.front());
  }
  std::sort(verbs_said.begin(), verbs_said.end());
  auto verb_near = [&verbs_said](std::size_t word) {
    std::string before, after;
    for (const auto& [w, v] : verbs_said) {
      if (w < word) before = v;
      if (w > word && after.empty()) after = v;
    }
    return before.empty() ? after : before;
  };
  std::vector<std::pair<std::string, bool>> previous;  // the verdicts of the clause before
  bool in_topic = false;     // the clause being read says nothing of who does its tasks
  bool after_topic = false;  // the clause before was a topic
  auto names_of = [&](const std::vector<TaskItem>& items, bool in_except,
                      const std::vector<std::string>& main) {
    std::vector<std::string> out;
    auto push = [&out](const std::string& s) {
      if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    };
    for (const auto& i : items) {
      switch (i.kind) {
        case TaskItem::Kind::named: {
          // An exception's phrase that could be several tasks is the one of the list it
          // excepts from ("vacuum rooms 3 and 4 and mop room 3, except the mopping").
          std::vector<std::string> names = i.names;
          if (in_except && i.ambiguous) {
            std::vector<std::string> listed;
            for (const auto& n : names)
              if (std::find(main.begin(), main.end(), n) != main.end()) listed.push_back(n);
            if (!listed.empty()) names = listed;
          }
          if (i.ambiguous && !i.quantified && names.size() > 1) {
            std::string list;
            for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
            refuse("this could be any of " + list + ": say which", i.word);
          }
          for (const auto& n : names) push(n);
          break;
        }
        case TaskItem::Kind::reference: {
          if (last_group.empty() && flat.empty()) {
            // "it's been a long day": a topic's "it" with nothing before says nothing.
            if (in_topic) break;
            refuse("this refers to no task named before it", i.word);
          }
          std::vector<std::string> referred;
          if (i.count > 0 && static_cast<std::size_t>(i.count) <= flat.size() && i.first)
            referred.assign(flat.begin(), flat.begin() + i.count);
          else if (i.count > 0 && static_cast<std::size_t>(i.count) <= flat.size())
            referred.assign(flat.end() - i.count, flat.end());
          else
            referred = last_group;
          for (const auto& n : referred) {
            // "vacuum room 1 ..., mop it": the verb's task at the place of the one referred
            // to (the task itself when it has no such one).
            std::string task = n;
            if (!i.verbs.empty()) {
              const auto* e = vocabulary.find(n);
              if (e != nullptr && e->verb != i.verbs.front() && !e->place.empty()) {
                const std::string other = task_at(vocabulary, i.verbs.front(), e->place);
                if (!other.empty()) task = other;
              }
            }
            push(task);
          }
          break;
        }
        case TaskItem::Kind::all:
          for (const auto& n : last_group) push(n);
          break;
        case TaskItem::Kind::rest:
          break;
        case TaskItem::Kind::place: {
          if (!in_except) {
            // "I'll vacuum rooms 1 and 2, you do 3 and 4": the verb of the nearest task said
            // before the places (or, with none before, after them), at each place.
            const std::string verb = i.verbs.empty() ? verb_near(i.word) : i.verbs.front();
            if (i.others) {
              // "I vacuum room 3, you do the other rooms": the verb's tasks not named yet.
              std::size_t found = 0;
              for (const auto& e : vocabulary.entries())
                if (e.kind == EntryKind::task && !verb.empty() && e.verb == verb &&
                    !e.place.empty() && std::find(flat.begin(), flat.end(), e.name) == flat.end() &&
                    std::none_of(verdicts.begin(), verdicts.end(),
                                 [&e](const auto& v) { return v.first == e.name; })) {
                  push(e.name);
                  ++found;
                }
              if (found == 0) refuse("no other place has a task of the verb said", i.word);
            }
            for (const auto& p : i.places) {
              const std::string task = verb.empty() ? std::string() : task_at(vocabulary, verb, p);
              if (task.empty()) refuse("this is a place, not a task", i.word);
              push(task);
            }
            break;
          }
          for (const auto& p : i.places) {
            bool found = false;
            for (const auto& m : main)
              if (place_of(m) == p) {
                push(m);
                found = true;
              }
            if (!found) refuse("no task named before is done at " + p, i.word);
          }
          break;
        }
      }
    }
    return out;
  };
  auto assign = [&](const std::string& task, bool robot, std::size_t word) {
    // A preference says who does a task: a literal over a place or an object ("I'll do the
    // kitchen" read as `!kitchen`) is a wrong reading, refused rather than planned.
    if (const VocabularyEntry* e = vocabulary.find(task);
        e != nullptr && e->kind != EntryKind::task)
      refuse("'" + task + "' is " + (e->kind == EntryKind::place ? "a place" : "an object") +
                 ", not a task: a preference says who does a task",
             word);
    for (std::size_t v = 0; v < verdicts.size(); ++v) {
      if (verdicts[v].first != task) continue;
      if (verdicts[v].second != robot) {
        // "You do the dishes - no, I'll do them": said again the other way after the person
        // takes back what they said, the later verdict stands.
        const auto from = static_cast<std::ptrdiff_t>(verdict_words[v]);
        const auto to = static_cast<std::ptrdiff_t>(std::min(word + 1, lx.words.size()));
        const bool taken_back =
            from < to && std::any_of(lx.retract.begin() + from, lx.retract.begin() + to,
                                     [](bool b) { return b; });
        if (!taken_back) refuse(task + " is given both to the person and to the robots", word);
        verdicts[v].second = robot;
        verdict_words[v] = word;
      }
      return;
    }
    verdicts.emplace_back(task, robot);
    verdict_words.push_back(word);
  };
  for (const auto& c : clauses) {
    const bool topic_before = after_topic;
    after_topic = false;
    if (c.likewise) {
      // "you vacuum room 1; likewise room 2": each verdict of the clause before, its task's
      // verb at each new place.
      if (previous.empty()) refuse("the same as nothing said before", c.word);
      std::vector<std::pair<std::string, bool>> again;
      for (const auto& p : c.tasks.front().places)
        for (const auto& [task, robot] : previous) {
          const auto* e = vocabulary.find(task);
          const std::string other =
              e == nullptr || e->verb.empty() ? std::string() : task_at(vocabulary, e->verb, p);
          if (other.empty()) refuse("no task like " + task + " is done at " + p, c.word);
          again.emplace_back(other, robot);
        }
      for (const auto& [task, robot] : again) assign(task, robot, c.word);
      last_group.clear();
      for (const auto& [task, robot] : again) last_group.push_back(task);
      previous = std::move(again);
      continue;
    }
    if (c.corrects) {
      // "I'll vacuum room 3, room 2 I mean": the tasks said replace those of the clause
      // before (a topic's, or its verdicts), with the same verdict.
      const std::vector<std::string> named = names_of(c.tasks, false, {});
      if (topic_before && !topics.empty()) {
        topics.back().names = named;
        topics.back().except.clear();
        after_topic = true;
      } else {
        if (previous.empty()) refuse("a correction of nothing said before", c.word);
        const bool robot = previous.front().second;
        for (const auto& [task, r] : previous)
          if (r != robot) refuse("a correction of tasks given both ways", c.word);
        for (std::size_t v = verdicts.size(); v-- > 0;)
          if (std::find(previous.begin(), previous.end(), verdicts[v]) != previous.end()) {
            verdicts.erase(verdicts.begin() + static_cast<std::ptrdiff_t>(v));
            verdict_words.erase(verdict_words.begin() + static_cast<std::ptrdiff_t>(v));
          }
        previous.clear();
        for (const auto& n : named) {
          assign(n, robot, c.word);
          previous.emplace_back(n, robot);
        }
      }
      last_group = named;
      for (const auto& m : named)
        if (std::find(flat.begin(), flat.end(), m) == flat.end()) flat.push_back(m);
      continue;
    }
    std::vector<std::string> main, except;
    std::optional<bool> told;  // what a clause before any task said of these tasks
    if (ahead && !c.elliptic) {
      told = ahead->first;
      ahead.reset();
    }
    in_topic = !c.robot;
    if (c.elliptic && c.robot && !c.relative && topic_before && !topics.back().verbal &&
        !topics.back().except.empty()) {
      // "All the mopping except rooms 1 and 2 is yours": the topic said just before, with its
      // exceptions, is what the clause is about.
      main = topics.back().names;
      except = topics.back().except;
      main.insert(main.end(), except.begin(), except.end());
      topics.pop_back();
    } else if (c.elliptic) {
      // "I am exhausted" before any task is named says nothing of a task yet.
      if (last_group.empty()) {
        if (c.robot) ahead = std::make_pair(*c.robot, c.word);
        continue;
      }
      main = last_group;
      // "the plants, those I'll water", "I'll vacuum room 2, you do the mopping there": a verb
      // said for the tasks just named is what is done: those of it, or its task at their
      // places (the tasks as named when none fits).
      if (!c.verbs.empty()) {
        std::vector<std::string> done;
        for (const auto& m : main) {
          const auto* e = vocabulary.find(m);
          std::string task = e != nullptr && e->verb == c.verbs.front().second ? m : "";
          if (task.empty() && e != nullptr && !e->place.empty())
            task = task_at(vocabulary, c.verbs.front().second, e->place);
          if (!task.empty() && std::find(done.begin(), done.end(), task) == done.end())
            done.push_back(task);
        }
        if (!done.empty()) main = done;
      }
    } else {
      main = names_of(c.tasks, false, {});
    }
    if (except.empty()) except = names_of(c.except, true, main);
    after_topic = !c.robot;
    std::vector<std::string> kept;
    for (const auto& m : main)
      if (std::find(except.begin(), except.end(), m) == except.end()) kept.push_back(m);
    if (!c.robot) {
      bool verbal = !c.tasks.empty();
      for (const auto& i : c.tasks) verbal = verbal && i.verbal;
      topics.push_back({kept, except, verbal, c.word, told});
    } else {
      // "neither of those is for you": the clause turned round.
      const bool turned =
          std::any_of(c.tasks.begin(), c.tasks.end(), [](const TaskItem& i) { return i.negated; });
      const bool robot = turned != c.unwanted ? !*c.robot : *c.robot;
      // "You handle the trash, the laundry and the dishes, but leave the dishes to me": after
      // a contrast, some of the list of the clause before, turned round, are its exception.
      // (So is a bare "not the dishes" after the list: a correction.)
      const bool exception = (c.contrast || c.correction) && except.empty() && !kept.empty() &&
                             kept.size() < previous.size() &&
                             std::all_of(kept.begin(), kept.end(), [&](const std::string& m) {
                               return std::find(previous.begin(), previous.end(),
                                                std::make_pair(m, !robot)) != previous.end();
                             });
      if (exception)
        for (auto& [task, r] : verdicts)
          if (std::find(kept.begin(), kept.end(), task) != kept.end()) r = robot;
      for (const auto& m : kept) assign(m, robot, c.word);
      for (const auto& x : except) assign(x, !robot, c.word);
      previous.clear();
      for (const auto& m : kept) previous.emplace_back(m, robot);
      for (const auto& x : except) previous.emplace_back(x, !robot);
    }
    if (!except.empty())
      last_group = except;
    else if (!main.empty() && !c.elliptic)
      last_group = main;
    if (!c.elliptic)
      for (const auto& m : main)
        if (std::find(flat.begin(), flat.end(), m) == flat.end()) flat.push_back(m);
  }
  // A bare imperative ("mop room 2", "water them") says who does its tasks, wherever they
  // were named first; a task only ever named as a topic is refused.
  std::stable_partition(topics.begin(), topics.end(), [](const Topic& x) { return x.verbal; });
  // (A bare imperative's exceptions are the person's: "vacuum A, B and C for me, apart from
  // A".)
  auto settle = [&](const Topic& topic, const std::vector<std::string>& names, bool robot) {
    for (const auto& n : names) {
      const bool decided = std::any_of(verdicts.begin(), verdicts.end(),
                                       [&n](const auto& v) { return v.first == n; });
      if (decided) continue;
      if (!topic.verbal && !topic.ahead) refuse("nothing says who does " + n, topic.word);
      // a bare imperative ("mop room 2"), or what was said before it ("It isn't me: the bins")
      assign(n, topic.verbal || !topic.ahead ? robot : robot == *topic.ahead, topic.word);
    }
  };
  for (const auto& topic : topics) settle(topic, topic.names, true);
  for (const auto& topic : topics) settle(topic, topic.except, false);
  return verdicts;
}

/// Why a parse leaves out what it may not (a task verb, a place in a list, a negation), or
/// nothing.
inline std::optional<std::string> unread(const ParseTree& tree, const PLexed& lx) {
  std::vector<std::size_t> skips;
  skipped_walk(tree, skips);
  std::sort(skips.begin(), skips.end());
  // A verb of the vocabulary's tasks left unread: the task it names is not one ("vacuum the
  // lounge"); refuse at the first unknown word after it, or at the verb.
  for (std::size_t s : skips)
    if (lx.task_verb[s]) {
      std::size_t at = s;
      for (std::size_t k = s + 1; k < lx.words.size() && k < s + 4; ++k)
        if (lx.unknown[k]) {
          at = k;
          break;
        }
      return "no task of the vocabulary is said here (" + where(lx, at) + ")";
    }
  // A place left unread inside a list lost a task of it ("bedroom and study dusting").
  for (std::size_t s : skips)
    if (lx.place[s] && s + 1 < lx.words.size() &&
        (lx.words[s + 1].text == "and" || lx.words[s + 1].text == ","))
      return "a place where a task is expected (" + where(lx, s) + ")";
  // A number left unread could be a room of a task ("mop rooms 1 through 3"): refuse.
  for (std::size_t s : skips)
    if (lx.number[s]) return "a number no construction reads here (" + where(lx, s) + ")";
  // A word no lexicon knows, left unread between a place and "and", could be the verb of a
  // task there ("rm 2 vac + mop"): refuse.
  for (std::size_t s : skips)
    if (lx.unknown[s] && s + 1 < lx.words.size() &&
        (lx.words[s + 1].text == "and" || lx.words[s + 1].text == "&") &&
        std::any_of(lx.edges.begin(), lx.edges.end(), [&](const LexEdge& e) {
          return e.to == s && e.term == static_cast<int>(PTerm::place);
        }))
      return "a word no lexicon knows where a task is expected (" + where(lx, s) + ")";
  // A correction left unread beside a task or a place ("you mop room 3, I mean room 4")
  // could replace it: refuse.
  std::vector<bool> named(lx.words.size(), false), correcting(lx.words.size(), false);
  for (const LexEdge& e : lx.edges) {
    if (e.term == static_cast<int>(PTerm::task) || e.term == static_cast<int>(PTerm::place) ||
        e.term == static_cast<int>(PTerm::number))
      for (std::size_t k = e.from; k < e.to; ++k) named[k] = true;
    if (e.term == static_cast<int>(PTerm::correction))
      for (std::size_t k = e.from; k < e.to; ++k) correcting[k] = true;
  }
  for (std::size_t s : skips) {
    if (!correcting[s]) continue;
    std::size_t before = s, after = s;
    while (before > 0 && (lx.retract[before - 1] || lx.punctuation[before - 1])) --before;
    while (after < lx.words.size() && (lx.retract[after] || lx.punctuation[after])) ++after;
    if ((before > 0 && named[before - 1]) || (after < lx.words.size() && named[after]))
      return "a correction no construction reads here (" + where(lx, s) + ")";
  }
  // A negation left unread could turn a clause round ("I want neither"): refuse.
  for (std::size_t s : skips)
    if (lx.skip[s] >= pskip_negation)
      return "a negation no construction reads here (" + where(lx, s) + ")";
  return std::nullopt;
}

/// The parse of the text under the root's rule (`preference_chart_rules()`), as the text's
/// node: it spans the sentence, and the words the root skipped are its own.
inline ParseTree unwrap(ParseTree root) {
  TANDEM_ASSERT(root.kids.size() == 1 && root.kids.front().rule >= 0);
  ParseTree text = std::move(root.kids.front());
  text.from = root.from;
  text.to = root.to;
  text.cost = root.cost;
  text.skipped.insert(text.skipped.end(), root.skipped.begin(), root.skipped.end());
  std::sort(text.skipped.begin(), text.skipped.end());
  return text;
}

/// The formula of one parse; throws `TranslationError`.
inline PreferenceReading reading_of(const ParseTree& tree, const PLexed& lx,
                                    const Vocabulary& vocabulary, const std::string& text) {
  const PValue v = evaluate(tree, lx, vocabulary);
  if (v.error)
    throw TranslationError(text, v.error->first + " (" + where(lx, v.error->second) + ")");
  if (const auto why = unread(tree, lx)) throw TranslationError(text, *why);
  std::vector<std::size_t> skips;
  skipped_walk(tree, skips);
  std::sort(skips.begin(), skips.end());
  const auto verdicts = resolve(v.clauses, lx, vocabulary, text);
  if (verdicts.empty()) {
    // A task said and left unread ("the mopping is mine" of four rooms' mopping).
    for (std::size_t s : skips)
      if (lx.task[s] && !lx.in_filler[s])
        throw TranslationError(text, "a task no construction reads here (" + where(lx, s) + ")");
    for (std::size_t s : skips)
      if (lx.unknown[s])
        throw TranslationError(
            text, "no task of the vocabulary is named; " + where(lx, s) + " is not one");
    throw TranslationError(text, "no task of the vocabulary is named");
  }
  PreferenceReading r;
  std::vector<ltl::Formula> literals;
  for (const auto& [task, robot] : verdicts) {
    const auto p = ltl::Formula::ap(task);
    literals.push_back(robot ? p : !p);
  }
  r.formula = ltl::conjunction(literals);
  r.cost = tree.cost;
  derivation_walk(
      tree, lx.words, [](std::size_t k) { return std::string_view(preference_rules()[k].name); },
      r.derivation);
  for (std::size_t s : skips) r.skipped.push_back(lx.words[s].text);
  return r;
}

}  // namespace preference_detail

inline PreferenceReadings read_preference(std::string_view text, const Vocabulary& vocabulary) {
  using namespace preference_detail;
  const std::string whole(text);
  const PLexed lx = lex(text, vocabulary);
  // "Someone should do the dishes", "either of us can": nobody's share is said.
  for (std::size_t i = 0; i < lx.words.size(); ++i)
    if (lx.open[i])
      throw TranslationError(
          whole, "who does the task is left open (" + where(lx, i) + "): say who does it");
  if (lx.words.size() > 150)
    throw TranslationError(whole, "the preference is too long for the grammar (" +
                                      std::to_string(lx.words.size()) + " words; at most 150)");
  std::vector<ParseTree> trees;
  try {
    trees = parse_chart(preference_chart_rules(), static_cast<int>(PTerm::count_),
                        static_cast<int>(PNt::sentence), lx.edges, lx.skip, preference_parses,
                        preference_chart_budget);
    for (auto& tree : trees) tree = unwrap(std::move(tree));
  } catch (const ChartBudgetExceeded& e) {
    throw TranslationError(whole, e.what());
  }
  if (trees.empty()) {
    for (std::size_t i = 0; i < lx.words.size(); ++i)
      if (lx.unknown[i])
        throw TranslationError(
            whole, "no task of the vocabulary is named; " + where(lx, i) + " is not one");
    throw TranslationError(whole, "no task of the vocabulary is named");
  }
  // The cheapest parse whose meaning can be built ("feed the cat and clean the bathroom" is
  // no verb "feed" of the bathroom) and that reads every task verb and negation; its
  // refusals in the discourse stand.
  std::size_t first = 0;
  while (first + 1 < trees.size() &&
         (evaluate(trees[first], lx, vocabulary).error || unread(trees[first], lx)))
    ++first;
  PreferenceReadings out;
  out.best = reading_of(trees[first], lx, vocabulary, whole);
  for (std::size_t k = first + 1; k < trees.size(); ++k) {
    try {
      PreferenceReading r = reading_of(trees[k], lx, vocabulary, whole);
      if (r.formula != out.best.formula) {
        out.other = std::move(r);
        break;
      }
    } catch (const TranslationError&) {
    }
  }
  return out;
}

}  // namespace tandem::nl::grammar
