// SPDX-License-Identifier: MIT
/// \file Tests of the command grammar (`nl/grammar/`): one row per rule (a rule with no row
/// fails the coverage test), the household commands of issue 12, the wrong answers that
/// must become right or a clear refusal, references, quantifiers, second readings, the
/// chart parser's own checks, and metamorphic relations. Meanings are compared by DFA
/// equivalence (`automata::equivalent`), never by bounded traces.

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/grammar/reader.hpp>
#include <tandem/nl/offline_translator.hpp>

#include "support/same_language.hpp"

namespace grammar_test {

namespace {

using tandem::ltl::Formula;
using tandem::nl::OfflineTranslator;
using tandem::nl::TranslationError;
using tandem::nl::Vocabulary;

/// The demo's world (issue 12).
const Vocabulary& household() {
  static const Vocabulary v = std::vector<std::string>{
      "room1",        "room2",     "room3",        "room4",        "kitchen",      "hall",
      "bins",         "desk_a",    "desk_b",       "vacuum_room1", "vacuum_room2", "vacuum_room3",
      "vacuum_room4", "mop_room1", "mop_room2",    "mop_room3",    "mop_room4",    "dishes",
      "laundry",      "trash",     "water_plants", "book",         "juice",        "cup"};
  return v;
}

/// The garden world G of tests/nl/data/household_worlds.tsv (tasks named by their things).
const Vocabulary& garden() {
  static const Vocabulary v = std::vector<std::string>{
      "patio",          "porch",      "driveway",      "garden",        "garage",
      "shed",           "coop",       "gate",          "sweep_patio",   "sweep_porch",
      "sweep_driveway", "hose_patio", "hose_porch",    "hose_driveway", "mow_lawn",
      "rake_leaves",    "wash_car",   "feed_chickens", "parcel",        "toolbox",
      "bucket",         "ladder"};
  return v;
}

constexpr auto same = tandem::testing::same_language;

Formula f(const std::string& text) { return tandem::ltl::parse(text); }

Formula command(const std::string& text, const Vocabulary& v = household()) {
  return OfflineTranslator{}.command(text, v);
}

struct Row {
  const char* rule;
  const char* text;
  const char* formula;
  const Vocabulary& (*world)() = household;
};

/// One row per rule of `command_rules()`: a sentence whose best reading uses the rule (or,
/// for a rule of a second reading, whose other reading does), and its meaning.
const std::vector<Row> rule_rows = {
    {"text", "vacuum room 1", "F vacuum_room1"},
    {"text-stop", "Vacuum room 1.", "F vacuum_room1"},
    {"one-clause", "mop room 2", "F mop_room2"},
    {"and", "do the dishes and take out the trash", "F dishes & F trash"},
    {"comma", "do the dishes, water the plants", "F dishes & F water_plants"},
    {"comma-and", "do the dishes, and water the plants", "F dishes & F water_plants"},
    {"but", "vacuum room 1 but mop room 2", "F vacuum_room1 & F mop_room2"},
    {"sentence", "Do the dishes. Do the laundry.", "F dishes & F laundry"},
    {"then", "do the dishes then do the laundry", "F(dishes & F laundry)"},
    {"or", "do the dishes or do the laundry", "F dishes | F laundry"},
    {"on-the-way", "take the book to desk a, avoiding the kitchen on the way",
     "F(book & F desk_a) & (!kitchen U desk_a)"},
    {"avoiding", "vacuum room 1 while avoiding the kitchen", "F vacuum_room1 & G !kitchen"},
    {"comma-then", "do the dishes, then do the laundry", "F(dishes & F laundry)"},
    {"sentence-then", "Do the dishes. Then do the laundry.", "F(dishes & F laundry)"},
    {"do", "water the plants", "F water_plants"},
    {"before", "vacuum room 1 before mopping room 1", "(!mop_room1 U vacuum_room1) & F mop_room1"},
    {"before-then", "vacuum room 1 before mopping room 1",
     "(!mop_room1 U vacuum_room1) & F mop_room1"},
    {"after", "mop room 1 after vacuuming room 1", "F(vacuum_room1 & F mop_room1)"},
    {"only-after", "mop room 1 only after vacuuming room 1",
     "(!mop_room1 U vacuum_room1) & F mop_room1"},
    {"after-first", "after vacuuming room 1, mop room 1", "F(vacuum_room1 & F mop_room1)"},
    {"once-first", "once room 1 is vacuumed, mop it", "F(vacuum_room1 & F mop_room1)"},
    {"if", "if the dishes are done, take out the trash", "G(dishes -> F trash)"},
    {"if-once", "if the dishes are done, take out the trash", "G(dishes -> F trash)"},
    {"whenever", "whenever you do the dishes, water the plants", "G(dishes -> F water_plants)"},
    {"avoid", "avoid the kitchen", "G !kitchen"},
    {"never-enter", "never enter the hall", "G !hall"},
    {"never-do", "do not mop room 2", "G !mop_room2"},
    {"avoid-until", "stay out of the kitchen until the dishes are done", "!kitchen U dishes"},
    {"avoid-on-the-way", "avoid the kitchen on the way to desk a", "!kitchen U desk_a"},
    {"keep-out-until", "do not enter the kitchen until you have watered the plants",
     "!kitchen U water_plants"},
    {"last", "water the plants last, and do the dishes", "F(dishes & F water_plants)"},
    {"likewise", "vacuum room 1, then mop it, and likewise for room 2",
     "F(vacuum_room1 & F mop_room1) & F(vacuum_room2 & F mop_room2)"},
    {"first", "first do the dishes, then take out the trash", "F(dishes & F trash)"},
    {"task", "the laundry", "F laundry"},
    {"do-task", "do the vacuuming of room 3", "F vacuum_room3"},
    {"verb-places", "vacuum room 1 and room 2", "F vacuum_room1 & F vacuum_room2"},
    {"verb-pronoun", "vacuum room 4, then mop it", "F(vacuum_room4 & F mop_room4)"},
    {"verb-quantifier", "vacuum all four rooms",
     "F vacuum_room1 & F vacuum_room2 & F vacuum_room3 & F vacuum_room4"},
    {"passive", "once room 2 is mopped, do the dishes", "F(mop_room2 & F dishes)"},
    {"passive-pronoun", "go to room 2; once it is vacuumed, mop it",
     "F room2 & F(vacuum_room2 & F mop_room2)"},
    {"go", "visit the hall", "F hall"},
    {"go-quantifier", "visit every room except room 2", "F room1 & F room3 & F room4"},
    {"verb-numbers", "mop 3 and 4", "F mop_room3 & F mop_room4"},
    {"places-and-number", "vacuum room 1 and 2", "F vacuum_room1 & F vacuum_room2"},
    {"go-to", "go over to the hall", "F hall"},
    {"go-there", "vacuum room 1, then go there", "F(vacuum_room1 & F room1)"},
    {"enter", "enter the hall", "F hall"},
    {"deliver", "bring the cup to desk b", "F(cup & F desk_b)"},
    {"deliver-it", "grab the juice, then take it to desk a", "F(juice & F desk_a)"},
    {"drop", "drop the book at desk a", "F(book & F desk_a)"},
    {"drop-it", "pick up the cup and drop it at the hall", "F(cup & F hall)"},
    {"pick", "grab the book", "F book"},
    {"pick-it", "take the book to desk a, then fetch it", "F(book & F(desk_a & F book))"},
    {"bare-place", "go to room 1, then room 2", "F(room1 & F room2)"},
    {"place", "go to the kitchen", "F kitchen"},
    {"places-and", "avoid the kitchen and the hall", "G !kitchen & G !hall"},
    {"places-comma", "avoid the kitchen, the hall and the bins", "G !kitchen & G !hall & G !bins"},
    {"places-comma-and", "avoid the kitchen, the hall, and the bins",
     "G !kitchen & G !hall & G !bins"},
    {"places-or", "go to room 1 or room 2", "F room1 | F room2"},
    {"numbered", "mop rooms 3 and 4", "F mop_room3 & F mop_room4"},
    {"number", "vacuum rooms 3 and 4", "F vacuum_room3 & F vacuum_room4"},
    {"many-places", "avoid rooms 1 and 2", "G !room1 & G !room2"},
    {"numbers-and", "vacuum rooms 1 and 2", "F vacuum_room1 & F vacuum_room2"},
    {"numbers-comma", "vacuum rooms 1, 2 and 3",
     "F vacuum_room1 & F vacuum_room2 & F vacuum_room3"},
    {"object", "grab the cup", "F cup"},
    {"objects-and", "bring the cup and the book to desk b",
     "F(cup & F desk_b) & F(book & F desk_b)"},
    {"every", "mop every room", "F mop_room1 & F mop_room2 & F mop_room3 & F mop_room4"},
    {"all-n", "mop all 4 rooms", "F mop_room1 & F mop_room2 & F mop_room3 & F mop_room4"},
    {"except", "vacuum all rooms except room 2",
     "F vacuum_room1 & F vacuum_room3 & F vacuum_room4"},
    {"then-group", "take out the trash then do the dishes and water the plants",
     "F(trash & F dishes & F water_plants)"},
    {"comma-then-group", "take out the trash, then do the dishes and water the plants",
     "F(trash & F dishes & F water_plants)"},
    {"group-two", "take out the trash, then do the dishes and water the plants",
     "F(trash & F dishes & F water_plants)"},
    {"group-more", "take out the trash, then do the dishes and water the plants and do the laundry",
     "F(trash & F dishes & F water_plants & F laundry)"},
    {"then-then", "do the dishes, and then, finally, water the plants",
     "F(dishes & F water_plants)"},
    {"in-order", "do the dishes, water the plants and take out the trash, in that order",
     "F(dishes & F(water_plants & F trash))"},
    {"in-order-first", "in this order: do the dishes, water the plants",
     "F(dishes & F water_plants)"},
    {"any-order", "do the dishes and water the plants, in any order", "F dishes & F water_plants"},
    {"first-after", "vacuum room 2 first, then take out the trash", "F(vacuum_room2 & F trash)"},
    {"not-before", "do not mop room 1 before vacuuming room 1", "!mop_room1 U vacuum_room1"},
    {"not-until", "do not mop room 1 until room 1 is vacuumed", "!mop_room1 U vacuum_room1"},
    {"fetch-to", "get the book to desk a", "F(book & F desk_a)"},
    {"until-done", "take out the trash, and do not enter room 1 until that has been done",
     "!room1 U trash"},
    {"until-done-first", "take out the trash, and until that is done, stay out of room 1",
     "!room1 U trash"},
    {"keep-out-on-the-way", "go to the kitchen, but do not go into room 1 on the way",
     "!room1 U kitchen"},
    {"on-the-way-first", "go to the kitchen, but on the way there do not enter room 1",
     "!room1 U kitchen"},
    {"keep-out", "take out the trash, and until that is done, stay out of room 1",
     "!room1 U trash"},
    {"keep-out-enter", "take out the trash, and do not enter room 1 until that has been done",
     "!room1 U trash"},
    {"keep-out-go", "mop room 2, and do not go to desk b before that is done",
     "!desk_b U mop_room2"},
    {"keep-out-go-to", "mop room 2, and do not go over to desk b until that is done",
     "!desk_b U mop_room2"},
    // The person's own part: set aside, the robots' clauses stay.
    {"own", "mop room 3, I will clean room 1 myself", "F mop_room3"},
    {"own-plain", "mop room 3, I will vacuum room 1", "F mop_room3"},
    {"own-do", "mop room 3. I'll do rooms 1 and 2 myself", "F mop_room3"},
    {"own-do-them", "never enter room 1, I will take care of it myself", "G !room1"},
    {"own-comma", "do not enter room 1 or room 2, I will clean them myself", "G !room1 & G !room2"},
    {"own-sentence", "vacuum room 4. I'll mop room 1 myself.", "F vacuum_room4"},
    {"own-and", "vacuum room 4 and I will mop room 1 myself", "F vacuum_room4"},
    {"own-but", "vacuum room 4, but I will mop it myself", "F vacuum_room4"},
    {"own-first", "I'll do room 1 myself, vacuum room 2", "F vacuum_room2"},
    {"own-first-sentence", "I will mop room 2 myself. Vacuum room 2 first.", "F vacuum_room2"},
    // A general verb: the place's tasks of the verbs it covers.
    {"general-verb-place", "clean room 3", "F vacuum_room3 & F mop_room3"},
    // After everything before ("once they are all done").
    {"once-all-done", "vacuum all four rooms, and once they have all finished, take out the trash",
     "F(vacuum_room1 & F trash) & F(vacuum_room2 & F trash) & F(vacuum_room3 & F trash) & "
     "F(vacuum_room4 & F trash)"},
    {"once-all-are-done", "vacuum rooms 1 and 2, and once both are done, take out the trash",
     "F(vacuum_room1 & F trash) & F(vacuum_room2 & F trash)"},
    {"after-all-are-done", "mop rooms 1 and 2, and after they are done, water the plants",
     "F(mop_room1 & F water_plants) & F(mop_room2 & F water_plants)"},
    {"and-afterwards", "vacuum room 4 first, and room 2 afterwards",
     "F(vacuum_room4 & F vacuum_room2)"},
    {"comma-afterwards", "bring the cup to the kitchen, do the dishes afterwards",
     "F(cup & F(kitchen & F dishes))"},
    {"then-last", "mop room 3, then water the plants, and then last of all vacuum room 4",
     "F(mop_room3 & F(water_plants & F vacuum_room4))"},
    // A task kept from until another is done.
    {"keep-out-do", "water the plants, and do not take out the trash until you have done so",
     "!trash U water_plants"},
    // The end of a keep-out, said after it: nothing more than `U` says.
    {"release",
     "vacuum room 2, and stay out of room 4 until then; after that, room 4 is fine again",
     "!room4 U vacuum_room2"},
    {"release-it",
     "mop room 2, and do not go to desk b until that is done, after that, that is fine",
     "!desk_b U mop_room2"},
    {"release-then",
     "go to the kitchen, but on the way do not enter room 1. once you are there it does not matter",
     "!room1 U kitchen"},
    // What follows a trigger.
    {"response", "if you go into room 2, vacuum it", "G(room2 -> F vacuum_room2)"},
    {"response-afterwards", "whenever you enter the kitchen, do the dishes afterwards",
     "G(kitchen -> F dishes)"},
    {"to-place", "go to room 1, then to room 2", "F(room1 & F room2)"},
    // Counts: each goal done at least that many separate times; repetition.
    {"count", "vacuum room 3 twice",
     "F(vacuum_room3 & (vacuum_room3 U (!vacuum_room3 & F vacuum_room3)))"},
    {"count-word", "do the dishes thrice",
     "F(dishes & (dishes U (!dishes & F(dishes & (dishes U (!dishes & F dishes))))))"},
    {"count-times", "water the plants 2 times",
     "F(water_plants & (water_plants U (!water_plants & F water_plants)))"},
    {"count-at-least", "mop room 4 at least twice",
     "F(mop_room4 & (mop_room4 U (!mop_room4 & F mop_room4)))"},
    {"count-or-more", "take out the trash two or more times",
     "F(trash & (trash U (!trash & F trash)))"},
    {"repeat", "vacuum room 1 repeatedly", "G F vacuum_room1"},
    {"for-each", "for each room, vacuum it and then mop it",
     "F(vacuum_room1 & F mop_room1) & F(vacuum_room2 & F mop_room2) & "
     "F(vacuum_room3 & F mop_room3) & F(vacuum_room4 & F mop_room4)"},
    {"in-each", "in every room except room 1, mop it", "F mop_room2 & F mop_room3 & F mop_room4"},
    // Deliveries said without their verb, of the objects, or to a place named before.
    {"deliver-elided", "book to desk a", "F(book & F desk_a)"},
    {"deliver-elided-there", "take the juice to desk a, and the cup to the same place",
     "F(juice & F desk_a) & F(cup & F desk_a)"},
    {"delivered", "I would like the juice and the cup brought to the kitchen",
     "F(juice & F kitchen) & F(cup & F kitchen)"},
    {"be-delivered", "the book needs to be taken to desk b", "F(book & F desk_b)"},
    {"end-up", "the cup should end up on desk a", "F(cup & F desk_a)"},
    {"need-end-up", "the book needs to end up in the hall", "F(book & F hall)"},
    {"deliver-there", "go to the kitchen and take the cup there", "F kitchen & F(cup & F kitchen)"},
    {"deliver-it-there", "grab the juice, go to desk b and take it there", "F(juice & F desk_b)"},
    {"picked-up", "if the book gets picked up, take it to desk a", "G(book -> F desk_a)"},
    // A task said of its thing or its place, then done ("the plants are watered").
    {"passive-task", "once the plants are watered, do the dishes", "F(water_plants & F dishes)"},
    {"participle-task", "I need the plants watered", "F water_plants"},
    {"participle", "I would like room 4 mopped", "F mop_room4"},
    // Task verbs said together.
    {"verbs-two", "vacuum and mop room 3", "F vacuum_room3 & F mop_room3"},
    {"verbs-place", "hoover and mop room 1", "F vacuum_room1 & F mop_room1"},
    {"verbs-comma-two", "vacuum, mop and hoover room 2", "F vacuum_room2 & F mop_room2"},
    {"verbs-comma", "vacuum, mop, hoover and mop room 2", "F vacuum_room2 & F mop_room2"},
    {"verbs-and", "vacuum, mop and hoover room 2", "F vacuum_room2 & F mop_room2"},
    {"verbs-quantifier", "vacuum and mop all four rooms",
     "F vacuum_room1 & F vacuum_room2 & F vacuum_room3 & F vacuum_room4 & F mop_room1 & "
     "F mop_room2 & F mop_room3 & F mop_room4"},
    {"verbs-pronoun", "go to room 2 and vacuum and mop it",
     "F room2 & F vacuum_room2 & F mop_room2"},
    {"passive-verbs", "room 1 needs vacuuming and mopping", "F vacuum_room1 & F mop_room1"},
    {"participle-verbs", "I would like room 4 vacuumed and mopped", "F vacuum_room4 & F mop_room4"},
    {"passive-pronoun-verbs", "go to room 3; it needs vacuuming and mopping",
     "F room3 & F vacuum_room3 & F mop_room3"},
    {"give-place", "give room four a hoover", "F vacuum_room4"},
    {"give-pronoun", "go to room 2 and give it a good mop", "F room2 & F mop_room2"},
    {"give-quantifier", "can you give all the rooms a mop?",
     "F mop_room1 & F mop_room2 & F mop_room3 & F mop_room4"},
    // "First" beside other clauses: before each of them; "and only then": not before.
    {"first-comma", "vacuum room 2 and mop room 1, but first, do the dishes",
     "(!vacuum_room2 U dishes) & (!mop_room1 U dishes) & F vacuum_room2 & F mop_room1 & F dishes"},
    {"only-then", "vacuum room 1, only then mop it", "(!mop_room1 U vacuum_room1) & F mop_room1"},
    {"and-only-then", "vacuum room 4 and only then mop it",
     "(!mop_room4 U vacuum_room4) & F mop_room4"},
    // What follows a trigger, said with "then"; orders said twice, or after the
    // clause.
    {"if-then", "if you go into the hall, then water the plants", "G(hall -> F water_plants)"},
    {"whenever-then", "whenever you go into the kitchen, then do the dishes afterwards",
     "G(kitchen -> F dishes)"},
    {"then-afterwards", "vacuum room 2 first, and then do the dishes afterwards",
     "F(vacuum_room2 & F dishes)"},
    {"only-after-that", "take out the trash, and do the dishes only after that",
     "(!dishes U trash) & F dishes & F trash"},
    {"last-after", "vacuum room 3 and room 2, and then do the dishes last, after both",
     "F(vacuum_room3 & F dishes) & F(vacuum_room2 & F dishes)"},
    {"but-only-after", "do the laundry, but only after you have mopped room 1",
     "(!laundry U mop_room1) & F laundry & F mop_room1"},
    {"but-not-until", "water the plants, but not until you have done the dishes",
     "(!water_plants U dishes) & F water_plants & F dishes"},
    {"but-not-before", "mop room 2, but not before you have vacuumed it",
     "(!mop_room2 U vacuum_room2) & F mop_room2 & F vacuum_room2"},
    {"not-until-after", "mop room 3 not until you have vacuumed it",
     "(!mop_room3 U vacuum_room3) & F mop_room3 & F vacuum_room3"},
    {"not-x-before", "vacuum and mop room 1, not the mopping before the vacuuming",
     "(!mop_room1 U vacuum_room1) & F mop_room1 & F vacuum_room1"},
    // A quantifier said of its places ("every room needs vacuuming"), its
    // number again.
    {"passive-quantifier", "every room except room 2 needs vacuuming",
     "F vacuum_room1 & F vacuum_room3 & F vacuum_room4"},
    {"passive-quantifier-verbs", "every room needs vacuuming and mopping",
     "F vacuum_room1 & F vacuum_room2 & F vacuum_room3 & F vacuum_room4 & F "
     "mop_room1 & "
     "F mop_room2 & F mop_room3 & F mop_room4"},
    {"quant-all-n", "vacuum every room, all four",
     "F vacuum_room1 & F vacuum_room2 & F vacuum_room3 & F vacuum_room4"},
    // A task verb alone: the verb at the place said last.
    {"verb-bare", "vacuum and mop room 1, but don't mop before vacuuming",
     "(!mop_room1 U vacuum_room1) & F mop_room1 & F vacuum_room1"},
    // A task of a thing, said with a place.
    {"verb-place-thing", "water the kitchen plants", "F water_plants"},
    {"task-at-place", "water the plants in the hall", "F water_plants"},
    {"passive-many", "rooms 1 and 2 need mopping", "F mop_room1 & F mop_room2"},
    {"all-wanted",
     "don't do the laundry until you have watered the plants, and yes, I need both done",
     "(!laundry U water_plants) & F laundry & F water_plants"},
    {"verb-place", "hoover the room 3", "F vacuum_room3"},
    {"objects-comma", "take the book, the juice and the cup to desk a",
     "F(book & F desk_a) & F(juice & F desk_a) & F(cup & F desk_a)"},
    {"objects-comma-and", "take the book, the juice, and the cup to desk b",
     "F(book & F desk_b) & F(juice & F desk_b) & F(cup & F desk_b)"},
    {"only-once", "mop room 1 only once it is vacuumed",
     "(!mop_room1 U vacuum_room1) & F mop_room1 & F vacuum_room1"},
    {"only-once-both", "take out the trash only once both the dishes and the laundry are done",
     "(!trash U dishes) & (!trash U laundry) & F trash & F dishes & F laundry"},
    {"not-before-after", "mop room 2, not before vacuuming it",
     "(!mop_room2 U vacuum_room2) & F mop_room2 & F vacuum_room2"},
    {"only-once-all-done",
     "vacuum room 1 and mop room 2, and then, only once both of those are done, do the dishes",
     "(!dishes U vacuum_room1) & (!dishes U mop_room2) & F dishes & F vacuum_room1 & F mop_room2"},
    {"then-once-all-done",
     "vacuum room 1 and room 2, and then once all of those are done, take the rubbish out",
     "F(vacuum_room1 & F trash) & F(vacuum_room2 & F trash)"},
    {"last-once-all-done",
     "mop room 1 and vacuum room 2, and do the dishes last, once all of those are finished",
     "F(mop_room1 & F dishes) & F(vacuum_room2 & F dishes)"},
    // Returns: a visit back to a place said before, after what comes between.
    {"go-back", "visit the kitchen, go to the hall, and then return to the kitchen",
     "F(kitchen & F(hall & F kitchen))"},
    {"go-back-there", "vacuum room 2, then go to the kitchen, then go back there",
     "F(vacuum_room2 & F kitchen)"},
    // "Also" opens a new group of clauses: a "then" in it orders that group only.
    {"also", "vacuum room 1, then mop it, and also take out the trash, then do the dishes",
     "F(vacuum_room1 & F mop_room1) & F(trash & F dishes)"},
    {"text-groups", "Vacuum room 1, then mop it. Also, do the dishes and then water the plants",
     "F(vacuum_room1 & F mop_room1) & F(dishes & F water_plants)"},
    // The end of a keep-out once a goal is reached: nothing more than `U` says.
    {"release-once",
     "go to desk a, and on the way do not go into room 2. once you are at desk a, room 2 does not "
     "matter anymore",
     "!room2 U desk_a"},
    {"release-once-it",
     "go to the kitchen, but on the way do not go into room 1; once you are at the kitchen it "
     "does not matter",
     "!room1 U kitchen"},
    // "On the way to Y" said first.
    {"on-the-way-to", "on your way to the hall, do not go through room 3", "!room3 U hall"},
    // A third group of clauses, each ordered in itself.
    {"also-more",
     "vacuum room 1, then mop it. also do the dishes, then water the plants. also take out the "
     "trash, then do the laundry",
     "F(vacuum_room1 & F mop_room1) & F(dishes & F water_plants) & F(trash & F laundry)"},
    // An afterthought after "and then" ("..., and then oh, pick up the book ..."): a new
    // group, not a step after the clauses before.
    {"text-groups-stop",
     "Take the cup to desk B, and then oh, pick up the book and carry it to room 3.",
     "F(cup & F desk_b) & F(book & F room3)"},
    {"last-word", "water the plants last, and do the dishes", "F(dishes & F water_plants)"},
    {"not-before-tail", "mop room 1 only after vacuuming room 1",
     "(!mop_room1 U vacuum_room1) & F mop_room1"},
    {"sentence-afterwards", "do the dishes; water the plants afterwards",
     "F(dishes & F water_plants)"},
    {"and-last", "do the dishes, then the laundry, and last of all take out the trash",
     "F(dishes & F(laundry & F trash))"},
    // "Last, after B and C": after those (and every other goal).
    {"last-prior", "do the dishes last after vacuuming room 1 and mopping room 2",
     "F(vacuum_room1 & F dishes) & F(mop_room2 & F dishes)"},
    {"last-comma-prior", "take the rubbish out last of all, after the laundry and the dishes",
     "F(laundry & F trash) & F(dishes & F trash)"},
    {"prior", "water the plants last, after doing the dishes", "F(dishes & F water_plants)"},
    {"prior-group", "take the rubbish out last of all, after the laundry and the dishes",
     "F(laundry & F trash) & F(dishes & F trash)"},
    // "Last, after both of those": after the step said just before, not the whole chain.
    {"last-after",
     "do the dishes first, then vacuum room 1 and mop room 2, and then water the plants last, "
     "after both of those",
     "F(dishes & F vacuum_room1 & F mop_room2) & F(vacuum_room1 & F water_plants) & "
     "F(mop_room2 & F water_plants)"},
    {"only-after-both", "take out the trash only after both the dishes and the laundry are done",
     "(!trash U dishes) & (!trash U laundry) & F trash"},
    {"but-only-after-both",
     "take out the trash, but only after both the dishes and the laundry are done",
     "(!trash U dishes) & (!trash U laundry) & F trash"},
    {"only-first-after", "only do the dishes after the rubbish has gone out",
     "(!dishes U trash) & F dishes"},
    {"only-first-once", "only mop room 2 once it has been vacuumed",
     "(!mop_room2 U vacuum_room2) & F mop_room2"},
    {"before-first", "before you do the dishes, take out the trash",
     "(!dishes U trash) & F dishes"},
    {"until-first", "until the dishes are done, stay out of the kitchen", "!kitchen U dishes"},
    {"no-until", "no laundry until the dishes are done", "!laundry U dishes"},
    {"off-limits", "room 3 is off limits", "G !room3"},
    // Verbs of one place, or of each place of a quantifier, in order.
    {"verbs-then", "room 1 needs vacuuming and then mopping", "F(vacuum_room1 & F mop_room1)"},
    {"passive-verb-seq", "room 1 needs vacuuming and then mopping",
     "F(vacuum_room1 & F mop_room1)"},
    {"verbs-first-then", "room 2 needs vacuuming first, then mopping",
     "F(vacuum_room2 & F mop_room2)"},
    {"verbs-first-afterwards", "room 3 needs vacuuming first and mopping afterwards",
     "F(vacuum_room3 & F mop_room3)"},
    {"passive-quantifier-verb-seq", "every room except room 2 needs vacuuming and then mopping",
     "F(vacuum_room1 & F mop_room1) & F(vacuum_room3 & F mop_room3) & "
     "F(vacuum_room4 & F mop_room4)"},
    {"do-place", "sweep the driveway and mow the lawn, but do the driveway before you mow",
     "(!mow_lawn U sweep_driveway) & F mow_lawn & F sweep_driveway", garden},
    // An object said to go somewhere: a delivery.
    {"object-goes", "the cup goes to the kitchen", "F(cup & F kitchen)"},
    {"object-goes-on", "the book goes on desk a", "F(book & F desk_a)"},
    {"object-must-go", "the mug needs to go to the kitchen", "F(cup & F kitchen)"},
    {"object-goes-back", "the cup should go back to the kitchen", "F(cup & F kitchen)"},
    // The third review's constructions (tests/nl/data/household_commands_review3.tsv).
    {"sentence-and", "Do the dishes, then take the rubbish out? And keep out of room 4.",
     "F(dishes & F trash) & G !room4"},
    {"kept-back-and",
     "Don't do the dishes until you've taken the trash out, and please do them eventually.",
     "(!dishes U trash) & F dishes"},
    {"kept-back-but", "Don't do the dishes until the rubbish is out, but do do them.",
     "(!dishes U trash) & F dishes"},
    {"kept-back-then", "Do not mop room 2 until the laundry is done, then do it.",
     "(!mop_room2 U laundry) & F mop_room2"},
    {"restated", "Vacuum room 1 and mop room 2; do them in any order.",
     "F vacuum_room1 & F mop_room2"},
    {"kept-back-get-done", "Hold off on the washing-up until the bins are out, then get it done.",
     "(!dishes U trash) & F dishes"},
    {"then-only-then", "Do the laundry, and then, only once that's done, water the plants.",
     "(!water_plants U laundry) & F water_plants & F laundry"},
    {"prior-and-after", "Water the plants last, after the dishes and after mopping room 4.",
     "F(dishes & F water_plants) & F(mop_room4 & F water_plants)"},
    {"last-first", "Vacuum room 1 and do the dishes. Last of all go to the hall.",
     "F(vacuum_room1 & F hall) & F(dishes & F hall)"},
    {"last-first-comma",
     "To start with, mop room 3; next, do the laundry; last of all, go to desk B.",
     "F(mop_room3 & F(laundry & F desk_b))"},
    {"last-first-prior", "Finish in the hall, after mopping room 3 and doing the laundry.",
     "F(mop_room3 & F hall) & F(laundry & F hall)"},
    {"off-limits-many", "Desk A and desk B are off limits.", "G !desk_a & G !desk_b"},
    {"off-limits-until", "The kitchen is off limits until the trash has gone out.",
     "!kitchen U trash"},
    {"until-off-limits", "Until the plants are watered, room 4 is off limits.",
     "!room4 U water_plants"},
    {"until-before", "Wait until the laundry is finished before you water the plants.",
     "(!water_plants U laundry) & F water_plants"},
    {"keep-out-not-go", "Until dishes are done, you not go to hall.", "!hall U dishes"},
    {"it-goes", "Any time the cup gets picked up, it should end up in the kitchen.",
     "G(cup -> F kitchen)"},
    {"numbers-range", "Mop rooms 1 through 3.", "F mop_room1 & F mop_room2 & F mop_room3"},
    {"numbers-to", "vacuum rooms two to four", "F vacuum_room2 & F vacuum_room3 & F vacuum_room4"},
    {"numbers-bare", "vacuum rooms 1 2 and 3", "F vacuum_room1 & F vacuum_room2 & F vacuum_room3"},
    {"except-numbers", "vacuum every room but 4",
     "F vacuum_room1 & F vacuum_room2 & F vacuum_room3"},
    {"first-twice",
     "Start by vacuuming room 2, that has to be the first thing, and then take the trash out.",
     "F(vacuum_room2 & F trash)"},
    {"response-passive-then",
     "If room 1 is vacuumed, room 2 must subsequently be vacuumed as well.",
     "G(vacuum_room1 -> F vacuum_room2)"},
    {"response-delivered-then", "Whenever the juice is picked up, it must then be taken to desk B.",
     "G(juice -> F desk_b)"},
    {"likewise-objects", "Bring the book to desk A. Do the same with the cup.",
     "F(book & F desk_a) & F(cup & F desk_a)"},
    {"many-except", "Mop rooms 1 through 4 with the exception of room 2.",
     "F mop_room1 & F mop_room3 & F mop_room4"},
};

std::vector<std::string> columns(const std::string& line) {
  std::vector<std::string> out(1);
  for (char ch : line) {
    if (ch == '\t')
      out.emplace_back();
    else
      out.back() += ch;
  }
  return out;
}

bool uses(const tandem::nl::grammar::Reading& r, std::string_view rule) {
  return std::any_of(r.derivation.begin(), r.derivation.end(),
                     [rule](const auto& u) { return u.rule == rule; });
}

}  // namespace

TEST_CASE("Grammar: every rule has a row, and every row reads right", "[nl][grammar][rules]") {
  std::set<std::string> covered;
  for (const auto& row : rule_rows) {
    INFO(row.rule << ": " << row.text);
    const auto r = tandem::nl::grammar::read_command(row.text, row.world());
    CHECK(same(r.best.formula, f(row.formula)));
    const bool in_best = uses(r.best, row.rule);
    const bool in_other = r.other && uses(*r.other, row.rule);
    CHECK((in_best || in_other));
    if (in_best || in_other) covered.insert(row.rule);
  }
  for (const auto& rule : tandem::nl::grammar::command_rules()) {
    INFO("rule without a row: " << rule.name);
    CHECK(covered.count(std::string(rule.name)) == 1);
  }
}

/// The nl-cmd engineer's own development commands (tests/nl/data/household_commands_nlcmd.tsv,
/// columns as household_commands_dev.tsv): general constructions written from their meanings.
/// The offline translator answers every row right or refuses it, never wrong, and answers at
/// least 90 of 100 rows right.
/// A set of household commands scored row by row (columns: id, world, construction,
/// sentence, gold, second reading, status): each row `keep` takes is read in the vocabulary
/// `vocabulary_of(row)` gives, and is right or refused, never wrong.
struct SetScore {
  std::size_t rows = 0, right = 0, refused = 0;
};
template <class Keep, class VocabularyOf>
SetScore score_command_set(const std::string& file, const Keep& keep,
                           const VocabularyOf& vocabulary_of) {
  std::ifstream in(std::string(TANDEM_TEST_DATA) + "/" + file);
  REQUIRE(in);
  SetScore score;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto c = columns(line);
    c.resize(8);
    if (!keep(c)) continue;
    INFO(c[0] << ": " << c[3]);
    const Vocabulary v = vocabulary_of(c);
    ++score.rows;
    try {
      const Formula got = command(c[3], v);
      const bool ok = same(got, f(c[4])) || (!c[5].empty() && same(got, f(c[5])));
      INFO("got " << tandem::ltl::to_string(got) << ", want " << c[4]);
      CHECK(ok);  // right, or refused: never a wrong answer
      score.right += ok ? 1U : 0U;
    } catch (const TranslationError&) {
      ++score.refused;
    }
  }
  INFO(score.right << " of " << score.rows << " right, " << score.refused << " refused");
  return score;
}

TEST_CASE("Grammar: the own household development commands", "[nl][grammar][household]") {
  std::map<std::string, std::vector<std::string>> names;
  {
    std::ifstream worlds(std::string(TANDEM_TEST_DATA) + "/household_worlds.tsv");
    REQUIRE(worlds);
    std::string line;
    while (std::getline(worlds, line)) {
      if (line.empty() || line[0] == '#') continue;
      const auto c = columns(line);
      if (c.size() >= 2) names[c[0]].push_back(c[1]);
    }
  }
  const SetScore s = score_command_set(
      "household_commands_nlcmd.tsv", [](const std::vector<std::string>&) { return true; },
      [&names](const std::vector<std::string>& c) {
        REQUIRE(names.count(c[1]) == 1);
        return Vocabulary::from_names(names[c[1]]);
      });
  INFO(s.right << " of " << s.rows << " right, " << s.refused << " refused");
  CHECK(s.rows >= 575);
  CHECK(s.right * 10 >= s.rows * 9);
}

/// The second outside review's commands (tests/nl/data/household_commands_review2.tsv, world
/// H): every row not disputed is right or refused, never wrong, and at least 145 of its 146
/// are right (130 before this session's fixes, with 10 wrong).
TEST_CASE("Grammar: the second review's household commands", "[nl][grammar][household]") {
  const SetScore s = score_command_set(
      "household_commands_review2.tsv",
      [](const std::vector<std::string>& c) { return c[6] == "ok"; },
      [](const std::vector<std::string>& c) {
        REQUIRE(c[1] == "H");
        return household();
      });
  INFO(s.right << " of " << s.rows << " right, " << s.refused << " refused");
  CHECK(s.rows == 146);
  CHECK(s.right >= 145);
}

/// The third outside review's commands (tests/nl/data/household_commands_review3.tsv, world
/// H): every row is right or refused, never wrong (168 right, 25 refused, 7 wrong at main
/// fa290d3), and at least 190 of the 200 are right.
TEST_CASE("Grammar: the third review's household commands", "[nl][grammar][household]") {
  const SetScore s = score_command_set(
      "household_commands_review3.tsv",
      [](const std::vector<std::string>& c) { return c[6] == "ok"; },
      [](const std::vector<std::string>& c) {
        REQUIRE(c[1] == "H");
        return household();
      });
  INFO(s.right << " of " << s.rows << " right, " << s.refused << " refused");
  CHECK(s.rows == 200);
  CHECK(s.right >= 190);
}

/// The fifth outside review's commands (tests/nl/data/household_commands_review5.tsv, world
/// H; 218 right, 19 refused, 3 wrong at main 61c3d38): every row not disputed (2 are) is right
/// or refused, never wrong, and at least 218 of the 238 are right.
TEST_CASE("Grammar: the fifth review's household commands", "[nl][grammar][household]") {
  const SetScore s = score_command_set(
      "household_commands_review5.tsv",
      [](const std::vector<std::string>& c) { return c[6] == "ok"; },
      [](const std::vector<std::string>& c) {
        REQUIRE(c[1] == "H");
        return household();
      });
  INFO(s.right << " of " << s.rows << " right, " << s.refused << " refused");
  CHECK(s.rows == 238);
  CHECK(s.right >= 218);
}

/// A set scored without a check per row: how many rows are right, refused and wrong (a gold
/// of REFUSE is right when refused and wrong when answered).
struct SetCount {
  std::size_t rows = 0, right = 0, refused = 0, wrong = 0;
  std::size_t refuse_rows = 0, refuse_answered = 0;  ///< gold REFUSE rows, and those answered
};
SetCount count_command_set(const std::string& file) {
  std::ifstream in(std::string(TANDEM_TEST_DATA) + "/" + file);
  REQUIRE(in);
  SetCount n;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto c = columns(line);
    c.resize(8);
    REQUIRE(c[1] == "H");
    ++n.rows;
    const bool refuse = c[4] == "REFUSE";
    n.refuse_rows += refuse ? 1U : 0U;
    try {
      const Formula got = command(c[3]);
      const bool ok = !refuse && (same(got, f(c[4])) || (!c[5].empty() && same(got, f(c[5]))));
      n.right += ok ? 1U : 0U;
      n.wrong += ok ? 0U : 1U;
      n.refuse_answered += refuse ? 1U : 0U;
    } catch (const TranslationError&) {
      n.right += refuse ? 1U : 0U;
      n.refused += refuse ? 0U : 1U;
    }
  }
  return n;
}

/// The seventh outside review's commands (tests/nl/data/household_commands_review7.tsv, world
/// H): six new voices, scored once at main 61c3d38 (112 right, 112 refused, 16 wrong).
TEST_CASE("Grammar: the seventh review's household commands", "[nl][grammar][household]") {
  const SetCount n = count_command_set("household_commands_review7.tsv");
  INFO(n.right << " right, " << n.refused << " refused, " << n.wrong << " wrong");
  CHECK(n.rows == 240);
  CHECK(n.right >= 122);
  CHECK(n.wrong <= 12);
}

/// The ninth outside review's minimal pairs (tests/nl/data/household_commands_review9.tsv,
/// world H): of the 100 rows that must be refused, 45 were answered at main 61c3d38; of the 100
/// with a meaning, 92 were right.
TEST_CASE("Grammar: the ninth review's minimal pairs", "[nl][grammar][household]") {
  const SetCount n = count_command_set("household_commands_review9.tsv");
  INFO(n.right << " right, " << n.refused << " refused, " << n.wrong << " wrong, "
               << n.refuse_answered << " of " << n.refuse_rows << " REFUSE rows answered");
  CHECK(n.rows == 200);
  CHECK(n.refuse_rows == 100);
  CHECK(n.refuse_answered <= 5);
  CHECK(n.right - (n.refuse_rows - n.refuse_answered) >= 94);
}

/// The nl-cmd engineer's own sentences for the ninth review's constructions
/// (tests/nl/data/household_commands_nlcmd_refusals.tsv, world H): 57 of the 61 right when
/// first scored.
TEST_CASE("Grammar: the own refusal pairs", "[nl][grammar][household]") {
  const SetCount n = count_command_set("household_commands_nlcmd_refusals.tsv");
  INFO(n.right << " right, " << n.refused << " refused, " << n.wrong << " wrong, "
               << n.refuse_answered << " of " << n.refuse_rows << " REFUSE rows answered");
  CHECK(n.rows == 61);
  CHECK(n.right >= 58);
  CHECK(n.refuse_answered == 0);
}

/// The constructions behind the third review's silently wrong answers, read by the grammar
/// (the offline translator's arbitration with the older reader aside).
TEST_CASE("Grammar: the third review's wrong answers, by construction",
          "[nl][grammar][household]") {
  const std::vector<std::pair<const char*, const char*>> rows = {
      // "last of all, C" opening a clause: C after the rest (was read as the step before it).
      {"To start with, mop room 3; next, do the laundry; last of all, go to desk B.",
       "F(mop_room3 & F(laundry & F desk_b))"},
      // "start with", "move on to", "finish by": first, then, last (was read unordered).
      {"Start with the washing, move on to the washing-up, and finish by mopping room 1.",
       "F(laundry & F(dishes & F mop_room1))"},
      // The task kept back, then wanted (the "do them" was dropped).
      {"Don't do the dishes until you've taken the trash out, and please do them eventually.",
       "(!dishes U trash) & F dishes"},
      // A keep-out after a question mark is a sentence of its own, not a step of the sequence.
      {"Morning! Could you do the dishes, then take the rubbish out? And please keep out of room "
       "4, the baby's asleep in there.",
       "F(dishes & F trash) & G !room4"},
      // A keep-out inside a step of a sequence holds the whole time.
      {"do the dishes, then take out the trash and stay out of room 4",
       "F(dishes & F trash) & G !room4"},
      // "in either order" after deliveries: each delivery free (was read as a sequence).
      {"Move the cup to room 3 and the juice to room 4, in either order.",
       "F(cup & F room3) & F(juice & F room4)"},
      // "the bins" in a list of tasks is taking the trash out (was read as the place).
      {"Do the washing, the washing-up and the bins, whichever order suits you.",
       "F laundry & F dishes & F trash"},
      // "Should you ..." is a condition (was read as a sequence).
      {"Should you end up in the hall, head to room 3 afterwards.", "G(hall -> F room3)"},
      // "likewise" said in the last step of a sequence repeats the whole sequence.
      {"um vacuum room one then mop it and same for room two",
       "F(vacuum_room1 & F mop_room1) & F(vacuum_room2 & F mop_room2)"},
      // "the same constraint for room 3": the room, not the kitchen, is replaced.
      {"Proceed to room 1 while avoiding the kitchen en route; apply the same constraint for "
       "room 3.",
       "F room1 & (!kitchen U room1) & F room3 & (!kitchen U room3)"},
  };
  for (const auto& [text, formula] : rows) {
    INFO(text);
    const auto r = tandem::nl::grammar::read_command(text, household());
    CHECK(same(r.best.formula, f(formula)));
  }
  // "each of them" after a list: each place's own step (was every mop after every vacuuming).
  CHECK(same(tandem::nl::grammar::read_command(
                 "um vacuum rooms two to four and then um mop each of them", household())
                 .best.formula,
             f("F(vacuum_room2 & F mop_room2) & F(vacuum_room3 & F mop_room3) & "
               "F(vacuum_room4 & F mop_room4)")));
  // "them" stays the set: every mop after every vacuuming.
  CHECK(same(tandem::nl::grammar::read_command("Vacuum rooms 1 and 2, then mop them.", household())
                 .best.formula,
             f("F(vacuum_room1 & F mop_room1 & F mop_room2) & "
               "F(vacuum_room2 & F mop_room1 & F mop_room2)")));
  // A step that ends one sequence and starts another is one step: one chain (was the dishes
  // read as coming after themselves).
  CHECK(same(tandem::nl::grammar::read_command(
                 "After laundry, do the dishes, after dishes, the trash.", household())
                 .best.formula,
             f("F(laundry & F(dishes & F trash))")));
  // "just the once" is a bound no rule reads: refused, not `F c`.
  CHECK_THROWS_AS(
      tandem::nl::grammar::read_command("Go to the kitchen, but just the once.", household()),
      TranslationError);
  // "once you have," is a clause of its own: after that.
  CHECK(
      same(tandem::nl::grammar::read_command(
               "You have to get to the hall and once you have, go on to the kitchen.", household())
               .best.formula,
           f("F(hall & F kitchen)")));
  // A range that runs backwards names no rooms: refused, not guessed.
  CHECK_THROWS_AS(tandem::nl::grammar::read_command("Mop rooms 3 to 1.", household()),
                  TranslationError);
  // "but" after a list is a contrast, not an exception ("... but room 3 only after ...").
  CHECK(same(tandem::nl::grammar::read_command(
                 "mop rooms 1, 2 and 3 but room 3 only after you take out the trash", household())
                 .best.formula,
             f("F mop_room1 & F mop_room2 & (!mop_room3 U trash) & F mop_room3")));
}

TEST_CASE("Grammar: the household commands of issue 12", "[nl][grammar][household]") {
  const std::vector<std::pair<const char*, const char*>> rows = {
      {"Bring the cup to desk B.", "F(cup & F desk_b)"},
      {"Take the book to desk a, then take the juice to desk a.",
       "F(book & F(desk_a & F(juice & F desk_a)))"},
      {"Once room 1 is vacuumed, mop it; do the same for room 2.",
       "F(vacuum_room1 & F mop_room1) & F(vacuum_room2 & F mop_room2)"},
      {"Mop room 1 only after you have vacuumed it.", "(!mop_room1 U vacuum_room1) & F mop_room1"},
      {"Vacuum room 1 and room 2, but mop room 2 before vacuuming room 1.",
       "F vacuum_room1 & F vacuum_room2 & F mop_room2 & (!vacuum_room1 U mop_room2)"},
      {"Vacuum all four rooms.",
       "F vacuum_room1 & F vacuum_room2 & F vacuum_room3 & F vacuum_room4"},
      {"Please grab the juice and drop it at desk a, avoiding the kitchen on the way.",
       "F(juice & F desk_a) & (!kitchen U desk_a)"},
      {"Vacuum room 1 before you mop it.", "(!mop_room1 U vacuum_room1) & F mop_room1"},
      {"Vacuum room 1 before you mop it, and take the trash out.",
       "(!mop_room1 U vacuum_room1) & F mop_room1 & F trash"},
      {"Vacuum each room, then mop it.",
       "F(vacuum_room1 & F mop_room1) & F(vacuum_room2 & F mop_room2) & "
       "F(vacuum_room3 & F mop_room3) & F(vacuum_room4 & F mop_room4)"},
      {"Vacuum rooms 1 and 2, then mop them.",
       "F((vacuum_room1 & F(mop_room1) & F(mop_room2))) & F((vacuum_room2 & F(mop_room1) & "
       "F(mop_room2)))"},
      {"Mop room 1, then room 2.", "F(mop_room1 & F mop_room2)"},
      {"Whenever the dishes are done, take out the rubbish.", "G(dishes -> F trash)"},
      {"Keep out of the kitchen until you have done the washing-up.", "!kitchen U dishes"},
      {"Do the mopping of room 2 and the hoovering of room 3.", "F mop_room2 & F vacuum_room3"},
      {"Mop room 4 first, then take out the rubbish and vacuum room 1, either order.",
       "F(mop_room4 & F trash & F vacuum_room1)"},
      {"Take out the trash, and once that is done, water the plants.", "F(trash & F water_plants)"},
      {"Mop room 2, and don't go to desk B before that's done.", "!desk_b U mop_room2"},
      {"take the book to desk a but on the way dont go into room 2",
       "F(book & F desk_a) & (!room2 U desk_a)"},
      {"vaccum room 3 then mop it", "F(vacuum_room3 & F mop_room3)"},
      // A count inside a sequence: what follows comes after the last time.
      {"mop room 1 twice, then vacuum room 2",
       "F(mop_room1 & (mop_room1 U (!mop_room1 & F(mop_room1 & F vacuum_room2))))"},
      {"vacuum rooms 1 and 2 twice",
       "F(vacuum_room1 & (vacuum_room1 U (!vacuum_room1 & F vacuum_room1))) & "
       "F(vacuum_room2 & (vacuum_room2 U (!vacuum_room2 & F vacuum_room2)))"},
      {"Vacuum room 1 again and again, forever.", "G F vacuum_room1"},
      {"vacuum room 1 once", "F vacuum_room1"},
      // "First" beside another clause orders it before that clause.
      {"mop room 3 and do the laundry, but do the laundry first",
       "(!mop_room3 U laundry) & F mop_room3 & F laundry"},
      // "Likewise" repeats every clause before it about the same place.
      {"Room 2 needs mopping and vacuuming; do not mop it until it is vacuumed. The same for "
       "room 4.",
       "F mop_room2 & (!mop_room2 U vacuum_room2) & F mop_room4 & (!mop_room4 U vacuum_room4)"},
      // Household synonyms of the vocabulary's names, "its" for "it's", "b4".
      {"bring the mug to desk b", "F(cup & F desk_b)"},
      {"dont mop room 1 until its vacuumed", "!mop_room1 U vacuum_room1"},
      {"vacuum room 1 b4 u mop it", "(!mop_room1 U vacuum_room1) & F mop_room1"},
      // "That one" names a place: no count.
      {"vacuum every room but room 1, leave that one out",
       "F vacuum_room2 & F vacuum_room3 & F vacuum_room4"},
      // "Both done" wants the tasks said before, not a reaction's nor a place kept out of.
      {"if you go into the hall, water the plants afterwards; they are right there",
       "G(hall -> F water_plants)"},
      {"do the laundry, but do not go into the hall until the dishes are done, and those need "
       "doing too",
       "F laundry & (!hall U dishes) & F dishes"},
      {"take out the trash and dont go in the kitchn till thats done",
       "F trash & (!kitchen U trash)"},
      // "Without" and a verb of entering, on the way or for ever.
      {"go to desk b without passing through the kitchen on the way", "!kitchen U desk_b"},
      {"vacuum room 1 without crossing the hall", "F vacuum_room1 & G !hall"},
      {"Go to the hall, then the kitchen. Also take the cup to desk a.",
       "F(hall & F kitchen) & F(cup & F desk_a)"},
      // A negation inside a phrase that carries nothing negates nothing.
      {"do the dishes and then, if you don't mind, water the plants", "F(dishes & F water_plants)"},
      // "A before B" where B is a delivery: the pick-up waits, the delivery keeps its order.
      {"do the dishes before you take the cup to the kitchen",
       "(!cup U dishes) & F(cup & F kitchen)"},
      // Short typos of common words ("teh").
      {"take teh book to desk a", "F(book & F desk_a)"},
      // "If you could ..." is a request, not a condition.
      {"the book needs to end up at desk b, so if you could pick it up and take it there",
       "F(book & F desk_b)"},
  };
  for (const auto& [text, formula] : rows) {
    INFO(text);
    const Formula got = command(text);
    INFO(tandem::ltl::to_string(got));
    CHECK(same(got, f(formula)));
  }
}

TEST_CASE("Grammar: wrong answers of issue 12 are right or clear refusals",
          "[nl][grammar][refusal]") {
  // A formula typed as a command.
  CHECK_THROWS_WITH(command("G !room2"), Catch::Contains("formula") && Catch::Contains("column"));
  // The return to room 1 is kept.
  CHECK(same(command("go to room 1 then room 2 then room 1"), f("F(room1 & F(room2 & F room1))")));
  // In a household vocabulary a keep-out on the way and a return are the grammar's: the
  // navigation reader read "on the way" as for ever and dropped a return said after a list.
  CHECK(same(command("walk to the hall and on the way there stay out of room 3"),
             f("!room3 U hall")));
  CHECK(same(command("go to desk a, desk b, and then back to desk a"),
             f("F(desk_a & F(desk_b & F desk_a))")));
  // A misspelt verb before a place of tasks is refused, not read as a visit of the place.
  CHECK_THROWS_WITH(command("swep room 2"),
                    Catch::Contains("\"swep\" (column 1)") && Catch::Contains("\"sweep\""));
  // "and" and "or" mixed in one list.
  CHECK_THROWS_WITH(command("go to room 1 and room 2 or room 3"),
                    Catch::Contains("\"or\"") && Catch::Contains("column 25"));
  // Counts that are no counts.
  CHECK_THROWS_WITH(command("visit room 1 99999999999999999999 times"),
                    Catch::Contains("too large") && Catch::Contains("column 14"));
  CHECK_THROWS_WITH(command("visit room 1 -5 times"),
                    Catch::Contains("negative") && Catch::Contains("column 14"));
  // A place that is not in the vocabulary, named with its column.
  CHECK_THROWS_WITH(command("take the book to the garage"),
                    Catch::Contains("\"garage\"") && Catch::Contains("column 22"));
  CHECK_THROWS_WITH(command("mop room 7"), Catch::Contains("\"7\" (column 10)"));
  CHECK_THROWS_WITH(command("mop rooms 2 and 7"), Catch::Contains("room 7"));
  CHECK_THROWS_WITH(command("Vacuum all five rooms."), Catch::Contains("not 5"));
  CHECK_THROWS_WITH(command("mop it"), Catch::Contains("\"it\""));
  // A count or a repetition is read or refused, never dropped (`F vacuum_room3` for "twice").
  CHECK_THROWS_WITH(command("vacuum room 3 at most twice"), Catch::Contains("\"at most\""));
  CHECK_THROWS_WITH(command("mop room 2 exactly 3 times"), Catch::Contains("\"exactly\""));
  CHECK_THROWS_WITH(command("vacuum room 1 0 times"), Catch::Contains("asks for nothing"));
  CHECK_THROWS_WITH(command("vacuum room 1 500 times"), Catch::Contains("too large"));
  // "Not" before an order is read ("but not before": not before), never dropped.
  CHECK(same(command("take out the trash, but not before the dishes"),
             f("(!trash U dishes) & F trash & F dishes")));
  // A quantifier's number said again must agree.
  CHECK_THROWS_WITH(command("vacuum every room, all three"), Catch::Contains("not 3"));
  // A release said whole ends the keep-out; it is no visit.
  const char* released =
      "stay out of the kitchen until the dishes are done, "
      "then you can go in there again";
  CHECK(same(command(released), f("!kitchen U dishes")));
  // "do the" before a word that names nothing: refused, not read as a visit.
  CHECK_THROWS(command("mop room 4, then do the foo"));
  // An emphasis read in part is refused: "after" of "before, during or after" orders nothing.
  CHECK_THROWS(
      command("Mop room 4, and don't go into room 3 at any time, before, during or after"));
  // Review 2 (an outside writer's sentences): a route, a keep-out while a task is done, a
  // step after everything said before, a repeated goal after a list.
  CHECK(same(command("Get to the bins without passing through the hall."), f("!hall U bins")));
  CHECK(same(command("Do the dishes without going into room 3."), f("F dishes & G !room3")));
  CHECK(same(command("Keep out of the hall while you do the laundry."), f("!hall U laundry")));
  CHECK(same(command("Could you vacuum room 3 and, while you're at it, do the laundry too?"),
             f("F vacuum_room3 & F laundry")));
  CHECK(same(command("Vacuum room 1, take the cup to the kitchen, and come back to the hall "
                     "once that's all done."),
             f("F(vacuum_room1 & F hall) & F(cup & F(kitchen & F hall))")));
  CHECK(same(command("Vacuum room 2, mop it, and then vacuum it once more."),
             f("F(vacuum_room2 & F(mop_room2 & F vacuum_room2))")));
  CHECK(same(command("Pls do dishes + trash"), f("F dishes & F trash")));
  CHECK(same(command("I'd be grateful if you could go to room 4 and to the kitchen."),
             f("F room4 & F kitchen")));
  CHECK(same(command("Water the plants, mop room 2 and vacuum room 2 - no particular order."),
             f("F water_plants & F mop_room2 & F vacuum_room2")));
  // A goal said "again" after a list is done again after it; a place reached by "end up in"
  // is a visit; tasks said as done ("the dishes done") are the tasks.
  CHECK(same(command("do the dishes, take out the trash, then do the dishes again"),
             f("F(dishes & F(trash & F dishes))")));
  CHECK(same(command("go to all four rooms, then the kitchen"),
             f("F(room1 & F kitchen) & F(room2 & F kitchen) & F(room3 & F kitchen) & "
               "F(room4 & F kitchen)")));
  CHECK(same(command("if you end up in the hall, water the plants afterwards"),
             f("G(hall -> F water_plants)")));
  CHECK(same(command("I'd like the dishes done and room 1 mopped"), f("F dishes & F mop_room1")));
  CHECK(same(command("I need two things: the rubbish taken out and the laundry done"),
             f("F trash & F laundry")));
  // A goal said again right after itself is done twice (two separate times, as a count).
  CHECK(same(command("vacuum room 1 and then vacuum it again"),
             f("F(vacuum_room1 & (vacuum_room1 U (!vacuum_room1 & F vacuum_room1)))")));
  // "for each room" binds the pronoun of its clause; a clause with none is not read so.
  CHECK_THROWS_WITH(command("For each room, do the dishes."), Catch::Contains("binds no pronoun"));
  // A misspelling one edit from several words is refused, naming the word and them.
  CHECK_THROWS_WITH(command("take out the wast"), Catch::Contains("\"wast\" (column 14)") &&
                                                      Catch::Contains("\"waste\"") &&
                                                      Catch::Contains("\"wash\""));
  CHECK(same(command("do the dishs and then the laundy"), f("F(dishes & F laundry)")));
  // Chatty framing around a request carries no condition and no task.
  CHECK(same(command("It would make my day if the washing-up got done, thank you so much."),
             f("F dishes")));
  // Bare numbers name the places with the verb's task, or are refused naming the number.
  CHECK_THROWS_WITH(command("mop 7"), Catch::Contains("\"7\" (column 5)"));
  CHECK_THROWS_WITH(command("mop room 3 and 7"), Catch::Contains("room 7"));
  // A list continued by a word that names nothing: refused, not shortened.
  CHECK_THROWS_WITH(command("take the book and the post to desk a"), Catch::Contains("\"post\""));
}

TEST_CASE("Grammar: the lexer never corrects a word of English", "[nl][grammar][spelling]") {
  auto lexed = [](const std::string& text) {
    std::vector<std::string> out;
    for (const auto& w : tandem::nl::grammar::lex_command(text, household()).words)
      out.push_back(w.text);
    return out;
  };
  // Real words one edit from a word of the vocabulary or the lexicon stay as they are.
  CHECK(lexed("bits putting garage five moped") ==
        std::vector<std::string>{"bits", "putting", "garage", "five", "moped"});
  // A word of the preference lexicon is never corrected, English or not ("bots" is no "both").
  CHECK(lexed("bots do the dishes") == std::vector<std::string>{"bots", "do", "the", "dishes"});
  // Misspellings are still read as the word meant.
  CHECK(lexed("vaccum kitchn hal") == std::vector<std::string>{"vacuum", "kitchen", "hal"});
  // WordNet as the oracle (Debian's wordnet-base, installed by .ci/install-deps): every
  // lemma with a sense tagged in SemCor, and its inflections as nl/detail/inflect.hpp makes
  // them (plurals of nouns, the forms of verbs), leaves the lexer unchanged.
  std::ifstream in("/usr/share/wordnet/cntlist.rev");
  if (!in) {
    WARN("no /usr/share/wordnet/cntlist.rev (wordnet-base): the oracle check is skipped");
    return;
  }
  std::set<std::string> words;
  std::string line;
  while (std::getline(in, line)) {
    const std::string lemma = line.substr(0, line.find('%'));
    if (lemma.size() < 3 ||
        lemma.find_first_not_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos)
      continue;
    // The sense key's type after '%': 1 a noun, 2 a verb (inflected as one).
    const char type = line.size() > lemma.size() + 1 ? line[lemma.size() + 1] : '0';
    words.insert(lemma);
    if (type == '1') words.insert(tandem::nl::detail::plural(lemma));
    if (type == '2')
      for (auto& form : tandem::nl::detail::verb_forms(lemma).all()) words.insert(std::move(form));
  }
  // Words the text front end splits ("cannot": "can not") are not one word to correct.
  for (auto it = words.begin(); it != words.end();) {
    const auto split = tandem::nl::detail::split_words(*it);
    it = split.size() == 1 && split.front().text == *it ? std::next(it) : words.erase(it);
  }
  REQUIRE(words.size() > 10000);
  std::vector<std::string> changed;
  std::vector<std::string> batch;
  auto flush = [&] {
    std::string text;
    for (const auto& w : batch) text += (text.empty() ? "" : " ") + w;
    const auto out = lexed(text);
    REQUIRE(out.size() == batch.size());
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i] != batch[i]) changed.push_back(batch[i] + " -> " + out[i]);
    batch.clear();
  };
  for (const auto& w : words) {
    batch.push_back(w);
    if (batch.size() == 100) flush();
  }
  if (!batch.empty()) flush();
  std::string shown;
  for (std::size_t i = 0; i < changed.size() && i < 20; ++i) shown += changed[i] + "; ";
  INFO(changed.size() << " of " << words.size() << " words corrected: " << shown);
  CHECK(changed.empty());
}

TEST_CASE("Grammar: the other reading of a sentence that has two", "[nl][grammar]") {
  const auto r = tandem::nl::grammar::read_command("vacuum room 1 before you mop it", household());
  CHECK(same(r.best.formula, f("(!mop_room1 U vacuum_room1) & F mop_room1")));
  REQUIRE(r.other);
  CHECK(same(r.other->formula, f("F(vacuum_room1 & F mop_room1)")));
  const auto c = tandem::nl::OfflineTranslator{}.read("if the dishes are done, take out the trash",
                                                      tandem::nl::TextKind::command, household());
  CHECK(c.reader == "grammar");
  REQUIRE(c.alternative);
  CHECK(same(*c.alternative, f("F dishes -> F(dishes & F trash)")));
  REQUIRE_FALSE(c.derivation.empty());
  CHECK(c.derivation.front().rule == "text");
}

TEST_CASE("Grammar: metamorphic relations keep the meaning", "[nl][grammar][metamorphic]") {
  // "please" and "b after a" for "a, then b"; synonyms; renamed places.
  const std::vector<std::pair<const char*, const char*>> pairs = {
      {"vacuum room 1, then mop room 1", "please vacuum room 1, then mop room 1"},
      {"vacuum room 1, then mop room 1", "mop room 1 after vacuuming room 1"},
      {"do the dishes, then water the plants", "water the plants after doing the dishes"},
      {"take out the trash", "take the rubbish out"},
      {"do the dishes", "do the washing-up"},
      {"do the laundry", "do the washing"},
      {"water the plants", "do the watering"},
      {"vacuum room 2", "hoover room two"},
      {"bring the book to desk a", "please bring the book to desk A"},
  };
  for (const auto& [a, b] : pairs) {
    INFO(a << " | " << b);
    CHECK(same(command(a), command(b)));
  }
  // A household synonym of a task's thing, with the task's verb ("feed the hens").
  CHECK(same(command("feed the hens", garden()), command("feed the chickens", garden())));
  CHECK(same(command("take the package to the front gate", garden()),
             command("take the parcel to the gate", garden())));
  // Renaming the places renames the answer.
  const Vocabulary renamed = std::vector<std::string>{
      "lab1", "lab2", "vacuum_lab1", "vacuum_lab2", "mop_lab1", "mop_lab2", "kitchen"};
  CHECK(same(command("vacuum lab 1 before you mop it, and never enter the kitchen", renamed),
             f("(!mop_lab1 U vacuum_lab1) & F mop_lab1 & G !kitchen")));
  CHECK(same(command("vacuum each lab, then mop it", renamed),
             f("F(vacuum_lab1 & F mop_lab1) & F(vacuum_lab2 & F mop_lab2)")));
}

TEST_CASE("Grammar: the chart parser refuses bad rule tables", "[nl][grammar][chart]") {
  using tandem::nl::grammar::ChartRule;
  const int terminals = 2;  // symbols 0, 1 are terminals; 2, 3 nonterminals
  CHECK_THROWS(tandem::nl::grammar::check_rules({ChartRule{2, {}, 0}}, terminals));
  CHECK_THROWS(
      tandem::nl::grammar::check_rules({ChartRule{2, {3}, 0}, ChartRule{3, {2}, 0}}, terminals));
  CHECK_NOTHROW(
      tandem::nl::grammar::check_rules({ChartRule{2, {3}, 0}, ChartRule{3, {0}, 0}}, terminals));
  // Two parses of "0 0" under S -> A A | S2, S2 -> 0 0 (cheaper): both, cheapest first.
  const std::vector<ChartRule> rules = {
      {2, {3, 3}, 1.0}, {3, {0}, 0}, {2, {4}, 0}, {4, {0, 0}, 0.5}};
  const std::vector<tandem::nl::grammar::LexEdge> edges = {{0, 1, 0, 0}, {1, 2, 0, 0}};
  const auto trees = tandem::nl::grammar::parse_chart(rules, terminals, 2, edges, {5, 5}, 3);
  REQUIRE(trees.size() == 2);
  CHECK(trees[0].cost == Approx(0.5));
  CHECK(trees[1].cost == Approx(1.0));
  // Skipping a word costs its skip cost: "1 0" is S -> A with the 1 skipped by the root.
  const auto skipped = tandem::nl::grammar::parse_chart({{2, {3}, 0}, {3, {0}, 0}}, terminals, 2,
                                                        {{1, 2, 0, 0}}, {0.25, 9}, 2);
  REQUIRE(skipped.size() == 1);
  CHECK(skipped[0].cost == Approx(0.25));
  CHECK(skipped[0].skipped == std::vector<std::size_t>{0});
}

}  // namespace grammar_test
