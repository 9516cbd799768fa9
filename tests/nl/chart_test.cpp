// SPDX-License-Identifier: MIT
/// \file The chart parser against a reference: the plain weighted Earley chart it replaced
/// (every edge at a position tried for each item waiting for a terminal, every derivation
/// kept until it is finalised, no limit on the cost of a parse) gives the same parses, tree
/// for tree and cost for cost, on random grammars with many ties and on every development
/// sentence of the command and preference grammars (every 8th of them under the
/// sanitizers, `testing::sample_stride`); and the budgets the readers give the chart cover
/// those sentences. Both predict statically (grammar/chart.hpp): the reference by its own
/// plain reading of which rules may be waited for and can begin at a position.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/preference_reader.hpp>
#include <tandem/nl/grammar/preference_rules.hpp>
#include <tandem/nl/grammar/reader.hpp>
#include <tandem/nl/grammar/rules.hpp>
#include <tandem/nl/vocabulary.hpp>

#include "support/household_set.hpp"
#include "support/paraphrase_set.hpp"
#include "support/sanitizer.hpp"

namespace chart_test {

namespace {

using tandem::nl::grammar::ChartRule;
using tandem::nl::grammar::LexEdge;
using tandem::nl::grammar::ParseTree;

// The reference: the chart before edges were indexed, hopeless derivations dropped and
// parses limited in cost.
namespace reference {

struct Deriv {
  double cost = 0;
  int rule = 0;
  int dot = 0;
  std::size_t origin = 0, pos = 0;
  int prev = -1, child = -1, edge = -1;
  bool skip = false;
};

std::uint64_t key(int rule, int dot, std::size_t origin) {
  return (static_cast<std::uint64_t>(rule) << 40) | (static_cast<std::uint64_t>(dot) << 32) |
         static_cast<std::uint64_t>(origin);
}

/// The tree of derivation `id`, from its steps in the order they were taken (first step
/// first): each read an edge, a completed child or a skipped word.
ParseTree build(const std::vector<Deriv>& ds, int id, const std::vector<LexEdge>& edges) {
  std::vector<const Deriv*> steps;
  for (int d = id; d >= 0; d = ds[static_cast<std::size_t>(d)].prev)
    steps.push_back(&ds[static_cast<std::size_t>(d)]);
  const Deriv& top = *steps.front();
  ParseTree out;
  out.rule = top.rule;
  out.cost = top.cost;
  out.from = top.origin;
  out.to = top.pos;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    const Deriv& step = **it;
    if (step.skip)
      out.skipped.push_back(step.pos - 1);
    else if (step.child >= 0)
      out.kids.push_back(build(ds, step.child, edges));
    else if (step.edge >= 0)
      out.kids.push_back({-1,
                          step.edge,
                          edges[static_cast<std::size_t>(step.edge)].from,
                          edges[static_cast<std::size_t>(step.edge)].to,
                          edges[static_cast<std::size_t>(step.edge)].cost,
                          {},
                          {}});
  }
  return out;
}

struct TooBig {};

std::vector<ParseTree> parse(const std::vector<ChartRule>& rules, int terminals, int root,
                             const std::vector<LexEdge>& edges,
                             const std::vector<double>& skip_cost, std::size_t max_parses,
                             std::size_t budget, std::size_t* kept = nullptr) {
  const std::size_t n = skip_cost.size();
  std::vector<Deriv> ds;
  std::vector<std::vector<std::size_t>> edges_at(n + 1);
  for (std::size_t e = 0; e < edges.size(); ++e) edges_at[edges[e].from].push_back(e);
  using Entry = std::pair<double, int>;
  std::vector<std::priority_queue<Entry, std::vector<Entry>, std::greater<>>> agenda(n + 1);
  std::vector<std::unordered_map<std::uint64_t, std::size_t>> done(n + 1);
  std::vector<std::unordered_map<int, std::vector<int>>> waiting(n + 1);
  std::vector<std::vector<int>> scanning(n + 1);
  auto push = [&](Deriv d) {
    if (ds.size() >= budget) throw TooBig{};
    ds.push_back(d);
    agenda[d.pos].emplace(d.cost, static_cast<int>(ds.size() - 1));
  };
  // What may be waited for (after 0, at 0), what can begin with skipped words, and which
  // terminals can begin each nonterminal, by plain fixed points.
  int symbols = root + 1;
  for (const auto& r : rules) {
    symbols = std::max(symbols, r.lhs + 1);
    for (int x : r.rhs) symbols = std::max(symbols, x + 1);
  }
  const auto size = static_cast<std::size_t>(symbols);
  std::vector<bool> later(size, false), anywhere(size, false);
  std::vector<std::vector<bool>> first(size,
                                       std::vector<bool>(static_cast<std::size_t>(terminals)));
  auto at = [](const auto& v, int x) -> decltype(auto) { return v[static_cast<std::size_t>(x)]; };
  auto set = [](auto& v, int x, bool& changed) {
    if (!v[static_cast<std::size_t>(x)]) changed = true;
    v[static_cast<std::size_t>(x)] = true;
  };
  bool unused = false;
  for (const auto& r : rules) {
    for (std::size_t i = 1; i < r.rhs.size(); ++i) set(later, r.rhs[i], unused);
    if (r.lhs == root) set(later, r.rhs[0], unused);
  }
  set(anywhere, root, unused);
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& r : rules) {
      auto& to = first[static_cast<std::size_t>(r.lhs)];
      const int x = r.rhs[0];
      if (x < terminals) {
        set(to, x, changed);
        continue;
      }
      if (at(later, r.lhs)) set(later, x, changed);
      if (at(anywhere, x)) set(anywhere, r.lhs, changed);
      for (int t = 0; t < terminals; ++t)
        if (at(at(first, x), t)) set(to, t, changed);
    }
  }
  std::vector<bool> at_start = later;
  set(at_start, root, unused);
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& r : rules)
      if (at(at_start, r.lhs) && r.rhs[0] >= terminals) set(at_start, r.rhs[0], changed);
  }
  auto predict = [&](std::size_t k) {
    for (std::size_t r = 0; r < rules.size(); ++r) {
      const ChartRule& rule = rules[r];
      const int x = rule.rhs[0];
      if (!(k == 0 ? at(at_start, rule.lhs) : at(later, rule.lhs))) continue;
      bool begins = rule.lhs == root || (x >= terminals && at(anywhere, x));
      for (std::size_t e : edges_at[k])
        begins =
            begins || edges[e].term == x || (x >= terminals && at(at(first, x), edges[e].term));
      if (begins) push({rule.weight, static_cast<int>(r), 0, k, k});
    }
  };
  std::vector<int> roots;
  for (std::size_t k = 0; k <= n; ++k) {
    predict(k);
    while (!agenda[k].empty()) {
      const int id = agenda[k].top().second;
      agenda[k].pop();
      const Deriv d = ds[static_cast<std::size_t>(id)];
      std::size_t& count = done[k][key(d.rule, d.dot, d.origin)];
      if (count >= max_parses) continue;
      ++count;
      const ChartRule& rule = rules[static_cast<std::size_t>(d.rule)];
      const bool complete = static_cast<std::size_t>(d.dot) == rule.rhs.size();
      const bool is_root = rule.lhs == root;
      if (complete) {
        if (is_root && d.origin == 0 && k == n) roots.push_back(id);
        if (auto it = waiting[d.origin].find(rule.lhs); it != waiting[d.origin].end())
          for (int w : it->second) {
            Deriv next = ds[static_cast<std::size_t>(w)];
            next.cost += d.cost;
            ++next.dot;
            next.pos = k;
            next.prev = w;
            next.child = id;
            next.edge = -1;
            next.skip = false;
            push(next);
          }
      } else {
        const int sym = rule.rhs[static_cast<std::size_t>(d.dot)];
        if (sym >= terminals)
          waiting[k][sym].push_back(id);
        else
          scanning[k].push_back(id);
      }
      if (k < n && ((d.dot > 0 && !complete) || is_root)) {
        Deriv next = d;
        next.cost += skip_cost[k];
        next.pos = k + 1;
        next.prev = id;
        next.child = next.edge = -1;
        next.skip = true;
        push(next);
      }
    }
    for (int id : scanning[k]) {
      const Deriv d = ds[static_cast<std::size_t>(id)];
      const int sym = rules[static_cast<std::size_t>(d.rule)].rhs[static_cast<std::size_t>(d.dot)];
      for (std::size_t e : edges_at[k]) {
        if (edges[e].term != sym) continue;
        Deriv next = d;
        next.cost += edges[e].cost;
        ++next.dot;
        next.pos = edges[e].to;
        next.prev = id;
        next.child = -1;
        next.edge = static_cast<int>(e);
        next.skip = false;
        push(next);
      }
    }
  }
  if (kept != nullptr) *kept = ds.size();
  std::vector<ParseTree> out;
  for (std::size_t i = 0; i < roots.size() && i < max_parses; ++i)
    out.push_back(build(ds, roots[i], edges));
  return out;
}

}  // namespace reference

/// A tree as text: rule or edge, span, exact cost, skipped words, children.
void show(const ParseTree& t, std::string& out) {
  char cost[40];
  std::snprintf(cost, sizeof cost, "%.17g", t.cost);
  out += t.rule >= 0 ? "(r" + std::to_string(t.rule) : "(e" + std::to_string(t.edge);
  out += " " + std::to_string(t.from) + "-" + std::to_string(t.to) + " " + cost;
  for (std::size_t s : t.skipped) out += " s" + std::to_string(s);
  for (const auto& k : t.kids) {
    out += " ";
    show(k, out);
  }
  out += ")";
}

std::string show(const std::vector<ParseTree>& trees) {
  std::string out;
  for (const auto& t : trees) {
    show(t, out);
    out += "\n";
  }
  return out;
}

/// One sentence's chart input, as a reader gives it to the chart.
struct Input {
  std::string sentence;
  std::vector<LexEdge> edges;
  std::vector<double> skip;
};

// Under the sanitizers the reference is slow: every 8th development sentence is compared
// there (`testing::sample_stride`), every one in the other builds.

// The readers' calls: the command grammar keeps 6 parses (reader.hpp) in the default budget,
// the preference grammar `preference_parses` in `preference_chart_budget`.
constexpr std::size_t command_parses = 6;

struct DevSentences {
  std::vector<Input> household_commands, navigation_commands, preferences;
};

const DevSentences& dev_sentences() {
  static const DevSentences loaded = [] {
    using tandem::nl::Vocabulary;
    DevSentences s;
    const std::string dir = TANDEM_TEST_DATA;
    auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
    if (!worlds) throw tandem::testing::HouseholdSetError("household_worlds.tsv is missing");
    std::map<std::string, std::vector<std::string>> names;
    for (const auto& e : *worlds) names[e.world].push_back(e.name);
    std::map<std::string, Vocabulary> vocab;
    for (const auto& [w, n] : names) vocab[w] = Vocabulary::from_names(n);
    for (const bool prefs : {false, true}) {
      const std::string file =
          std::string("household_") + (prefs ? "preferences" : "commands") + "_dev.tsv";
      auto rows = tandem::testing::read_household_set(dir + "/" + file);
      if (!rows) throw tandem::testing::HouseholdSetError(file + " is missing in " + dir);
      for (const auto& r : *rows) {
        if (prefs) {
          auto lx = tandem::nl::grammar::preference_detail::lex(r.sentence, vocab[r.world]);
          s.preferences.push_back({r.sentence, std::move(lx.edges), std::move(lx.skip)});
        } else {
          auto lx = tandem::nl::grammar::lex_command(r.sentence, vocab[r.world]);
          s.household_commands.push_back({r.sentence, std::move(lx.edges), std::move(lx.skip)});
        }
      }
    }
    // The navigation paraphrases (pattern, sentence, formula) over the letters a, b, c, d, h.
    const Vocabulary letters = Vocabulary::from_names({"a", "b", "c", "d", "h"});
    const auto rows = tandem::testing::read_paraphrase_set(dir + "/paraphrases_dev.tsv");
    if (!rows) throw tandem::testing::HouseholdSetError("paraphrases_dev.tsv is missing");
    for (const auto& r : *rows) {
      auto lx = tandem::nl::grammar::lex_command(r.text, letters);
      s.navigation_commands.push_back({r.text, std::move(lx.edges), std::move(lx.skip)});
    }
    return s;
  }();
  return loaded;
}

/// What one set of sentences cost the chart.
struct Tally {
  std::size_t sentences = 0, compared = 0, over_budget = 0, most = 0, total = 0, rounds = 0;
  std::size_t reference_most = 0;  ///< the most derivations the reference kept for one compared
};

/// Parses `inputs` with the chart in `budget` and, where the reference finishes within
/// `reference_budget` derivations (the test's time), compares the parses with its parses. A
/// sentence past the chart's budget is past the reference's too (it keeps every derivation
/// the chart keeps).
Tally compare(const std::vector<Input>& inputs, const std::vector<ChartRule>& rules, int terminals,
              int root, std::size_t parses, std::size_t budget, std::size_t reference_budget) {
  Tally tally;
  std::size_t index = 0;
  for (const auto& in : inputs) {
    if (index++ % tandem::testing::sample_stride != 0) continue;
    INFO(in.sentence);
    ++tally.sentences;
    tandem::nl::grammar::ChartStats stats;
    std::vector<ParseTree> got;
    try {
      got = tandem::nl::grammar::parse_chart(rules, terminals, root, in.edges, in.skip, parses,
                                             budget, &stats);
    } catch (const tandem::nl::grammar::ChartBudgetExceeded&) {
      ++tally.over_budget;
      CHECK_THROWS_AS(reference::parse(rules, terminals, root, in.edges, in.skip, parses, budget),
                      reference::TooBig);
      continue;
    }
    CHECK(stats.finalised <= stats.derivations);
    tally.most = std::max(tally.most, stats.derivations);
    tally.total += stats.derivations;
    tally.rounds += stats.rounds;
    try {
      std::size_t kept = 0;
      const auto want = reference::parse(rules, terminals, root, in.edges, in.skip, parses,
                                         reference_budget, &kept);
      CHECK(show(got) == show(want));
      ++tally.compared;
      tally.reference_most = std::max(tally.reference_most, kept);
    } catch (const reference::TooBig&) {
    }
  }
  return tally;
}

std::string report(const char* what, const Tally& t) {
  return std::string(what) + ": " + std::to_string(t.sentences) + " sentences, " +
         std::to_string(t.compared) + " compared, " + std::to_string(t.over_budget) +
         " over budget, derivations kept at most " + std::to_string(t.most) + ", mean " +
         std::to_string(t.total / std::max<std::size_t>(1, t.sentences - t.over_budget)) +
         ", charts per sentence " +
         std::to_string(static_cast<double>(t.rounds) / static_cast<double>(std::max<std::size_t>(
                                                            1, t.sentences - t.over_budget))) +
         "; the reference kept at most " + std::to_string(t.reference_most) + " for a compared one";
}

}  // namespace

TEST_CASE("Chart: random grammars with ties parse as with the reference chart",
          "[nl][grammar][chart]") {
  std::mt19937 rng(12);
  auto pick = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int tables = 0;
  for (int round = 0; round < 400; ++round) {
    const int terminals = pick(1, 3), nonterminals = pick(1, 4);
    std::vector<ChartRule> rules;
    for (int r = pick(2, 9); r > 0; --r) {
      ChartRule rule{terminals + pick(0, nonterminals - 1), {}, static_cast<double>(pick(0, 2))};
      for (int k = pick(1, 3); k > 0; --k)
        rule.rhs.push_back(pick(0, terminals + nonterminals - 1));
      rules.push_back(rule);
    }
    try {
      tandem::nl::grammar::check_rules(rules, terminals);
    } catch (const tandem::Error&) {
      continue;
    }
    ++tables;
    const auto n = static_cast<std::size_t>(pick(1, 7));
    std::vector<double> skip;
    for (std::size_t i = 0; i < n; ++i) skip.push_back(pick(0, 3) * 0.5);
    std::vector<LexEdge> edges;
    for (std::size_t from = 0; from < n; ++from)
      for (int e = pick(0, 3); e > 0; --e) {
        const std::size_t to = std::min(n, from + static_cast<std::size_t>(pick(1, 2)));
        edges.push_back({from, to, pick(0, terminals - 1), static_cast<double>(pick(0, 1))});
      }
    const auto parses = static_cast<std::size_t>(pick(1, 5));
    const std::vector<ParseTree> want = [&] {
      try {
        return reference::parse(rules, terminals, terminals, edges, skip, parses, 200000);
      } catch (const reference::TooBig&) {
        return std::vector<ParseTree>{};
      }
    }();
    if (want.empty()) continue;
    INFO("round " << round);
    CHECK(show(tandem::nl::grammar::parse_chart(rules, terminals, terminals, edges, skip,
                                                parses)) == show(want));
  }
  CHECK(tables > 200);
}

TEST_CASE("Chart: every development sentence parses as with the reference chart, in budget",
          "[nl][grammar][chart]") {
  using namespace tandem::nl::grammar;
  const auto& dev = dev_sentences();
  // The reference keeps every derivation it makes, so what a sentence needs of it grows with
  // the grammar, and so does its time (about 1.5 us a derivation here). Measured on
  // 2026-12-25 with a budget of 3,000,000: the household development commands need at most
  // 615,789 (44 of 444 over 100,000), the household preferences 2,272,494 (then 1,037,238;
  // 53 of 226 over 100,000), the navigation paraphrases over 3,000,000 (208 of 938 over
  // 100,000, 24 over 1,000,000). A million compares every household command with room for
  // the grammar to grow (1.6 times), and all preferences but those two; the navigation
  // paraphrases keep 100,000, which compares 730 of 938 in seconds.
  const std::size_t household_reference = 1000000, navigation_reference = 100000;
  auto commands = [&](const std::vector<Input>& in, std::size_t reference_budget) {
    return compare(in, command_chart_rules(), static_cast<int>(Term::count_),
                   static_cast<int>(Nt::text), command_parses, default_chart_budget,
                   reference_budget);
  };
  const Tally household = commands(dev.household_commands, household_reference);
  const Tally navigation = commands(dev.navigation_commands, navigation_reference);
  const Tally preferences =
      compare(dev.preferences, preference_chart_rules(), static_cast<int>(PTerm::count_),
              static_cast<int>(PNt::sentence), preference_parses, preference_chart_budget,
              household_reference);
  WARN(report("household commands", household));
  WARN(report("navigation commands", navigation));
  WARN(report("household preferences", preferences));
  // The household sentences fit with room; a few long navigation paraphrases (five places in
  // order, each not before the last, each not again before the next: 40 words and more) are
  // past the budget and refused as too long or too ambiguous.
  CHECK(household.over_budget == 0);
  CHECK(household.most * 2 <= default_chart_budget);
  CHECK(preferences.over_budget == 0);
  CHECK(preferences.most * 2 <= preference_chart_budget);
  CHECK(navigation.over_budget * 50 <= navigation.sentences);
  // Nearly every household sentence is compared with the reference (at most 1 % of the
  // commands and 3 % of the preferences may outgrow its budget as the grammar grows), most
  // navigation paraphrases (a share of all of them: under the sanitizers, where every 8th is
  // parsed, the share of a sample is not checked).
  if (tandem::testing::sanitized) return;
  CHECK(household.compared * 100 >= household.sentences * 99);
  CHECK(navigation.compared * 4 >= navigation.sentences * 3);
  CHECK(preferences.compared * 100 >= preferences.sentences * 97);
}

namespace {

/// The places `text` names over `vocabulary`, as the lexer reads them (its place edges:
/// "the kitchen" and "kitchen" are two).
std::set<std::string> places_named(const std::string& text,
                                   const tandem::nl::Vocabulary& vocabulary) {
  using tandem::nl::grammar::Term;
  const auto lx = tandem::nl::grammar::lex_command(text, vocabulary);
  std::set<std::string> out;
  for (std::size_t e = 0; e < lx.edges.size(); ++e)
    if (lx.edges[e].term == static_cast<int>(Term::place)) out.insert(lx.values[e].text);
  return out;
}

}  // namespace

TEST_CASE("Vocabulary index: a few vocabularies cached per thread, a changed one never stale",
          "[nl][grammar][vocabulary]") {
  using tandem::nl::Vocabulary;
  using tandem::nl::grammar::reader_detail::vocabulary_index_cache;
  using tandem::nl::grammar::reader_detail::VocabularyIndexCache;
  using Names = std::set<std::string>;
  const std::size_t built = vocabulary_index_cache().builds;
  Vocabulary home = Vocabulary::from_names({"kitchen", "room1", "vacuum_room1"});
  const Vocabulary office = Vocabulary::from_names({"garage", "desk_a", "book"});
  // Two worlds in turn: each index is built once.
  for (int round = 0; round < 3; ++round) {
    CHECK(places_named("go to the kitchen", home) == Names{"kitchen"});
    CHECK(places_named("go to the kitchen", office).empty());
    CHECK(places_named("go to the garage", office) == Names{"garage"});
  }
  CHECK(vocabulary_index_cache().builds == built + 2);
  // The same names made into a vocabulary again (names given with each request) share the
  // index by its content; a vocabulary of other names does not.
  const Vocabulary office_again = Vocabulary::from_names({"garage", "desk_a", "book"});
  CHECK(places_named("go to the garage", office_again) == Names{"garage"});
  CHECK(places_named("go to the kitchen", Vocabulary::from_names({"kitchen", "room1"})) ==
        Names{"kitchen"});
  CHECK(vocabulary_index_cache().builds == built + 3);
  // A changed vocabulary is read with its new words at once, and a copy shares its index.
  home.add_phrases("kitchen", {"the galley"});
  CHECK(places_named("go to the galley", home) == Names{"kitchen"});
  const Vocabulary copy = home;
  CHECK(places_named("go to the galley", copy) == Names{"kitchen"});
  CHECK(vocabulary_index_cache().builds == built + 4);
  // A vocabulary moved from keeps its revision but not its entries: it names no place (an
  // index kept by revision alone would still read the kitchen in it).
  const Vocabulary moved = std::move(home);
  CHECK(places_named("go to the galley", moved) == Names{"kitchen"});
  CHECK(places_named("go to the kitchen", home).empty());  // NOLINT(bugprone-use-after-move)
  // More worlds than the cache holds: the least recently read is built again, and right.
  std::vector<Vocabulary> worlds;
  for (std::size_t i = 0; i <= VocabularyIndexCache::capacity; ++i)
    worlds.push_back(Vocabulary::from_names({"room" + std::to_string(i + 1)}));
  const std::size_t before = vocabulary_index_cache().builds;
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < worlds.size(); ++i) {
      INFO("world " << i << ", round " << round);
      CHECK(places_named("go to room " + std::to_string(i + 1), worlds[i]) ==
            Names{"room" + std::to_string(i + 1)});
    }
  CHECK(vocabulary_index_cache().builds == before + 2 * worlds.size());
}

}  // namespace chart_test
