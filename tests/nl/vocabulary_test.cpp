// SPDX-License-Identifier: MIT
/// \file Tests of `nl::Vocabulary`: kinds and fields derived from names, phrases with
/// inflections and synonyms, one entry per phrase, user words, bad names; the inflection
/// rules against WordNet's exception list when it is installed.

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/nl/detail/english_words.hpp>
#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

#include "support/household_world.hpp"
#include "support/skip.hpp"

namespace vocabulary_test {

namespace {

using tandem::nl::EntryKind;
using tandem::nl::Vocabulary;
using tandem::nl::VocabularyEntry;
using tandem::nl::VocabularyError;

/// The demo's world (issue 12).
const std::vector<std::string>& demo_names = tandem::testing::household_names();

bool has_phrase(const Vocabulary& v, const std::string& name, const std::string& phrase) {
  const VocabularyEntry* e = v.find(name);
  REQUIRE(e != nullptr);
  return std::find(e->phrases.begin(), e->phrases.end(), phrase) != e->phrases.end();
}

/// The entry whose phrases include `phrase` ("" if none; "?" if several).
std::string owner(const Vocabulary& v, const std::string& phrase) {
  std::string who;
  for (const auto& e : v.entries())
    if (std::find(e.phrases.begin(), e.phrases.end(), phrase) != e.phrases.end())
      who = who.empty() ? e.name : "?";
  return who;
}

}  // namespace

TEST_CASE("Vocabulary: kinds and fields derived from the demo's names", "[nl][vocabulary]") {
  const Vocabulary v = Vocabulary::from_names(demo_names);
  REQUIRE(v.size() == demo_names.size());
  CHECK(v.names() == demo_names);
  CHECK(v.names(EntryKind::place) == std::vector<std::string>{"room1", "room2", "room3", "room4",
                                                              "kitchen", "hall", "bins", "desk_a",
                                                              "desk_b"});
  CHECK(v.names(EntryKind::object) == std::vector<std::string>{"book", "juice", "cup"});
  CHECK(v.names(EntryKind::task).size() == 12);

  const auto* vac = v.find("vacuum_room1");
  REQUIRE(vac != nullptr);
  CHECK(vac->kind == EntryKind::task);
  CHECK(vac->verb == "vacuum");
  CHECK(vac->place == "room1");
  CHECK(vac->thing.empty());

  const auto* water = v.find("water_plants");
  REQUIRE(water != nullptr);
  CHECK(water->verb == "water");
  CHECK(water->thing == "plants");
  CHECK(water->place.empty());

  const auto* dishes = v.find("dishes");
  REQUIRE(dishes != nullptr);
  CHECK(dishes->kind == EntryKind::task);
  CHECK(dishes->verb.empty());
  CHECK(dishes->thing == "dishes");
  CHECK(v.find("trash")->thing == "trash");
  CHECK(v.find("laundry")->thing == "laundry");
  CHECK(v.find("desk_a")->kind == EntryKind::place);
  CHECK(v.find("garage") == nullptr);
  CHECK(tandem::nl::to_string(EntryKind::object) == "object");
}

TEST_CASE("Vocabulary: phrases with inflections and the lexicon's synonyms", "[nl][vocabulary]") {
  const Vocabulary v = demo_names;  // implicit, as call sites with a list of names use it
  // Places.
  CHECK(has_phrase(v, "room1", "room 1"));
  CHECK(has_phrase(v, "room1", "room one"));
  CHECK(has_phrase(v, "room1", "room1"));
  CHECK(has_phrase(v, "kitchen", "the kitchen"));
  CHECK(has_phrase(v, "desk_a", "desk a"));
  // Tasks done in a place: every form of the verb, its synonyms, the noun of action.
  for (const char* p : {"vacuum room 1", "vacuums room 1", "vacuumed room 1", "vacuuming room 1",
                        "the vacuuming of room 1", "hoover room 1", "hoovering room 1"})
    CHECK(has_phrase(v, "vacuum_room1", p));
  for (const char* p :
       {"mop room 2", "mopping room 2", "mopped room 2", "the mopping of room 2", "mop room two"})
    CHECK(has_phrase(v, "mop_room2", p));
  // Tasks named by their thing.
  CHECK(owner(v, "do the dishes") == "dishes");
  CHECK(owner(v, "the washing-up") == "dishes");
  CHECK(owner(v, "washing up") == "dishes");
  CHECK(owner(v, "the washing") == "laundry");
  CHECK(owner(v, "do the laundry") == "laundry");
  CHECK(owner(v, "the rubbish") == "trash");
  CHECK(owner(v, "take out the trash") == "trash");
  CHECK(owner(v, "take the trash out") == "trash");
  CHECK(owner(v, "taking out the rubbish") == "trash");
  CHECK(owner(v, "took the garbage out") == "trash");
  CHECK(owner(v, "water the plants") == "water_plants");
  CHECK(owner(v, "watering the plants") == "water_plants");
  CHECK(owner(v, "the watering") == "water_plants");
  CHECK(owner(v, "the plants") == "water_plants");
  // A task named by its thing says its imperative first.
  CHECK(v.find("dishes")->phrases.front() == "do the dishes");
  CHECK(v.find("trash")->phrases.front() == "take out the trash");
  CHECK(v.find("water_plants")->phrases.front() == "water the plants");
  CHECK(v.find("vacuum_room1")->phrases.front() == "vacuum room 1");
  // Objects.
  CHECK(owner(v, "the book") == "book");
  CHECK(owner(v, "juice") == "juice");
  // "the bins" spells the place `bins`: the trash task keeps only the phrases with a verb.
  CHECK(owner(v, "the bins") == "bins");
  CHECK(owner(v, "bins") == "bins");
  CHECK(owner(v, "take the bins out") == "trash");
  CHECK(owner(v, "empty the bins") == "trash");
  // Four mop tasks: "the mopping" alone names none of them.
  CHECK(owner(v, "the mopping").empty());
}

TEST_CASE("Vocabulary: every phrase names one entry", "[nl][vocabulary]") {
  const Vocabulary v = demo_names;
  std::map<std::string, std::string> seen;
  for (const auto& e : v.entries()) {
    CHECK_FALSE(e.phrases.empty());
    for (const auto& p : e.phrases) {
      INFO(p);
      CHECK(p == tandem::nl::detail::vocabulary::normal_phrase(p));
      const auto [it, fresh] = seen.emplace(p, e.name);
      CHECK((fresh || it->second == e.name));
    }
  }
}

TEST_CASE("Vocabulary: a gerund alone names the one task of its verb", "[nl][vocabulary]") {
  const Vocabulary v{"room1", "room2", "vacuum_room1", "vacuum_room2", "mop_room2"};
  CHECK(owner(v, "the mopping") == "mop_room2");
  CHECK(owner(v, "mopping") == "mop_room2");
  CHECK(owner(v, "the vacuuming").empty());
}

TEST_CASE("Vocabulary: names that are not in the lexicon", "[nl][vocabulary]") {
  const Vocabulary v{"a",           "b",       "DeskA",      "vacuum_garage",
                     "living_room", "red_cup", "do_laundry", "rubbish"};
  CHECK(v.find("a")->kind == EntryKind::place);
  CHECK(v.find("a")->phrases.front() == "a");
  CHECK(v.find("DeskA")->kind == EntryKind::place);
  CHECK(has_phrase(v, "DeskA", "desk a"));
  // A task whose place is no entry: the place is the rest of its name.
  const auto* g = v.find("vacuum_garage");
  CHECK(g->kind == EntryKind::task);
  CHECK(g->place == "garage");
  CHECK(has_phrase(v, "vacuum_garage", "vacuum the garage"));
  CHECK(v.find("living_room")->kind == EntryKind::place);
  CHECK(has_phrase(v, "living_room", "the living room"));
  CHECK(v.find("red_cup")->kind == EntryKind::object);
  CHECK(v.find("do_laundry")->thing == "laundry");
  CHECK(v.find("do_laundry")->verb == "do");
  CHECK(v.find("rubbish")->thing == "trash");
  CHECK(owner(v, "take out the trash") == "rubbish");
}

TEST_CASE("Vocabulary: user words, descriptions and entries", "[nl][vocabulary]") {
  Vocabulary v{"room1", "desk_a", "vacuum_room1"};
  v.add_phrases("desk_a", {"The  big DESK", "my desk"});
  CHECK(has_phrase(v, "desk_a", "the big desk"));
  CHECK(has_phrase(v, "desk_a", "my desk"));
  v.add_phrases("room1", {"the study"});
  CHECK(has_phrase(v, "vacuum_room1", "vacuum the study"));
  v.describe("desk_a", "the big desk by the window");
  CHECK(v.find("desk_a")->description == "the big desk by the window");

  // An entry with its own fields and no phrases gets derived phrases.
  VocabularyEntry e;
  e.name = "clean_r1";
  e.kind = EntryKind::task;
  e.verb = "dust";
  e.place = "room1";
  v.add(e);
  CHECK(v.size() == 4);
  CHECK(has_phrase(v, "clean_r1", "dusting room 1"));
  CHECK(v.find("clean_r1")->verb == "dust");
  // Replacing keeps the position; given phrases are the entry's phrases.
  e.phrases = {"Polish The Floor"};
  v.add(e);
  CHECK(v.size() == 4);
  CHECK(v.names().back() == "clean_r1");
  CHECK(v.find("clean_r1")->phrases == std::vector<std::string>{"polish the floor"});
  // The kind is kept as given ("laundry" may be a place of a scenario); a task with no
  // fields gets them from its name.
  v.add({"laundry", EntryKind::place, "", "", "", {}, ""});
  CHECK(v.find("laundry")->kind == EntryKind::place);
  CHECK(has_phrase(v, "laundry", "the laundry"));
  v.add({"mop_room1", EntryKind::task, "", "", "", {}, ""});
  CHECK(v.find("mop_room1")->verb == "mop");
  CHECK(v.find("mop_room1")->place == "room1");
}

TEST_CASE("Vocabulary: bad names and unknown names are clear errors", "[nl][vocabulary]") {
  CHECK_THROWS_AS(Vocabulary::from_names({"room1", ""}), VocabularyError);
  CHECK_THROWS_WITH(Vocabulary::from_names({"room1", ""}),
                    Catch::Contains("position 2") && Catch::Contains("empty"));
  CHECK_THROWS_WITH(Vocabulary::from_names({"a\"b"}), Catch::Contains("a\"b"));
  CHECK_THROWS_AS(Vocabulary::from_names({"a\nb"}), VocabularyError);
  Vocabulary v{"room1"};
  CHECK_THROWS_WITH(v.add_phrases("garage", {"the garage"}), Catch::Contains("garage"));
  CHECK_THROWS_AS(v.add_phrases("room1", {"  "}), VocabularyError);
  CHECK_THROWS_AS(v.describe("garage", "x"), VocabularyError);
  CHECK_THROWS_AS(v.add(VocabularyEntry{}), VocabularyError);
  // A repeated name is read once.
  CHECK(Vocabulary::from_names({"a", "b", "a"}).size() == 2);
  CHECK(Vocabulary().empty());
}

TEST_CASE("Vocabulary: a request takes a list of names", "[nl][vocabulary]") {
  const std::vector<std::string> names = {"room1", "vacuum_room1"};
  tandem::nl::TranslationRequest a{"vacuum room 1", tandem::nl::TextKind::command, names};
  tandem::nl::TranslationRequest b{"go to a", tandem::nl::TextKind::command, {"a", "b"}};
  tandem::nl::TranslationRequest c{"go to a", tandem::nl::TextKind::command, {}};
  CHECK(a.vocabulary.names() == names);
  CHECK(b.vocabulary.size() == 2);
  CHECK(c.vocabulary.empty());
}

TEST_CASE("Vocabulary: inflection rules", "[nl][vocabulary][inflect]") {
  using tandem::nl::detail::verb_forms;
  const auto mop = verb_forms("mop");
  CHECK(mop.third == "mops");
  CHECK(mop.past == "mopped");
  CHECK(mop.gerund == "mopping");
  CHECK(verb_forms("vacuum").past == "vacuumed");
  CHECK(verb_forms("water").gerund == "watering");
  CHECK(verb_forms("tidy").past == "tidied");
  CHECK(verb_forms("tidy").third == "tidies");
  CHECK(verb_forms("wipe").gerund == "wiping");
  CHECK(verb_forms("wash").third == "washes");
  CHECK(verb_forms("do").third == "does");
  CHECK(verb_forms("do").participle == "done");
  CHECK(verb_forms("take out").past == "took out");
  CHECK(verb_forms("take out").gerund == "taking out");
  CHECK(tandem::nl::detail::plural("dish") == "dishes");
  CHECK(tandem::nl::detail::plural("library") == "libraries");
}

TEST_CASE("Vocabulary: inflections agree with WordNet's exception list",
          "[nl][vocabulary][inflect]") {
  // WordNet 3.0's verb.exc (Debian `wordnet-base`) lists the forms its morphology cannot
  // derive by rule ("mopped mop", "took take"): each must be one of ours.
  std::ifstream in("/usr/share/wordnet/verb.exc");
  if (!in)
    TANDEM_SKIP("/usr/share/wordnet/verb.exc is not installed (Debian package wordnet-base)");
  std::vector<std::string> lemmas;
  namespace hh = tandem::nl::detail::household;
  for (const auto& v : hh::task_verbs) {
    lemmas.emplace_back(v.lemma);
    for (auto s : tandem::nl::detail::vocabulary::alternatives(v.synonyms))
      lemmas.emplace_back(s.substr(0, s.find(' ')));
  }
  for (const auto& t : hh::task_things)
    for (auto s : tandem::nl::detail::vocabulary::alternatives(t.verbs))
      lemmas.emplace_back(s.substr(0, s.find(' ')));
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string form, lemma;
    ss >> form >> lemma;
    if (std::find(lemmas.begin(), lemmas.end(), lemma) == lemmas.end()) continue;
    const auto forms = tandem::nl::detail::verb_forms(lemma).all();
    INFO(form << " " << lemma);
    CHECK(std::find(forms.begin(), forms.end(), form) != forms.end());
    ++checked;
  }
  CHECK(checked >= 8);
}

TEST_CASE("English words: the lists' own search finds every word and no other",
          "[nl][vocabulary][english]") {
  // english_words.hpp searches its '|'-separated literals in place (no table built at run
  // time); checked against a plain binary search over the words split out here, for every
  // word and for every word with one letter left out or put in.
  namespace english = tandem::nl::detail::english;
  const auto words = [](const auto& lists) {
    std::vector<std::string_view> out;
    for (std::string_view list : lists)
      for (std::size_t from = 0, i = 0; i < list.size(); ++i)
        if (list[i] == '|') {
          out.push_back(list.substr(from, i - from));
          from = i + 1;
        }
    return out;
  };
  const auto lemmas = words(english::lemmas), irregular = words(english::irregular);
  CHECK(lemmas.size() == 17277);
  CHECK(irregular.size() == 1794);
  REQUIRE(std::is_sorted(lemmas.begin(), lemmas.end()));
  REQUIRE(std::is_sorted(irregular.begin(), irregular.end()));
  int missed = 0, disagree = 0;
  for (const auto* list : {&lemmas, &irregular}) {
    const bool lemma = list == &lemmas;
    const auto search = [&](std::string_view w) {
      return lemma ? english::english_detail::is_lemma(w)
                   : english::english_detail::is_irregular(w);
    };
    for (const std::string_view w : *list) {
      missed += search(w) ? 0 : 1;
      for (std::size_t k = 0; k < w.size(); ++k) {
        std::string shorter(w), longer(w);
        shorter.erase(k, 1);
        longer.insert(k, 1, 'e');
        for (const std::string& x : {shorter, longer})
          disagree +=
              search(x) == std::binary_search(list->begin(), list->end(), std::string_view(x)) ? 0
                                                                                               : 1;
      }
    }
  }
  CHECK(missed == 0);
  CHECK(disagree == 0);
  for (const char* w : {"", "a", "zzzzzz", "Plant", "1plant", "{"})
    CHECK_FALSE(english::english_detail::is_lemma(w));
  CHECK(english::is_english("plants"));
  CHECK(english::is_english("putting"));
  CHECK(english::is_english("mice"));
  CHECK_FALSE(english::is_english("dishs"));
  CHECK_FALSE(english::is_english("moop"));
}

}  // namespace vocabulary_test
