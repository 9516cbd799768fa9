// SPDX-License-Identifier: MIT
/// \file Tests of the embedded offline translator: constructions, grounding, refusals,
/// preferences, robustness, the person's own part in a command (the demo's sentence), and
/// held-out paraphrases. Meanings are compared by DFA equivalence (`tandem::testing::same_language`).

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/offline_translator.hpp>

#include "support/same_language.hpp"

namespace offline_translator_test {

namespace {

using tandem::ltl::Formula;
using tandem::nl::OfflineTranslator;
using tandem::nl::TextKind;
using tandem::nl::TranslationError;

const std::vector<std::string> placeholders = {"a", "b", "c", "d", "e", "h"};

using tandem::testing::same_language;

std::vector<std::pair<std::string, std::string>> read_tsv(const std::string& name) {
  std::ifstream in(std::string(TANDEM_TEST_DATA) + "/" + name);
  std::vector<std::pair<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    rows.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  return rows;
}

Formula command(const std::string& text, const std::vector<std::string>& vocab = placeholders) {
  return OfflineTranslator{}.command(text, vocab);
}

Formula preference(const std::string& text, const std::vector<std::string>& vocab = placeholders) {
  return OfflineTranslator{}.preference(text, vocab);
}

Formula f(const std::string& text) { return tandem::ltl::parse(text); }

}  // namespace

TEST_CASE("Offline: models the Translator concept", "[nl][offline]") {
  STATIC_REQUIRE(tandem::nl::Translator<OfflineTranslator>);
  OfflineTranslator t;
  const Formula g = t.translate({"go to a, then b", TextKind::command, {"a", "b"}});
  CHECK(same_language(g, f("F(a & F b)")));
}

TEST_CASE("Offline: every construction of the development set", "[nl][offline][grammar]") {
  const auto rows = read_tsv("commands_dev.tsv");
  REQUIRE(rows.size() > 100);
  for (const auto& [text, expected] : rows) {
    INFO(text << "  (want " << expected << ")");
    Formula got = command(text);
    INFO("got " << tandem::ltl::to_string(got));
    CHECK(same_language(got, f(expected)));
  }
}

TEST_CASE("Offline: one construction each, spelled out", "[nl][offline][grammar]") {
  CHECK(same_language(command("visit a"), f("F a")));
  CHECK(same_language(command("go to a and b"), f("F a & F b")));
  CHECK(same_language(command("go to a, then b, and finally c"), f("F(a & F(b & F c))")));
  CHECK(same_language(command("go to b after a"), f("F(a & F b)")));
  CHECK(same_language(command("visit a before b"), f("(!b U a) & F b")));
  CHECK(same_language(command("never go to a"), f("G !a")));
  CHECK(same_language(command("keep visiting a"), f("G F a")));
  CHECK(same_language(command("visit a at least twice"), f("F(a & (a U (!a & F a)))")));
  CHECK(same_language(command("visit a at most once"), f("!F(a & (a U (!a & F a)))")));
  CHECK(same_language(command("visit a exactly once"), f("F a & !F(a & (a U (!a & F a)))")));
  CHECK(same_language(command("whenever you see a, go to b"), f("G(a -> F b)")));
  CHECK(same_language(command("go to b immediately after a"), f("G(a -> X b)")));
  CHECK(same_language(command("once you visit a, never go to b"), f("G(a -> X G !b)")));
  CHECK(same_language(command("stay at a until b"), f("a U b")));
  CHECK(same_language(command("do not go to a until b"), f("!a U b")));
  CHECK(same_language(command("do not visit c until b, do not visit b until a"),
                      f("(!b U a) & (!c U b) & F c")));
  CHECK(same_language(command("visit a only once and do not visit b until you visit a"),
                      f("(!b U a) & F b & (!a U (a U (!a U b)))")));
  CHECK(same_language(command("visit a right before b and b right after a"), f("G(a <-> X b)")));
  CHECK(same_language(command("go to a while avoiding b"), f("F a & G !b")));
}

TEST_CASE("Offline: names of the vocabulary are grounded as words", "[nl][offline][grounding]") {
  const std::vector<std::string> vocab = {"room1", "room2", "desk_a", "kitchen", "vacuum"};
  CHECK(command("go to room 1", vocab) == f("F room1"));
  CHECK(command("Go to Room1!", vocab) == f("F room1"));
  CHECK(command("visit desk a, then the kitchen", vocab) == f("F(desk_a & F kitchen)"));
  CHECK(command("Visit Desk-A", vocab) == f("F desk_a"));
  CHECK(command("never enter rooms 1 and 2", vocab) == f("G !room1 & G !room2"));
  CHECK(preference("I'll do rooms 1 and 2 myself.", vocab) == f("!room1 & !room2"));
  CHECK(preference("Could you vacuum?", {"vacuum"}) == f("vacuum"));
  // Camel case and contractions.
  CHECK(command("don't go to DeskA", {"DeskA"}) == f("G !DeskA"));
}

TEST_CASE("Offline: a pronoun after a task's verb names the task of the last place",
          "[nl][offline][grounding]") {
  // Task names verb + place (`mop_room3`): "mop it" is the mop of the room just named.
  const std::vector<std::string> tasks = {"vacuum_room1", "mop_room1", "vacuum_room3",
                                          "mop_room3",    "room3",     "trash"};
  CHECK(same_language(command("Vacuum room 3 before you mop it", tasks),
                      f("(!mop_room3 U vacuum_room3) & F mop_room3")));
  CHECK(same_language(command("vacuum room 1, then mop it", tasks),
                      f("F(vacuum_room1 & F mop_room1)")));
  CHECK(same_language(command("go to room 3 and vacuum it", tasks), f("F room3 & F vacuum_room3")));
  // With no place named before it, "it" grounds nothing: the text is refused, not guessed.
  CHECK_THROWS_AS(command("mop it", tasks), TranslationError);
}

TEST_CASE("Offline: in a household, places read while words were skipped are not guessed",
          "[nl][offline][household]") {
  // The grammar reads "go to the kitchen" and skips the second sentence; the older reader
  // read "nothing ... there" as never entering the kitchen (G !kitchen), the opposite. The
  // answer is the meaning or a refusal, never the opposite.
  const std::vector<std::string> house = {"kitchen", "hall", "room1", "dishes", "vacuum_room1"};
  const std::string text =
      "Would one of you go to the kitchen, please? There is nothing you need to do there.";
  bool refused = false;
  try {
    const Formula read = command(text, house);
    CHECK(same_language(read, f("F kitchen")));
  } catch (const TranslationError& e) {
    refused = true;
    CHECK_THAT(std::string(e.what()), Catch::Contains("say it in other words"));
  }
  INFO("refused: " << refused);
  // A plain visit is still read.
  CHECK(same_language(command("go to the kitchen, please", house), f("F kitchen")));
}

TEST_CASE("Offline: a household place-only command the grammar reads whole is the grammar's",
          "[nl][offline][household]") {
  // The older reader reads these otherwise (the order's "F desk_a" dropped; the condition as
  // a sequence); the grammar reads every word but filler, so its reading is the answer, not
  // a refusal as "read two ways".
  const std::vector<std::string> house = {"room1",        "room2",     "room3",  "kitchen",
                                          "hall",         "desk_a",    "desk_b", "dishes",
                                          "vacuum_room1", "mop_room1", "book"};
  CHECK(same_language(command("go to desk a before desk b", house),
                      f("(!desk_b U desk_a) & F desk_b")));
  CHECK(same_language(command("Should you end up in the hall, head to room 3 afterwards", house),
                      f("G(hall -> F room3)")));
  CHECK(same_language(command("go to the kitchen before you go to the hall", house),
                      f("(!hall U kitchen) & F hall")));
  CHECK(same_language(command("head to the hall and then, if you can, to desk b", house),
                      f("F(hall & F desk_b)")));
  // A self-correction the grammar reads as the correction (the older reader would visit both).
  CHECK(same_language(command("go to the hall, no wait, the kitchen", house), f("F kitchen")));
  // Both unsure: refused.
  CHECK_THROWS_AS(command("go to room 1 and room 2 or room 3", house), TranslationError);
  // "every room" is some of the places: the grammar's, or refused; never every place.
  try {
    CHECK(same_language(command("visit every room except room 2", house), f("F room1 & F room3")));
  } catch (const TranslationError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("room"));
  }
}

TEST_CASE("Offline: an exception over every place leaves it out; other exceptions are refused",
          "[nl][offline][exceptions]") {
  const std::vector<std::string> v = {"a", "b", "c", "d", "h"};
  CHECK(same_language(command("visit every place except a", v), f("F b & F c & F d & F h")));
  CHECK(same_language(command("go everywhere but h", v), f("F a & F b & F c & F d")));
  CHECK(same_language(command("stay out of every area but a and d", v), f("G !b & G !c & G !h")));
  CHECK(same_language(command("go to all the locations apart from c and d", v),
                      f("F a & F b & F h")));
  // An exception of no quantifier would be visited if read as filler: refused, named.
  CHECK_THROWS_WITH(command("go to a other than b", v),
                    Catch::Contains("\"other than\" (column 9)"));
  // The exception named before it in the same sentence, or an order over the quantifier.
  CHECK_THROWS_AS(command("visit a, c and d, all of them except d", v), TranslationError);
  CHECK_THROWS_WITH(command("visit every place except a, then go to a", v),
                    Catch::Contains("no order"));
  // Before no place, the exception is the reactions' ("b never occurs other than right after
  // a").
  CHECK(same_language(command("c never occurs other than right after b, and every b is "
                              "followed at once by c",
                              v),
                      f("G(b <-> X c)")));
}

TEST_CASE("Offline: words the constructions cannot read are refused, not dropped",
          "[nl][offline][errors]") {
  // A restart: read as filler, both the corrected and the correcting place were asked for.
  CHECK_THROWS_WITH(command("go to a, no wait, go to b"),
                    Catch::Contains("\"no wait\" (column 10)"));
  CHECK_THROWS_AS(command("head to d, or rather to h"), TranslationError);
  CHECK_THROWS_AS(command("visit a or b, but not both"), TranslationError);
  CHECK_THROWS_AS(command("it must never happen that you are at a and then never at d"),
                  TranslationError);
  CHECK_THROWS_AS(command("go to a, and then either b or c"), TranslationError);
  // A correction (the grammar reads a household one as the correction alone), a question, a
  // duration, a repetition of nothing said before (review9).
  const std::vector<std::string> house = {"room2",  "room3",  "kitchen", "hall",
                                          "desk_a", "desk_b", "dishes"};
  CHECK(same_language(command("Go to room 2, no, room 3, then to the hall.", house),
                      f("F(room3 & F hall)")));
  CHECK(
      same_language(command("Go to desk A and then the hall, sorry, not the hall, desk B.", house),
                    f("F(desk_a & F desk_b)")));
  CHECK_THROWS_WITH(command("You never go into the hall, do you?", house),
                    Catch::Contains("question"));
  CHECK(same_language(command("could you go to a and then b?"), f("F(a & F b)")));
  CHECK_THROWS_AS(command("Stay out of the kitchen for the next two hours.", house),
                  TranslationError);
  CHECK_THROWS_WITH(command("Do the same for room 2.", house),
                    Catch::Contains("repeats nothing said before it"));
  CHECK(same_language(command("Never go to b. The same goes for d."), f("G !b & G !d")));
  CHECK(same_language(command("avoid room 2 on way to bins", {"room2", "bins", "dishes"}),
                      f("!room2 U bins")));
  // "from then on" of a condition is read; of none, refused.
  CHECK(same_language(command("if you go to c, avoid a from then on"), f("G(c -> X G !a)")));
  CHECK_THROWS_WITH(command("going to a rules out going to d from then on"),
                    Catch::Contains("\"from then on\""));
  // One arrow is an implication (refused as a formula); a chain of them is a route, each
  // arrow "then".
  CHECK_THROWS_WITH(command("h -> a eventually"), Catch::Contains("looks like a formula"));
  CHECK_THROWS_WITH(command("d \xe2\x86\x92 eventually b"),
                    Catch::Contains("looks like a formula"));
  CHECK(same_language(command("visit b -> c -> d"), f("F(b & F(c & F d))")));
  CHECK(same_language(command("go c \xe2\x86\x92 b \xe2\x86\x92 h"), f("F(c & F(b & F h))")));
  // An upper bound on a visit asked for keeps the visit; on a permitted one, not.
  CHECK(same_language(command("visit d, but never more than once"),
                      f("F d & !F(d & (d U (!d & F d)))")));
  CHECK(same_language(command("you can go to d, but only once at most"),
                      f("!F(d & (d U (!d & F d)))")));
}

TEST_CASE("Offline: the person's own part in a command is set aside, the rest kept",
          "[nl][offline][own]") {
  // The demo's world and its command (examples/cli/demo_command.hpp).
  const std::vector<std::string> demo = {
      "room1",        "room2",     "room3",     "room4",        "room5",        "room6",
      "room7",        "corridor",  "bins",      "vacuum_room1", "vacuum_room2", "vacuum_room3",
      "vacuum_room4", "mop_room1", "mop_room2", "mop_room3",    "mop_room4",    "trash"};
  const std::string text =
      "Vacuum room 1 before you mop it. Vacuum room 2 before you mop it. "
      "Vacuum room 3 before you mop it. Vacuum room 4 before you mop it. "
      "Do not enter room 1 or room 2, I will clean them myself.";
  const auto r = OfflineTranslator{}.read(text, TextKind::command, demo);
  INFO(tandem::ltl::to_string(r.formula));
  CHECK(r.reader == "grammar");
  // An older reader's answer names that reader in its derivation (what --explain prints).
  {
    const auto old = OfflineTranslator{}.read("go to b right after you go to a", TextKind::command,
                                              std::vector<std::string>{"a", "b"});
    CHECK(old.reader == "constructions");
    CHECK(same_language(old.formula, f("G(a -> X b)")));
    REQUIRE(old.derivation.size() == 1);
    CHECK(old.derivation.front().rule == "older-reader:constructions");
    CHECK(old.derivation.front().words == "go to b right after you go to a");
  }
  CHECK(same_language(r.formula,
                      f("(!mop_room1 U vacuum_room1) & F mop_room1 & (!mop_room2 U vacuum_room2) & "
                        "F mop_room2 & (!mop_room3 U vacuum_room3) & F mop_room3 & "
                        "(!mop_room4 U vacuum_room4) & F mop_room4 & G !room1 & G !room2")));
  // "clean them": the tasks of cleaning at both rooms of "room 1 or room 2", said aside.
  CHECK(r.persons_part ==
        std::vector<std::string>{"vacuum_room1", "mop_room1", "vacuum_room2", "mop_room2"});

  const std::vector<std::pair<std::string, std::string>> rows = {
      {"Do not enter room 1 or room 2, I'll clean them myself.", "G !room1 & G !room2"},
      {"Do not enter room 1 or room 2; I will take care of them myself.", "G !room1 & G !room2"},
      {"Do not enter room 1 or room 2, I will clean them.", "G !room1 & G !room2"},
      {"Mop room 3. I'll do rooms 1 and 2 myself.", "F mop_room3"},
      {"I'll take care of room 1 myself, so vacuum room 2.", "F vacuum_room2"},
      {"Mop room 4 and I'll vacuum room 3 while you mop room 2.", "F mop_room4 & F mop_room2"},
      // Not the person's part: "I will need you to" is the robots' task.
      {"I will need you to vacuum room 1.", "F vacuum_room1"},
      // The demo's second command: every task is done before the end.
      {"Also take the trash out before you finish.", "F trash"},
      // "clean" as a verb: the room's tasks of cleaning.
      {"Clean room 3.", "F vacuum_room3 & F mop_room3"},
      {"Clean all rooms.",
       "F vacuum_room1 & F mop_room1 & F vacuum_room2 & F mop_room2 & F vacuum_room3 & "
       "F mop_room3 & F vacuum_room4 & F mop_room4"},
  };
  for (const auto& [sentence, gold] : rows) {
    INFO(sentence);
    const Formula got = command(sentence, demo);
    INFO(tandem::ltl::to_string(got));
    CHECK(same_language(got, f(gold)));
  }
  // The person's part alone leaves the robots nothing: refused, never `true`.
  CHECK_THROWS_WITH(command("I will clean room 1 myself.", demo), Catch::Contains("myself"));
  // What the person says they do must still be read: a place not in the vocabulary, a task
  // the vocabulary does not have, words between "I will" and the task.
  CHECK_THROWS_AS(command("Do not enter room 1, I will clean the garage myself.", demo),
                  TranslationError);
  CHECK_THROWS_AS(command("Mop room 4, I'll water room 1 myself.", demo), TranslationError);
  CHECK_THROWS_WITH(command("Mop room 4, I will then clean room 1 myself.", demo),
                    Catch::Contains("column"));
}

TEST_CASE("Offline: an empty vocabulary takes the named places as propositions",
          "[nl][offline][grounding]") {
  CHECK(command("go to the kitchen, then the garage", {}) == f("F(kitchen & F garage)"));
  CHECK(command("never enter the server room", {}) == f("G !server_room"));
}

TEST_CASE("Offline: a place that is not in the vocabulary is refused with where it is",
          "[nl][offline][errors]") {
  const std::vector<std::string> vocab = {"room1", "kitchen"};
  try {
    command("go to the kitchen and then to the garage", vocab);
    FAIL("no error");
  } catch (const TranslationError& e) {
    const std::string what = e.what();
    CHECK(what.find("\"garage\"") != std::string::npos);
    CHECK(what.find("column 35") != std::string::npos);
    CHECK(what.find("room1, kitchen") != std::string::npos);
    CHECK(e.text() == "go to the kitchen and then to the garage");
  }
  CHECK_THROWS_AS(command("visit the attic", vocab), TranslationError);
  CHECK_THROWS_WITH(command("please hurry up", vocab),
                    Catch::Contains("no place or task of the vocabulary"));
  CHECK_THROWS_WITH(preference("I'll do the laundry", vocab), Catch::Contains("\"laundry\""));
}

TEST_CASE("Offline: empty, odd and huge texts are errors, never crashes or hangs",
          "[nl][offline][robustness]") {
  CHECK_THROWS_WITH(command(""), Catch::Contains("empty"));
  CHECK_THROWS_WITH(command("   \n\t "), Catch::Contains("empty"));
  CHECK_THROWS_AS(command("?!?!...,,,;;"), TranslationError);
  CHECK_THROWS_AS(preference(""), TranslationError);
  CHECK_THROWS_AS(command("\xff\xfe\x80 \xe2\x82"), TranslationError);
  CHECK(command("go to a!!! then... b???") == command("go to a, then b"));
  CHECK(command("GO TO A, THEN B") == command("go to a, then b"));
  CHECK(command("don\xe2\x80\x99t go to a") == f("G !a"));  // curly apostrophe

  // A count is a formula (and an automaton) of its size: large ones are refused, fast.
  CHECK_THROWS_WITH(command("visit a exactly 9999 times"), Catch::Contains("count 9999"));
  CHECK(same_language(command("visit a exactly 100 times"), command("visit a exactly 100 times")));

  const std::string too_long(tandem::nl::detail::max_offline_text_length + 1, 'x');
  CHECK_THROWS_WITH(command(too_long), Catch::Contains("too long"));

  // Long but allowed: a sequence of 1,000 steps, translated quickly.
  std::string many;
  for (int i = 0; i < 1000; ++i) many += i % 2 ? "then b, " : "then a, ";
  const auto start = std::chrono::steady_clock::now();
  const Formula g = command("go to a, " + many + "and finally c");
  const auto secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(secs < 10.0);
  CHECK(same_language(g, f("F(a & F(b & F c))")));
}

TEST_CASE("Offline: preferences of the paper and the development set", "[nl][offline][pref]") {
  CHECK(preference("I'll do a") == f("!a"));
  CHECK(preference("Leave a to me") == f("!a"));
  CHECK(preference("Don't touch a") == f("!a"));
  CHECK(preference("c will be done for you") == f("!c"));
  CHECK(preference("could you do b") == f("b"));
  CHECK(preference("I hate doing c") == f("c"));
  CHECK(preference("I'm frustrated with a and need help") == f("a"));
  CHECK(preference("you do everything except a") == f("!a"));
  CHECK(preference("I'll handle the rest, you do e and h") == f("e & h"));
  CHECK(preference("I'll do a, could you do b?") == f("!a & b"));
  const auto rows = read_tsv("preferences_dev.tsv");
  REQUIRE(rows.size() > 40);
  const std::vector<std::string> vocab = {"a", "b", "c", "d", "e", "g"};
  for (const auto& [text, expected] : rows) {
    INFO(text << "  (want " << expected << ")");
    CHECK(preference(text, vocab) == f(expected));
  }
}

TEST_CASE("Offline: preference evaluation set (held apart) stays above the goals",
          "[nl][offline][pref]") {
  std::ifstream in(std::string(TANDEM_TEST_DATA) + "/preferences_eval.tsv");
  REQUIRE(in);
  std::string line;
  std::size_t right[3] = {0, 0, 0}, total[3] = {0, 0, 0};
  const std::vector<std::string> vocab = {"a", "b", "c", "d", "e"};
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::size_t start = 0;
    for (std::size_t k = 0; k <= line.size(); ++k)
      if (k == line.size() || line[k] == '\t') {
        cols.push_back(line.substr(start, k - start));
        start = k + 1;
      }
    REQUIRE(cols.size() == 4);
    const std::size_t n = cols[0] == "1" ? 1 : 2;
    ++total[n];
    try {
      if (preference(cols[2], vocab) == f(cols[3])) ++right[n];
    } catch (const TranslationError&) {
    }
  }
  REQUIRE(total[1] > 0);
  REQUIRE(total[2] > 0);
  const double single = static_cast<double>(right[1]) / static_cast<double>(total[1]);
  const double pair = static_cast<double>(right[2]) / static_cast<double>(total[2]);
  INFO("single-task " << single << ", two-task " << pair);
  CHECK(single >= 0.90);
  CHECK(pair >= 0.85);
}

TEST_CASE("Offline: held-out paraphrases are mostly right", "[nl][offline][heldout]") {
  const auto rows = read_tsv("commands_heldout.tsv");
  REQUIRE(rows.size() >= 25);
  std::size_t right = 0;
  for (const auto& [text, expected] : rows) {
    try {
      if (same_language(command(text), f(expected))) ++right;
    } catch (const TranslationError&) {
    }
  }
  const double accuracy = static_cast<double>(right) / static_cast<double>(rows.size());
  INFO(right << " of " << rows.size() << " held-out paraphrases right");
  CHECK(accuracy >= 0.70);
}

}  // namespace offline_translator_test
