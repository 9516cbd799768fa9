// SPDX-License-Identifier: MIT
/// \file Tests of the preference grammar (`nl/grammar/preference_*.hpp`): one row per rule
/// (a rule with no row fails the coverage test), polarity that follows who does the task,
/// exceptions and quantifiers over the vocabulary's tasks, the second reading, metamorphic
/// relations (renamed tasks, synonyms), and refusals that name the word and its column.
/// Preferences are conjunctions of literals, so formulas compare by their literal sets
/// (`==` after `ltl::conjunction` sorts them) and by DFA equivalence where they differ.

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/grammar/preference_reader.hpp>
#include <tandem/nl/offline_translator.hpp>

#include "support/household_set.hpp"
#include "support/same_language.hpp"

namespace preference_grammar_test {

namespace {

using tandem::ltl::Formula;
using tandem::nl::OfflineTranslator;
using tandem::nl::TextKind;
using tandem::nl::TranslationError;
using tandem::nl::Vocabulary;

/// The demo's world (issue 12), with the household sets' tasks of its garden.
const Vocabulary& household() {
  static const Vocabulary v = std::vector<std::string>{
      "room1",        "room2",        "room3",        "room4",        "kitchen",    "hall",
      "vacuum_room1", "vacuum_room2", "vacuum_room3", "vacuum_room4", "mop_room1",  "mop_room2",
      "mop_room3",    "mop_room4",    "dishes",       "laundry",      "trash",      "water_plants",
      "book",         "patio",        "porch",        "sweep_patio",  "sweep_porch"};
  return v;
}

constexpr auto same = tandem::testing::same_language;

Formula f(const std::string& text) { return tandem::ltl::parse(text); }

Formula preference(const std::string& text, const Vocabulary& v = household()) {
  return OfflineTranslator{}.preference(text, v);
}

struct Row {
  const char* rule;
  const char* text;
  const char* formula;
};

/// One row per rule name of `preference_rules()`: a sentence whose best reading uses it (an
/// elliptic variant, "... (the tasks just named)", or its pattern), and its meaning.
const std::vector<Row> rule_rows = {
    {"text: one clause", "I will do the dishes", "!dishes"},
    {"text: clauses", "I will do the dishes, you do the laundry", "!dishes & laundry"},
    {"text: clauses side by side", "I will do the dishes you do the laundry", "!dishes & laundry"},
    {"sep", "I will do the dishes; you do the laundry", "!dishes & laundry"},
    {"sep: and so", "I love doing the dishes, so I will do them", "!dishes"},
    {"sep: , and", "I will do the dishes, and you do the laundry", "!dishes & laundry"},
    {"sep: , which", "you do everything except the dishes, which I will do", "!dishes"},
    {"tasks: one", "could you take out the trash", "trash"},
    {"tasks: and", "could you do the dishes and the laundry", "dishes & laundry"},
    {"tasks: ,", "could you do the dishes, the laundry and the trash", "dishes & laundry & trash"},
    {"tasks: , and", "could you do the dishes, the laundry, and the trash",
     "dishes & laundry & trash"},
    {"item: a task", "the laundry is yours", "laundry"},
    {"item: a reference", "I love the dishes, leave them to me", "!dishes"},
    {"item: a reference", "you do the dishes and the laundry, I do not want to do either",
     "dishes & laundry"},
    {"item: everything", "the dishes and the laundry: you do everything", "dishes & laundry"},
    {"item: the rest", "I will handle the rest, you do the dishes", "dishes"},
    {"item: all the <verb>ing", "I will do all the mopping",
     "!mop_room1 & !mop_room2 & !mop_room3 & !mop_room4"},
    {"item: all the <task>", "all the laundry is yours", "laundry"},
    {"item: <verb> <places>", "I will mop rooms 1 and 2", "!mop_room1 & !mop_room2"},
    {"item: <verbs> <places>", "please vacuum and mop room 3", "vacuum_room3 & mop_room3"},
    {"item: <verb> it", "the dishes, one of you can wash them", "dishes"},
    {"item: <verb> it", "you vacuum room 1 and I will mop it", "vacuum_room1 & !mop_room1"},
    {"item: <verb> it", "the plants, water them please", "water_plants"},
    {"tasks: A and B, both of them", "the dishes and the laundry, both of them are yours",
     "dishes & laundry"},
    {"item: <verb> every room", "you can mop every room",
     "mop_room1 & mop_room2 & mop_room3 & mop_room4"},
    {"item: <verb> every room", "I will mop all the rooms",
     "!mop_room1 & !mop_room2 & !mop_room3 & !mop_room4"},
    {"item: <task> <verb>", "the plants watering is yours", "water_plants"},
    {"item: <place> <task>", "I'll do the kitchen dishes", "!dishes"},
    {"item: <verb> <place> <task>", "could you water the kitchen plants", "water_plants"},
    {"item: <places> <verb>", "room 1 and room 2 vacuuming is mine",
     "!vacuum_room1 & !vacuum_room2"},
    {"vocative: robots, <clause>", "robots, the laundry is yours", "laundry"},
    {"likewise: the same for <places>", "you vacuum room 1; likewise room 2",
     "vacuum_room1 & vacuum_room2"},
    {"item: do <places> (the verb said beside)", "I will mop rooms 1 and 2, you do rooms 3 and 4",
     "!mop_room1 & !mop_room2 & mop_room3 & mop_room4"},
    {"claim: T to me", "leave the laundry to the robots and the dishes to me", "laundry & !dishes"},
    {"hand over: T to you", "leave the dishes to me and the trash to the robots",
     "!dishes & trash"},
    {"claim: it is my job to do T", "it is my job to take out the trash", "!trash"},
    {"hand over: it is your job to do T", "it is your job to water the plants", "water_plants"},
    {"refuse: no way am I doing T", "no way am I doing the dishes", "dishes"},
    {"refuse: it is not my job to do T", "it is not my job to do the laundry", "laundry"},
    {"vocative: <clause>, robots", "the laundry is yours, robots", "laundry"},
    {"excepted: a place", "all the mopping is yours except room 4",
     "mop_room1 & mop_room2 & mop_room3 & !mop_room4"},
    {"excepted: a place", "all the mopping is yours except room 4 and room 3",
     "mop_room1 & mop_room2 & !mop_room3 & !mop_room4"},
    {"excepted: tasks", "you do everything except the dishes", "!dishes"},
    {"item: neither", "I will do the dishes and the laundry, so neither of those is for you",
     "!dishes & !laundry"},
    {"places: one", "I will mop room 2 and room 3", "!mop_room2 & !mop_room3"},
    {"places: and", "I will mop room 2 and room 3", "!mop_room2 & !mop_room3"},
    {"places: ,", "I will mop room 1, room 2 and room 3", "!mop_room1 & !mop_room2 & !mop_room3"},
    {"places: rooms 1 and 2", "you mop rooms 1 and 2", "mop_room1 & mop_room2"},
    {"numbers: one", "you mop rooms 1 and 2", "mop_room1 & mop_room2"},
    {"numbers: and", "you mop rooms 1 and 2", "mop_room1 & mop_room2"},
    {"numbers: ,", "you mop rooms 1, 2 and 3", "mop_room1 & mop_room2 & mop_room3"},
    {"verbs: <verb> and <verb>", "I will vacuum and mop room 1", "!vacuum_room1 & !mop_room1"},
    {"topic: tasks named", "the dishes and the laundry: I will do all of them",
     "!dishes & !laundry"},
    {"topic: of tasks", "of the dishes and the laundry, you do everything except the laundry",
     "dishes & !laundry"},
    {"topic: there are tasks",
     "there are the dishes and the trash, and I would like you to do all of it", "dishes & trash"},
    {"except: all but tasks", "I will do all the mopping except mopping room 2",
     "!mop_room1 & mop_room2 & !mop_room3 & !mop_room4"},
    {"except: all, but tasks", "all the mopping is mine, except room 2",
     "!mop_room1 & mop_room2 & !mop_room3 & !mop_room4"},
    {"claim: I do T", "I'll take care of the laundry", "!laundry"},
    {"claim: I want to do T", "I want to do the dishes", "!dishes"},
    {"claim: I do not mind doing T", "I don't mind doing the dishes", "!dishes"},
    {"claim: I do not need help with T", "I do not need help with the laundry", "!laundry"},
    {"claim: T is mine", "the dishes are my job", "!dishes"},
    {"claim: T is mine (the tasks just named)", "the dishes? mine", "!dishes"},
    {"claim: T, I do", "the dishes I will do myself", "!dishes"},
    {"tasks: A, B and C, all",
     "You handle the dishes, the laundry and the trash, all except the trash, which I'll do.",
     "dishes & laundry & !trash"},
    {"item: the other rooms (the verb of a task said beside)",
     "I do room 4's hoovering, u do the other rooms",
     "!vacuum_room4 & vacuum_room1 & vacuum_room2 & vacuum_room3"},
    {"item: <verb> the other rooms", "I'll mop room 1, you mop the other rooms.",
     "!mop_room1 & mop_room2 & mop_room3 & mop_room4"},
    {"tasks: or", "Please don't touch the dishes or the laundry.", "!dishes & !laundry"},
    {"places: or", "dont mop room 1 or room 2 pls", "!mop_room1 & !mop_room2"},
    {"claim: T is mine to <verb>", "The plants are mine to water.", "!water_plants"},
    {"hand over: T is yours to <verb>", "Room 2 is yours to mop.", "mop_room2"},
    {"item: <place> (the verb of a task said beside)", "Room 4, you mop it please.", "mop_room4"},
    {"topic: tasks for me", "mop room 3 and vacuum room 4 for me", "mop_room3 & vacuum_room4"},
    {"excepted: the <verb>ing",
     "vacuum room 3 and mop room 3 for me, except the mopping, I will do that",
     "vacuum_room3 & !mop_room3"},
    {"numbers: 1 through 3", "I will mop rooms 1 through 3",
     "!mop_room1 & !mop_room2 & !mop_room3"},
    {"claim: T: me", "The dishes? Me.", "!dishes"},
    {"hand over: T: you", "The laundry: you.", "laundry"},
    {"claim: it is me who does T", "it is me doing the laundry today", "!laundry"},
    {"refuse: it is not me who does T", "it is not me doing the laundry today", "laundry"},
    {"hand over: it is you who do T", "it is you doing the dishes, not me", "dishes"},
    {"keep off: it is not you who do T", "it is not you doing the dishes", "!dishes"},
    {"keep off: I will not let you near T", "I will not let you near the laundry", "!laundry"},
    {"keep off: do not let you near T", "please don't let the robots near the dishes", "!dishes"},
    {"claim: I do T (its subject said before)",
     "I will leave the laundry to you and do the dishes myself", "laundry & !dishes"},
    {"claim: leave T to me", "leave the laundry to me", "!laundry"},
    {"claim: leave T to me (the tasks just named)", "the laundry, leave that to me", "!laundry"},
    {"claim: let me do T", "let me do the dishes", "!dishes"},
    {"claim: I have T covered", "I have the trash covered", "!trash"},
    {"claim: T is done", "the trash is taken care of", "!trash"},
    {"claim: T is for me", "the dishes are for me", "!dishes"},
    {"claim: I am in charge of T", "I am in charge of the laundry", "!laundry"},
    {"keep off: do not touch T", "please don't touch the laundry", "!laundry"},
    {"keep off: do not touch T (the tasks just named)", "I love the laundry, don't touch",
     "!laundry"},
    {"keep off: do not do T", "do not do the dishes", "!dishes"},
    {"keep off: do not do T (the tasks just named)", "I will mop room 2 myself; please don't.",
     "!mop_room2"},
    {"keep off: you do not do T", "you should not do the dishes", "!dishes"},
    {"keep off: you do not do T (the tasks just named)", "ill mop room 2 myself, u dont",
     "!mop_room2"},
    {"keep off: you do not touch T", "you robots must not touch the laundry", "!laundry"},
    {"keep off: no robot does T", "none of you should do the laundry", "!laundry"},
    {"keep off: no robot touches T", "no robot touches the dishes", "!dishes"},
    {"keep off: no need for you to do T", "there is no need for you to do the dishes", "!dishes"},
    {"keep off: do not you touch T", "don't you worry about the laundry", "!laundry"},
    {"hand over: I hand T over", "I am handing the laundry over", "laundry"},
    {"refuse: I would rather not do T", "I would rather not do the laundry", "laundry"},
    {"keep off: not you", "the dishes are mine, not you", "!dishes"},
    {"keep off: leave T alone", "leave the dishes alone", "!dishes"},
    {"keep off: keep away from T", "please keep away from the laundry", "!laundry"},
    {"keep off: I will not let you do T", "I will not let you do the laundry", "!laundry"},
    {"keep off: I refuse to let you do T", "I refuse to let the robots water my plants",
     "!water_plants"},
    {"keep off: I do not want you to do T", "I don't want you doing the laundry", "!laundry"},
    {"keep off: do not let you do T", "Please don't let the robots mop room 2", "!mop_room2"},
    {"hand over: you do T", "you take the trash out", "trash"},
    {"hand over: please do T", "please take out the trash", "trash"},
    {"hand over: T is yours", "the mopping of room 2 is up to you", "mop_room2"},
    {"hand over: T is yours (the tasks just named)", "the dishes? all yours", "dishes"},
    {"hand over: T, you do", "the dishes one of you can do", "dishes"},
    {"hand over: I would like you to do T", "I would like you robots to do the laundry", "laundry"},
    {"hand over: I would like you to do T (the tasks just named)",
     "the laundry, I would like you to do", "laundry"},
    {"hand over: I leave T to you", "I am leaving the dishes to you", "dishes"},
    {"hand over: T, I leave to you", "the dishes, I leave to you", "dishes"},
    {"hand over: I leave to you T", "I leave to you the dishes", "dishes"},
    {"hand over: T, I leave to you", "the laundry I leave to you", "laundry"},
    {"hand over: I let you do T", "I'll let you do the dishes", "dishes"},
    {"hand over: I hand T over to you", "I am handing the dishes over to you", "dishes"},
    {"hand over: T, I hand over to you", "the watering I am handing over to you", "water_plants"},
    {"hand over: I put you in charge of T", "I am putting you in charge of the laundry", "laundry"},
    {"hand over: you are in charge of T", "you are in charge of the trash", "trash"},
    {"refuse: I hate T", "I hate doing the dishes", "dishes"},
    {"refuse: I hate T (the tasks just named)", "the dishes, I hate", "dishes"},
    {"refuse: hate T", "hate the laundry", "laundry"},
    {"refuse: T is too hard for me", "the laundry is too much for me", "laundry"},
    {"refuse: T is too hard for me (the tasks just named)", "the laundry? too much for me",
     "laundry"},
    {"refuse: I do not want to do T", "I don't want to do the dishes", "dishes"},
    {"refuse: I do not want to do T (the tasks just named)", "the dishes, I do not want to",
     "dishes"},
    {"refuse: I will not do T", "I won't do the laundry", "laundry"},
    {"refuse: I will not do T (the tasks just named)", "the laundry? I will not", "laundry"},
    {"refuse: T is not mine", "the dishes are not my job", "dishes"},
    {"refuse: T is not mine (the tasks just named)", "the dishes, not mine", "dishes"},
    {"refuse: do not let me do T", "Don't let me vacuum room 1", "vacuum_room1"},
    {"refuse: not me", "the dishes? not me", "dishes"},
    {"refuse: do not let me do T (the tasks just named)", "room 1 vacuuming, don't let me",
     "vacuum_room1"},
    {"help: I need help with T", "I need help with the laundry", "laundry"},
    {"help: I need help with T (the tasks just named)", "the laundry, I need help", "laundry"},
    {"help: you help me with T", "could you help me with the dishes", "dishes"},
    {"item: <verb> <task>", "please water my plants", "water_plants"},
    {"hand over: do T (an imperative)", "take care of the laundry for me", "laundry"},
    {"item: rooms <numbers> (the verb of a task said beside)",
     "let's split the mopping: rooms 1 and 3 are mine, rooms 2 and 4 are yours",
     "!mop_room1 & mop_room2 & !mop_room3 & mop_room4"},
    {"topic: split the <verb>ing",
     "split the vacuuming with me: I'll do the first two rooms, you do the last two",
     "!vacuum_room1 & !vacuum_room2 & vacuum_room3 & vacuum_room4"},
    {"claim: leave T to me", "leave the dishes for me", "!dishes"},
    {"correction: T, I mean", "I'll vacuum room 3, room 2 I mean", "!vacuum_room2"},
    {"correction: I mean T", "you mop room 3, I mean room 4", "mop_room4"},
};

/// A rule's name without the elliptic variant's suffix.
std::string base(std::string_view rule) {
  for (const std::string_view suffix : {" (the tasks just named)", " (its subject said before)"})
    if (rule.size() > suffix.size() && rule.substr(rule.size() - suffix.size()) == suffix)
      rule.remove_suffix(suffix.size());
  return std::string(rule);
}

bool uses(const tandem::nl::grammar::PreferenceReading& r, const std::string& rule) {
  for (const auto& u : r.derivation)
    if (base(u.rule) == base(rule)) return true;
  return false;
}

/// A sentence of a scored set, read over a vocabulary: right, wrong (worse than a refusal)
/// or refused, and what was read.
enum class Verdict { right, wrong, refused };
struct Scored {
  Verdict verdict;
  std::string got;
};

/// A gold of REFUSE: the sentence must be refused (refused is right, any answer wrong).
Scored score(const std::string& text, const Vocabulary& v, const std::string& gold) {
  const bool refuse = gold == "REFUSE";
  try {
    const Formula x = preference(text, v);
    return {!refuse && same(x, f(gold)) ? Verdict::right : Verdict::wrong,
            tandem::ltl::to_string(x)};
  } catch (const TranslationError& e) {
    return {refuse ? Verdict::right : Verdict::refused, std::string("(refused) ") + e.what()};
  }
}

/// The sentences of preference_constructions.tsv the grammar reads right (of 356).
constexpr int constructions_right = 347;

/// The sentences of review2_preferences_dev.tsv the grammar reads right (of 75).
constexpr int review2_right = 75;

/// The sentences of review3_preferences_dev.tsv the grammar reads right (of 100).
constexpr int review3_right = 98;

/// The sentences of review5_preferences_dev.tsv the grammar reads right (of 120).
constexpr int review5_right = 114;

/// The sentences of review7_preferences_dev.tsv the grammar reads right (of 120). 78 since the
/// translator refuses text with an arrow as a formula before any reader sees it ("plants ->
/// robots", a texted assignment, was read as `water_plants` by the preference grammar alone).
constexpr int review7_right = 78;

/// The sentences of review9_preferences_dev.tsv the grammar reads right (of 100; a REFUSE row
/// refused is right).
constexpr int review9_right = 98;

}  // namespace

TEST_CASE("Preference grammar: every rule has a row, and every row reads right",
          "[nl][pref][rules]") {
  std::set<std::string> covered;
  for (const auto& row : rule_rows) {
    INFO(row.rule << ": " << row.text);
    try {
      const auto r = tandem::nl::grammar::read_preference(row.text, household());
      INFO(tandem::ltl::to_string(r.best.formula));
      CHECK(same(r.best.formula, f(row.formula)));
      CHECK(uses(r.best, row.rule));
      if (uses(r.best, row.rule)) covered.insert(base(row.rule));
    } catch (const TranslationError& e) {
      FAIL_CHECK(e.what());
    }
  }
  for (const auto& rule : tandem::nl::grammar::preference_rules()) {
    INFO("rule without a row: " << rule.name);
    CHECK(covered.count(base(rule.name)) == 1);
  }
}

TEST_CASE("Preference grammar: polarity follows who does the task, never the word \"me\"",
          "[nl][pref][polarity]") {
  CHECK(preference("Don't let me vacuum room 1") == f("vacuum_room1"));
  CHECK(preference("Let me vacuum room 1") == f("!vacuum_room1"));
  CHECK(preference("Could you do the dishes for me?") == f("dishes"));
  CHECK(preference("I'll handle the watering") == f("!water_plants"));
  CHECK(preference("the mopping of room 2 is up to you") == f("mop_room2"));
  CHECK(preference("Mopping room 4 is not my job, so you robots need to do it.") == f("mop_room4"));
  CHECK(preference("I don't want to do the laundry") == f("laundry"));
  CHECK(preference("I want to do the laundry") == f("!laundry"));
  // Refusing to let the robots keeps the task the person's; letting them is handing over.
  CHECK(preference("I refuse to let the robots water my plants.") == f("!water_plants"));
  CHECK(preference("I refuse to let you do the laundry") == f("!laundry"));
  CHECK(preference("Letting you mop room 2 is fine by me") == f("mop_room2"));
  // Who does it said before the task is named: of the task named next.
  CHECK(preference("Not me. The dishes.") == f("dishes"));
  CHECK(preference("It isn't me doing the bins today, it's you lot.") == f("trash"));
  CHECK(preference("it is me doing the dishes tonight, not you") == f("!dishes"));
  // The subject said once for two clauses joined by "and".
  CHECK(preference("I'll leave vacuuming room 1 to you and do the mopping of room 1 myself.") ==
        f("vacuum_room1 & !mop_room1"));
  CHECK(preference("I'm not letting you near the washing-up.") == f("!dishes"));
  // "rather than": the clause after it is what is not wanted.
  CHECK(preference("I'd prefer to vacuum room 3 myself rather than have a robot do it.") ==
        f("!vacuum_room3"));
  // A bare "not T" after a list corrects it.
  CHECK(preference("You do the trash, the dishes and mop room 1 - not the dishes though.") ==
        f("trash & mop_room1 & !dishes"));
  // A verb said for the tasks just named is what is done, at their places.
  CHECK(preference("I'll do the vacuuming in room 2, you do the mopping there.") ==
        f("!vacuum_room2 & mop_room2"));
}

TEST_CASE("Preference grammar: the second review's constructions", "[nl][pref]") {
  // "the bins" of a world with a place named bins: in a preference, the task of the trash
  // (a preference says who does a task, never a place).
  const Vocabulary with_bins(std::vector<std::string>{"bins", "trash", "dishes"});
  CHECK(preference("I'll do the bins.", with_bins) == f("!trash"));
  CHECK(preference("Robots, please handle the bins.", with_bins) == f("trash"));
  // "for me", "with me": the person a favour is for is no subject.
  CHECK(preference("Mop rooms 1, 2 and 3 for me, except room 2, I'll do that one.") ==
        f("mop_room1 & !mop_room2 & mop_room3"));
  // An imperative has no subject before it: "i do all of them" is the person's.
  CHECK(preference("Take care of all the vacuuming except room 1, which I'll do.") ==
        f("!vacuum_room1 & vacuum_room2 & vacuum_room3 & vacuum_room4"));
  // After "but", some of the list before turned round are its exception; all of it, or a
  // task not in it, is still given both ways.
  CHECK(preference("You handle the trash, the laundry and the dishes, but leave the dishes to "
                   "me.") == f("trash & laundry & !dishes"));
  CHECK_THROWS_WITH(preference("You handle the trash and the dishes, but leave the trash and "
                               "the dishes to me."),
                    Catch::Contains("both"));
  CHECK_THROWS_WITH(preference("I'll do the dishes, but you do the dishes"),
                    Catch::Contains("both"));
  // The object of a verb no lexicon knows is no subject; a topic's "it" with nothing before
  // it is no reference.
  CHECK(preference("My back is killing me, so the laundry is yours.") == f("laundry"));
  CHECK(preference("It's been a long day, so could you do the dishes?") == f("dishes"));
  CHECK_THROWS_WITH(preference("I'll do it"), Catch::Contains("no task"));
  // "the first two", "the last two" of the tasks a split names.
  CHECK(preference("Let's share the mopping: I'll take the first one, you do the last three.") ==
        f("!mop_room1 & mop_room2 & mop_room3 & mop_room4"));
}

TEST_CASE("Preference grammar: exceptions over a list and quantifiers over the vocabulary",
          "[nl][pref][except]") {
  CHECK(preference("Vacuuming room 2, mopping room 2 and doing the laundry are for you robots, "
                   "except mopping room 2, which I will do myself.") ==
        f("vacuum_room2 & !mop_room2 & laundry"));
  CHECK(preference("vacuuming room 1, mopping room 3, the laundy and mopping room 1: robots do "
                   "all of it except mopping room 1, thats mine") ==
        f("vacuum_room1 & mop_room3 & laundry & !mop_room1"));
  CHECK(preference("I will do all the vacuuming myself, except room 3, which one of you can "
                   "do.") == f("!vacuum_room1 & !vacuum_room2 & vacuum_room3 & !vacuum_room4"));
  CHECK(preference("you do everything except the dishes") == f("!dishes"));
}

TEST_CASE("Preference grammar: the reading of the translator has its derivation", "[nl][pref]") {
  const auto r = OfflineTranslator{}.read("I'll do the dishes, could you do the laundry?",
                                          TextKind::preference, household());
  CHECK(r.reader == "preference grammar");
  CHECK(r.formula == f("!dishes & laundry"));
  REQUIRE_FALSE(r.derivation.empty());
  CHECK(r.derivation.front().rule.substr(0, 5) == "text:");
  // Letters and places only: the older reader.
  const auto old = OfflineTranslator{}.read("I'll do a, could you do b?", TextKind::preference,
                                            std::vector<std::string>{"a", "b"});
  CHECK(old.reader == "preferences");
  CHECK(old.formula == f("!a & b"));
}

TEST_CASE("Preference grammar: metamorphic relations keep the meaning", "[nl][pref][metamorphic]") {
  const std::vector<std::pair<const char*, const char*>> pairs = {
      {"I'll do the dishes", "I'll do the washing-up"},
      {"could you take out the trash", "could you take the rubbish out"},
      {"I'll vacuum room 2", "I'll hoover room two"},
      {"the laundry is yours", "the washing is yours"},
      {"I will do the dishes, you do the laundry", "you do the laundry, I will do the dishes"},
      {"I hate doing the dishes", "I really hate doing the dishes, honestly"},
  };
  for (const auto& [a, b] : pairs) {
    INFO(a << " | " << b);
    CHECK(same(preference(a), preference(b)));
  }
  // Renaming the tasks renames the answer.
  const Vocabulary renamed = std::vector<std::string>{"lab1",        "lab2",     "vacuum_lab1",
                                                      "vacuum_lab2", "mop_lab1", "mop_lab2"};
  CHECK(preference("I'll mop lab 1, could you vacuum lab 2?", renamed) ==
        f("!mop_lab1 & vacuum_lab2"));
  CHECK(preference("all the mopping is yours except lab 2", renamed) == f("mop_lab1 & !mop_lab2"));
}

TEST_CASE("Preference grammar: bad input is refused with the word and its column",
          "[nl][pref][refusal]") {
  // A task the vocabulary does not have.
  CHECK_THROWS_WITH(preference("I will vacuum the garage myself"),
                    Catch::Contains("\"garage\"") && Catch::Contains("column 19"));
  // A reference to nothing.
  CHECK_THROWS_WITH(preference("I'll do it"), Catch::Contains("no task"));
  // A phrase that could be several tasks.
  CHECK_THROWS_WITH(preference("the mopping is mine"), Catch::Contains("task"));
  // One task given to both.
  CHECK_THROWS_WITH(preference("I'll do the dishes, you do the dishes"),
                    Catch::Contains("both") && Catch::Contains("column"));
  // A task named and nothing said of who does it.
  CHECK_THROWS_WITH(preference("the dishes"),
                    Catch::Contains("who") && Catch::Contains("column 1"));
  // A place where a task should be: "the kitchen" of a world whose kitchen has no task of
  // its own is where the person is, not what they do (never `!kitchen`).
  CHECK_THROWS_WITH(preference("I'll do the kitchen.",
                               Vocabulary(std::vector<std::string>{"kitchen", "trash", "dishes"})),
                    Catch::Contains("task"));
  // A choice of tasks ("or") said of who does them: nobody chose (each refused is fine).
  CHECK_THROWS_WITH(preference("I'll do the dishes or the laundry."),
                    Catch::Contains("choice") && Catch::Contains("column 1"));
  CHECK_THROWS_AS(preference("You do the dishes or the laundry, I don't mind."), TranslationError);
  // A number no construction reads could be a room: refused, never dropped.
  CHECK_THROWS_WITH(preference("I will mop rooms 3 through 1."),
                    Catch::Contains("number") && Catch::Contains("\"1\""));
  CHECK_THROWS_WITH(preference("I'll mop room 1 and 2 9 times"), Catch::Contains("number"));
  // Who does it left open: refused, naming the words.
  CHECK_THROWS_WITH(preference("Someone should do the dishes."),
                    Catch::Contains("left open") && Catch::Contains("\"someone\" (column 1)"));
  CHECK_THROWS_WITH(preference("I may or may not mop room 2."), Catch::Contains("left open"));
  CHECK_THROWS_AS(preference("G !dishes"), TranslationError);
  CHECK_THROWS_AS(preference(""), TranslationError);
  CHECK_THROWS_AS(preference(std::string(3000, 'a')), TranslationError);
}

TEST_CASE("Preference grammar: a preference past the chart's budget is refused, saying why",
          "[nl][pref]") {
  // Four chatty lists of tasks with "or" and fillers and one plain clause, 112 words: a round
  // of the chart would keep more than `preference_chart_budget` derivations; the preference
  // is refused as a whole (never read in part), and the reason says what to do. (Plain
  // clauses such as "you do the dishes, I do the laundry, and ..." now fit in the budget up
  // to the 150-word limit: the root alone skips words around its text, and the chart bounds
  // an item by the exact cost of what lies before it.)
  const std::string chatty =
      "so um well, honestly, like, I mean the dishes and the laundry or the trash, you know, "
      "and the watering, I guess, mine or yours, whatever, ";
  std::string text;
  for (int i = 0; i < 4; ++i) text += chatty;
  text += "you do the dishes, I do the laundry";
  CHECK_THROWS_WITH(preference(text),
                    Catch::Contains("too long or too ambiguous for the grammar") &&
                        Catch::Contains("say it in shorter sentences"));
  CHECK_NOTHROW(preference("you do the dishes, I do the laundry"));
}

TEST_CASE("Preference grammar: the constructions set, scored by meaning",
          "[nl][pref][constructions]") {
  // tests/nl/data/preference_constructions.tsv: sentences written for this test, per
  // construction (claiming, handing over, asking for help, refusing, exceptions over a list,
  // split halves, polarity by who does the task, "let me", negation, lists, chatty framing,
  // typos); a wrong answer fails, a refusal counts against the floor.
  namespace household = tandem::testing::detail::household;
  const std::string dir = TANDEM_TEST_DATA;
  const auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
  REQUIRE(worlds);
  const auto lines = household::data_lines(dir + "/preference_constructions.tsv");
  REQUIRE(lines);
  std::map<std::string, Vocabulary> vocab;
  for (const char* w : {"H", "F", "G"})
    vocab.emplace(w, Vocabulary::from_names(tandem::testing::world_names(*worlds, w)));
  std::map<std::string, std::pair<int, int>> by;  // construction: right, rows
  int right = 0, wrong = 0, rows = 0;
  for (const auto& [number, line] : *lines) {
    const auto cols = household::split(line, '\t');
    INFO("preference_constructions.tsv:" << number << ": " << line);
    REQUIRE(cols.size() == 4);
    REQUIRE(vocab.count(cols[1]) == 1);
    ++rows;
    ++by[cols[0]].second;
    const Scored r = score(cols[2], vocab.at(cols[1]), cols[3]);
    if (r.verdict == Verdict::right) {
      ++right;
      ++by[cols[0]].first;
    } else {
      wrong += r.verdict == Verdict::wrong ? 1 : 0;
      WARN("not right: " << cols[2] << "\n  got  " << r.got << "\n  want " << cols[3]);
    }
  }
  std::string summary;
  for (const auto& [c, n] : by)
    summary += c + " " + std::to_string(n.first) + "/" + std::to_string(n.second) + ", ";
  WARN("constructions set: " << summary << "all " << right << "/" << rows);
  CHECK(rows >= 60);
  // No wrong answer, and what the grammar reads today (a regression fails here).
  CHECK(wrong == 0);
  CHECK(right >= constructions_right);
}

namespace {

/// Scores an outside writer's preferences over the demo world (world H) by meaning: a wrong
/// answer fails (worse than a refusal: none is allowed); the refusals count against `floor`.
void score_review(const std::string& file, std::size_t rows, int floor) {
  namespace household = tandem::testing::detail::household;
  const std::string dir = TANDEM_TEST_DATA;
  const auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
  REQUIRE(worlds);
  const auto lines = household::data_lines(dir + "/" + file);
  REQUIRE(lines);
  const Vocabulary vocab = Vocabulary::from_names(tandem::testing::world_names(*worlds, "H"));
  int right = 0, wrong = 0, refused = 0;
  for (const auto& [number, line] : *lines) {
    const auto cols = household::split(line, '\t');
    INFO(file << ":" << number << ": " << line);
    REQUIRE(cols.size() == 2);
    const Scored r = score(cols[0], vocab, cols[1]);
    right += r.verdict == Verdict::right ? 1 : 0;
    refused += r.verdict == Verdict::refused ? 1 : 0;
    if (r.verdict == Verdict::wrong) {
      ++wrong;
      FAIL_CHECK("wrong: got " << r.got << ", want " << cols[1]);
    } else if (r.verdict == Verdict::refused) {
      WARN(r.got);
    }
  }
  WARN(file << ": " << right << " right, " << wrong << " wrong, " << refused << " refused of "
            << lines->size());
  CHECK(lines->size() == rows);
  CHECK(wrong == 0);
  CHECK(right >= floor);
}

}  // namespace

TEST_CASE("Preference grammar: the second review's preferences, scored by meaning",
          "[nl][pref][review2]") {
  // tests/nl/data/review2_preferences_dev.tsv: an independent writer's 75 preferences over
  // the demo world (world H), development data since the review.
  score_review("review2_preferences_dev.tsv", 75, review2_right);
}

TEST_CASE("Preference grammar: the third review's preferences, scored by meaning",
          "[nl][pref][review3]") {
  // tests/nl/data/review3_preferences_dev.tsv: a fresh writer's 100 preferences over world H
  // (85 right, 11 refused, 4 wrong before they were development data).
  score_review("review3_preferences_dev.tsv", 100, review3_right);
}

TEST_CASE("Preference grammar: the fifth review's preferences, scored by meaning",
          "[nl][pref][review5]") {
  // tests/nl/data/review5_preferences_dev.tsv: a fresh writer set of 120 preferences over
  // world H in six personas (91 right, 24 refused, 5 wrong before they were development data).
  score_review("review5_preferences_dev.tsv", 120, review5_right);
}

TEST_CASE("Preference grammar: the seventh review's preferences, scored by meaning",
          "[nl][pref][review7]") {
  // tests/nl/data/review7_preferences_dev.tsv: a fresh writer set of 120 preferences over
  // world H in six personas, one of them correcting themselves (70 right, 44 refused, 6 wrong
  // before they were development data).
  score_review("review7_preferences_dev.tsv", 120, review7_right);
}

TEST_CASE("Preference grammar: the ninth review's refusal pairs, scored by meaning",
          "[nl][pref][review9]") {
  // tests/nl/data/review9_preferences_dev.tsv: 50 pairs over world H, one sentence of each
  // to be refused (gold REFUSE: who does it left open, a task the world lacks, no task), the
  // other with a meaning (before they were development data: 14 of the 50 to refuse answered,
  // the 50 with a meaning 48 right and 2 refused).
  score_review("review9_preferences_dev.tsv", 100, review9_right);
}

TEST_CASE("Preference grammar: the lexer keeps every word of the preference lexicon as it is",
          "[nl][pref][lexicon]") {
  // The command lexer corrects a misspelt word to a word of the vocabulary's phrases unless it
  // is English or a word the preference lexicon reads ("putting", "robts", "bots", which it
  // would read as "both"): the preference grammar lexes with it and reads each such word as
  // written, in each household world and the demo's.
  const std::string dir = TANDEM_TEST_DATA;
  const auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
  REQUIRE(worlds);
  std::vector<Vocabulary> vocabularies{household()};
  for (const char* w : {"H", "F", "G"})
    vocabularies.push_back(Vocabulary::from_names(tandem::testing::world_names(*worlds, w)));
  std::set<std::string> words;
  for (const auto& w : tandem::nl::grammar::preference_words)
    for (auto& x : tandem::nl::grammar::reader_detail::phrase_words(w.phrase)) words.insert(x);
  REQUIRE(words.size() > 300);
  for (const auto& v : vocabularies)
    for (const auto& w : words) {
      INFO(w);
      const auto lx = tandem::nl::grammar::lex_command(w, v);
      const auto as_written = tandem::nl::detail::split_words(w);
      // The front end expands some words ("its" is "it is"): no correction, and no phrase of
      // the lexicon reads the word either.
      if (lx.words.size() != as_written.size()) continue;
      for (std::size_t i = 0; i < as_written.size(); ++i)
        CHECK(lx.words[i].text == as_written[i].text);
    }
  // And the preference grammar reads "bots" as the robots.
  CHECK(same(preference("bots do the dishes"), f("dishes")));
}

}  // namespace preference_grammar_test
