// SPDX-License-Identifier: MIT
/// \file `nl::explain`: what it says for each construction, and the round trip on every
/// formula of the development sets: explain, translate back with the offline translator,
/// the same language (`tandem::testing::same_language`).

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/explain.hpp>
#include <tandem/nl/offline_translator.hpp>

#include "support/household_set.hpp"
#include "support/household_world.hpp"
#include "support/paraphrase_set.hpp"
#include "support/same_language.hpp"
#include "support/sanitizer.hpp"

namespace explain_test {

using namespace tandem::nl;
using Catch::Matchers::Contains;
using tandem::ltl::Formula;
using tandem::ltl::parse;

namespace {

const Vocabulary& household() { return tandem::testing::household_vocabulary(); }

std::string said(const std::string& formula, const Vocabulary& v = household(),
                 TextKind kind = TextKind::command) {
  return explain(parse(formula), v, kind).text;
}

/// Explains `f`, translates the explanation back, and compares the DFAs; on a difference,
/// says what was said and read.
struct RoundTrip {
  bool same = false;
  std::string text;
  std::string back;
};

RoundTrip round_trip(Formula f, const Vocabulary& v, TextKind kind = TextKind::command) {
  RoundTrip r;
  r.text = explain(f, v, kind).text;
  try {
    const Formula g = OfflineTranslator{}.translate({r.text, kind, v});
    r.back = tandem::ltl::to_string(g);
    r.same = tandem::testing::same_language(f, g);
  } catch (const TranslationError& e) {
    r.back = std::string("refused: ") + e.what();
  }
  return r;
}

/// The distinct formulas of column `column` (0-based) of a tab-separated set.
std::vector<std::string> formulas_of(const std::string& path, std::size_t column) {
  std::ifstream in(path);
  std::set<std::string> seen;
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    for (std::size_t k = 0; k <= column && std::getline(ss, cell, '\t'); ++k) {
    }
    if (!cell.empty() && seen.insert(cell).second) out.push_back(cell);
  }
  return out;
}

/// The vocabulary of a navigation formula: its own propositions, as places.
Vocabulary places_of(Formula f) {
  std::vector<std::string> names;
  for (const auto& ap : tandem::ltl::atomic_propositions(f)) names.push_back(ap);
  return Vocabulary::from_names(names);
}

}  // namespace

TEST_CASE("Explain: household constructions in the vocabulary's words", "[nl][explain]") {
  CHECK(said("F vacuum_room1") == "vacuum room 1");
  CHECK(said("F kitchen") == "go to the kitchen");
  CHECK(said("F book") == "pick up the book");
  CHECK(said("F dishes") == "do the dishes");
  CHECK(said("F(vacuum_room1 & F mop_room1)") == "vacuum room 1, then mop room 1");
  CHECK(said("(!mop_room1 U vacuum_room1) & F mop_room1 & G !kitchen") ==
        "vacuum room 1 before you mop room 1; never enter the kitchen");
  CHECK(said("F(book & F desk_a) & F(juice & F desk_a)") ==
        "take the book and the juice to desk A");
  CHECK(said("F(cup & F desk_b)") == "take the cup to desk B");
  CHECK(said("F(book & F(desk_a & F(juice & F desk_b)))") ==
        "take the book to desk A, then take the juice to desk B");
  CHECK(said("F vacuum_room1 & F vacuum_room2 & F laundry") ==
        "vacuum room 1, vacuum room 2 and do the laundry, in any order");
  CHECK(said("G !kitchen & G !hall") == "never enter the kitchen or the hall");
  CHECK(said("!kitchen U desk_a") == "keep out of the kitchen until you go to desk A");
  // A task or an object held back is not "kept out of": it is not done yet.
  CHECK(said("!mop_room2 U vacuum_room2") == "do not mop room 2 until you vacuum room 2");
  CHECK(said("!book U room1") == "do not pick up the book until you go to room 1");
  CHECK(said("G(trash -> F dishes)") ==
        "whenever you take out the trash, do the dishes afterwards");
}

TEST_CASE("Explain: navigation patterns", "[nl][explain]") {
  const Vocabulary v = Vocabulary::from_names({"a", "b", "c"});
  CHECK(said("F a & F b", v) == "go to a and go to b, in any order");
  CHECK(said("(!b U a) & (!c U b) & F c", v) ==
        "go to a before you go to b and go to b before you go to c");
  CHECK(said("G(a -> X b)", v) == "whenever you are in a, go to b at the very next step");
  CHECK(said("G(a -> X G !b)", v) == "once you are in a, never enter b again");
  CHECK(said("G(a <-> X b)", v) ==
        "go to b right after you go to a, and only right after you go to a");
  CHECK(said("G F a & G F b", v) ==
        "go to a again and again, forever; go to b again and again, "
        "forever");
  CHECK(said("a U b", v) == "stay in a until you go to b");
  CHECK(said("F(a & (a U (!a & F a)))", v) == "go to a at least twice");
  CHECK(said("F a & !F(a & (a U (!a & F a)))", v) == "go to a exactly once");
  CHECK(said("!F(a & (a U (!a & F(a & (a U (!a & F a))))))", v) == "go to a at most twice");
}

TEST_CASE("Explain: preferences say who does each task", "[nl][explain][pref]") {
  CHECK(said("!water_plants & dishes", household(), TextKind::preference) ==
        "I'll water the plants myself; you do the dishes");
  CHECK(said("mop_room2", household(), TextKind::preference) == "you mop room 2");
  CHECK(said("true", household(), TextKind::preference) ==
        "no preference: the robots may do every task");
}

TEST_CASE("Explain: what no construction reads is said operator by operator", "[nl][explain]") {
  const Vocabulary v = Vocabulary::from_names({"a", "b"});
  const Explanation x = explain(parse("X[!] a | (a W b)"), v);
  CHECK(x.literal_clauses == 1);
  CHECK(x.text ==
        "either (there is a next step, and at it you are in a) or (you are in a until "
        "you are in b, or to the end)");
  const Explanation y = explain(parse("F a & X b"), v);
  CHECK(y.literal_clauses == 1);
  CHECK(y.clauses == std::vector<std::string>{"go to a",
                                              "at the next step, if there is one, you "
                                              "are in b"});
  CHECK(explain(parse("true"), v).text == "nothing is asked");
  CHECK(explain(parse("false"), v).text == "impossible");
  // A name the vocabulary lacks is read as a place named by its words.
  CHECK(explain(parse("F red_room"), Vocabulary{}).text == "go to the red room");
}

TEST_CASE("Explain: the round trip on the navigation development sets", "[nl][explain][round]") {
  std::vector<std::string> formulas = formulas_of(TANDEM_TEST_DATA "/paraphrases_dev.tsv", 2);
  for (const auto& f : formulas_of(TANDEM_TEST_DATA "/commands_dev.tsv", 1)) formulas.push_back(f);
  REQUIRE(formulas.size() > 100);
  std::size_t same = 0;
  std::size_t tried = 0;
  // Under the sanitizers every 8th formula (252 s for all of them there).
  for (std::size_t i = 0; i < formulas.size(); i += tandem::testing::sample_stride) {
    const Formula f = parse(formulas[i]);
    const RoundTrip r = round_trip(f, places_of(f));
    INFO(formulas[i] << "\n  said: " << r.text << "\n  read: " << r.back);
    CHECK(r.same);
    same += r.same ? 1 : 0;
    ++tried;
  }
  WARN("navigation round trip: " << same << " of " << tried);
}

TEST_CASE("Explain: the round trip on household formulas", "[nl][explain][round]") {
  // Written for this test by the household conventions (shared/notes/household-semantics.md),
  // beside the table.
  const std::vector<std::string> commands = {
      "F vacuum_room1",
      "F dishes & F laundry",
      "(!mop_room1 U vacuum_room1) & F mop_room1",
      "(!mop_room2 U vacuum_room2) & F mop_room2 & G !kitchen",
      "F vacuum_room1 & F vacuum_room2 & F mop_room2 & (!vacuum_room1 U mop_room2)",
      "F vacuum_room1 & F vacuum_room2 & F vacuum_room3 & F vacuum_room4",
      "F dishes & G !kitchen",
      "G(trash -> F dishes)",
      "!hall U vacuum_room2",
      "!mop_room2 U vacuum_room2",
      "!book U room1",
      "G !kitchen & G !hall & G !cup",
      "F(trash & F(dishes & F laundry))",
      "G(vacuum_room1 -> F mop_room1)",
      "F(room1 & F kitchen)",
      "F book",
      "F mop_room4 | F vacuum_room4",
      "(!kitchen U trash) & F kitchen",
  };
  for (const std::string& text : commands) {
    const RoundTrip r = round_trip(parse(text), household());
    INFO(text << "\n  said: " << r.text << "\n  read: " << r.back);
    CHECK(r.same);
  }
  // Counts and repetition of a task read back (the grammar's count and repeat rules).
  const std::vector<std::pair<std::string, std::string>> counted = {
      {"G F vacuum_room1", "vacuum room 1 again and again, forever"},
      {"F(vacuum_room3 & (vacuum_room3 U (!vacuum_room3 & F vacuum_room3)))",
       "vacuum room 3 at least twice"},
  };
  for (const auto& [text, explanation] : counted) {
    const RoundTrip r = round_trip(parse(text), household());
    INFO(text << "\n  said: " << r.text << "\n  read: " << r.back);
    CHECK(r.text == explanation);
    CHECK(r.same);
  }
  // What the typed grammar still misreads: the explanation is right, the reading back is
  // not (two sequences joined by ";" chain into one). Its explanation is checked; the round
  // trip only warns until the grammar reads it.
  const std::vector<std::pair<std::string, std::string>> misread = {
      {"F(vacuum_room1 & F mop_room1) & F(vacuum_room2 & F mop_room2)",
       "vacuum room 1, then mop room 1; vacuum room 2, then mop room 2"},
  };
  for (const auto& [text, explanation] : misread) {
    const RoundTrip r = round_trip(parse(text), household());
    CHECK(r.text == explanation);
    if (!r.same)
      WARN("not read back yet: " << text << "\n  said: " << r.text << "\n  read: " << r.back);
  }
  for (const char* text : {"dishes", "mop_room2", "!dishes & !laundry & trash",
                           "vacuum_room1 & vacuum_room2 & !mop_room1"}) {
    const RoundTrip r = round_trip(parse(text), household(), TextKind::preference);
    INFO(text << "\n  said: " << r.text << "\n  read: " << r.back);
    CHECK(r.same);
  }
}

TEST_CASE("Explain: the round trip on the preference development set", "[nl][explain][round]") {
  for (const std::string& text : formulas_of(TANDEM_TEST_DATA "/preferences_dev.tsv", 1)) {
    const Formula f = parse(text);
    const RoundTrip r = round_trip(f, places_of(f), TextKind::preference);
    INFO(text << "\n  said: " << r.text << "\n  read: " << r.back);
    CHECK(r.same);
  }
}

TEST_CASE("Explain: the round trip on the household development sets", "[nl][explain][round]") {
  // Every distinct gold of the household commands and preferences dev sets (never the held
  // out ones), over its world's vocabulary: explained, read back by the offline translator,
  // the same DFA. Not every explanation reads back yet: of 222 command golds, 5 are read
  // literally (`F(a & F b & F c)`) and the grammar misreads or refuses 12 more (sequences
  // joined by ";", three objects to one place); the floors are today's counts (203 of 222,
  // 95 of 95), so a regression fails. (205 before the grammar learned to refuse a parse
  // that skips every word of an ordering phrase: two explanations are refused since.)
  const std::string dir = TANDEM_TEST_DATA;
  const auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
  const auto commands = tandem::testing::read_household_set(dir + "/household_commands_dev.tsv");
  const auto preferences =
      tandem::testing::read_household_set(dir + "/household_preferences_dev.tsv");
  REQUIRE(worlds);
  REQUIRE(commands);
  REQUIRE(preferences);
  std::map<std::string, Vocabulary> vocabulary;
  for (const auto& e : *worlds)
    if (vocabulary.count(e.world) == 0)
      vocabulary[e.world] = Vocabulary::from_names(tandem::testing::world_names(*worlds, e.world));
  for (const auto& [rows, kind, floor] :
       {std::tuple{&*commands, TextKind::command, std::size_t{203}},
        std::tuple{&*preferences, TextKind::preference, std::size_t{95}}}) {
    std::set<std::pair<std::string, std::string>> seen;  // (world, gold)
    std::size_t same = 0;
    std::string misses;  // the first few, to say why
    for (const auto& row : *rows) {
      if (!row.scored() || !seen.insert({row.world, row.gold}).second) continue;
      const RoundTrip r = round_trip(parse(row.gold), vocabulary.at(row.world), kind);
      same += r.same ? 1 : 0;
      if (!r.same && seen.size() - same <= 25)
        misses += "\n" + row.gold + "\n  said: " + r.text + "\n  read: " + r.back;
    }
    WARN("household " << to_string(kind) << " round trip: " << same << " of " << seen.size()
                      << misses);
    CHECK(same >= floor);
  }
}

}  // namespace explain_test
