// SPDX-License-Identifier: MIT
/// \file Answer extraction, lifting and prompts.

#include <algorithm>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/extract.hpp>
#include <tandem/nl/lifting.hpp>
#include <tandem/nl/prompt.hpp>
#include <tandem/nl/translator.hpp>

namespace language_test {

using namespace tandem::nl;
using Catch::Matchers::Contains;
using tandem::ltl::Formula;

namespace {

std::string first_candidate(std::string_view answer) {
  const auto c = formula_candidates(answer);
  return c.empty() ? std::string("<none>") : c.front();
}

}  // namespace

TEST_CASE("Extract: the formula comes first whatever the wrapping", "[nl][extract]") {
  CHECK(first_candidate("F(a & F b)") == "F(a & F b)");
  CHECK(first_candidate("  G !a.  ") == "G !a");
  CHECK(first_candidate("Sure! Here it is:\n```ltl\nF(a & F b)\n```\nHope it helps.") ==
        "F(a & F b)");
  CHECK(first_candidate("```\nG(a -> X b)\n```") == "G(a -> X b)");
  CHECK(first_candidate("The formula is `G(a -> F b)`.") == "G(a -> F b)");
  CHECK(first_candidate("Logical Command for AI: \"e & g\"") == "e & g");
  CHECK(first_candidate("The human wants help.\nLogical Command for AI: \"!a\"\nI'll do it!") ==
        "!a");
  CHECK(first_candidate("Logical Command for AI: \xE2\x80\x9C\xC2\xAC"
                        "a\xE2\x80\x9D") ==
        "\xC2\xAC"
        "a");  // curly quotes around ¬a
  CHECK(first_candidate("logical command for ai: b & c") == "b & c");
  CHECK(first_candidate(R"({"ltl": "G !a & F b"})") == "G !a & F b");
  CHECK(first_candidate(R"(Answer: {"formula": "F \"desk a\""})") == "F \"desk a\"");
  CHECK(first_candidate(R"({"ltl":"a U b","explanation":"wait"})") == "a U b");
  CHECK(first_candidate("LTL: F a & F b") == "F a & F b");
  CHECK(first_candidate("**LTL formula:** G F a") == "G F a");
  CHECK(first_candidate("Translation = & F a F b") == "& F a F b");
  CHECK(first_candidate("'F a'") == "F a");
  CHECK(first_candidate("\"desk a\" & F b") == "\"desk a\" & F b");  // not one quoted string
}

TEST_CASE("Extract: chatty prose puts lines that look like formulas first", "[nl][extract]") {
  const auto c = formula_candidates("Let me think.\nThe robot must visit a, then b.\nF(a & F b)");
  REQUIRE(!c.empty());
  CHECK(c.front() == "F(a & F b)");
  CHECK(std::find(c.begin(), c.end(), "Let me think") != c.end());  // still tried, later
}

TEST_CASE("Extract: nothing to extract", "[nl][extract]") {
  CHECK(formula_candidates("").empty());
  CHECK(formula_candidates("   \n\n ").empty());
  CHECK(clean_candidate(" `F a`; ") == "F a");
}

TEST_CASE("Lifting: grounding is exact, then normalised, then nearest", "[nl][lifting]") {
  const std::vector<std::string> vocab{"desk_a", "red_room", "room1", "room2", "kitchen"};
  auto g = ground("desk a", vocab);
  REQUIRE(g);
  CHECK(g->name == "desk_a");
  CHECK(g->kind == MatchKind::exact);
  g = ground("The Red-Room", vocab);
  REQUIRE(g);
  CHECK(g->name == "red_room");
  CHECK(g->kind == MatchKind::normalized);
  g = ground("room one", vocab);
  REQUIRE(g);
  CHECK(g->name == "room1");
  g = ground("kitchn", vocab);
  REQUIRE(g);
  CHECK(g->name == "kitchen");
  CHECK(g->kind == MatchKind::nearest);
  CHECK(g->distance == 1);
  CHECK_FALSE(ground("room 3", vocab));  // digits must agree
  CHECK_FALSE(ground("garage", vocab));
  CHECK_FALSE(ground("", vocab));
  CHECK(normalize_expression("the Red  Room") == "redroom");
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("", "abc") == 3);
}

TEST_CASE("Lifting: an expression equally near two names is an error", "[nl][lifting]") {
  const std::vector<std::string> vocab{"table_1a", "table_1b"};
  CHECK_THROWS_AS(ground("table 1c", vocab), LiftingError);
  CHECK_THROWS_WITH(ground("table 1c", vocab), Contains("table_1a") && Contains("table_1b"));
  const std::vector<std::string> same{"Desk_A", "desk_a"};
  CHECK_THROWS_AS(ground("desk-a", same), LiftingError);  // both normalise to "deska"
  CHECK(ground("desk_a", same)->name == "desk_a");        // but exact wins
}

TEST_CASE("Lifting: referring expressions become placeholders, and come back", "[nl][lifting]") {
  const std::vector<std::string> vocab{"desk_a", "red_room", "room1", "kitchen"};
  const auto l =
      lift("Go to the red room, then desk a; avoid room one, and the red room again", vocab);
  CHECK(l.text == "Go to a, then b; avoid c, and a again");
  REQUIRE(l.placeholders.size() == 3);
  CHECK(l.placeholders[0] == std::pair<std::string, std::string>{"a", "red_room"});
  CHECK(l.placeholders[1] == std::pair<std::string, std::string>{"b", "desk_a"});
  CHECK(l.placeholders[2] == std::pair<std::string, std::string>{"c", "room1"});
  CHECK(l.placeholder_names() == std::vector<std::string>{"a", "b", "c"});
  const Formula a = Formula::ap("a");
  const Formula b = Formula::ap("b");
  const Formula c = Formula::ap("c");
  const Formula lowered = lower(finally(a & finally(b)) & globally(!c), l);
  CHECK(tandem::ltl::to_string(lowered) ==
        tandem::ltl::to_string(finally(Formula::ap("red_room") & finally(Formula::ap("desk_a"))) &
                               globally(!Formula::ap("room1"))));
}

TEST_CASE("Lifting: placeholders never clash with words left in the text", "[nl][lifting]") {
  // "a" stays an article here, so the placeholder is not "a".
  const auto l = lift("take a break, then visit the kitchen", {"kitchen"});
  REQUIRE(l.placeholders.size() == 1);
  CHECK(l.placeholders[0].first == "b");
  CHECK(l.text == "take a break, then visit b");
  // An article before a name goes with it.
  CHECK(lift("visit a kitchen", {"kitchen"}).text == "visit a");
  // A lifted vocabulary of letters maps to itself when it can.
  const auto m = lift("visit a and then b", {"a", "b"});
  CHECK(m.text == "visit a and then b");
  CHECK(m.name_of("a") == std::optional<std::string>("a"));
  CHECK(m.name_of("b") == std::optional<std::string>("b"));
  // Nothing to lift.
  const auto n = lift("stay where you are", {"kitchen"});
  CHECK(n.text == "stay where you are");
  CHECK(n.placeholders.empty());
}

TEST_CASE("Lifting: a mention never runs over punctuation, nor swallows a word by a typo",
          "[nl][lifting]") {
  // Issue 12: "go to room 2, I said" was sent as "go to a said".
  const auto l = lift("go to room 2, I said", {"room1", "room2"});
  CHECK(l.text == "go to a, I said");
  REQUIRE(l.placeholders.size() == 1);
  CHECK(l.placeholders[0].second == "room2");
  CHECK(lift("go to room 2 I said", {"room1", "room2"}).text == "go to a I said");
  CHECK(lift("go to the kitchn, then the hall", {"kitchen", "hall"}).text == "go to a, then b");
  CHECK(lift("visit desk-a", {"desk_a"}).text == "visit a");
}

TEST_CASE("Lifting: a text that mentions a task is sent whole", "[nl][lifting]") {
  const Vocabulary v = Vocabulary::from_names(
      {"room1", "room2", "kitchen", "desk_a", "vacuum_room1", "mop_room1", "dishes", "book"});
  // The demo's sentence: "mop it" names mop_room1 through a pronoun; lifting "vacuum room 1"
  // or "room 1" would leave the model no way to name it.
  const auto demo = lift("Vacuum room 1 before you mop it.", v);
  CHECK(demo.text == "Vacuum room 1 before you mop it.");
  CHECK(demo.placeholders.empty());
  CHECK(demo.task_word == "vacuum");
  CHECK(demo.task_name == "vacuum_room1");
  CHECK(lift("the washing-up, then the kitchen", v).placeholders.empty());
  // Places and objects alone are lifted, by their phrases too.
  const auto places = lift("take the book to desk A, then go to room one", v);
  CHECK(places.text == "take a to b, then go to c");
  REQUIRE(places.placeholders.size() == 3);
  CHECK(places.placeholders[0].second == "book");
  CHECK(places.placeholders[1].second == "desk_a");
  CHECK(places.placeholders[2].second == "room1");
  CHECK(task_mention("go to the kitchen", v).first.empty());
  CHECK(task_mention("do the dishes", v) ==
        std::pair<std::string, std::string>{"dishes", "dishes"});
  CHECK(task_mention("take the book to desk a", v).first.empty());  // "take" is a delivery's too
}

TEST_CASE("Prompt: the vocabulary is listed with its kinds and words", "[nl][prompt]") {
  const Vocabulary v = Vocabulary::from_names({"room1", "vacuum_room1", "mop_room1", "book"});
  const std::string lines = proposition_lines(v);
  CHECK_THAT(lines, Contains("Use only these propositions: room1, vacuum_room1, mop_room1, book."));
  CHECK_THAT(lines, Contains("- room1: a place (\"room 1\""));
  CHECK_THAT(lines, Contains("- vacuum_room1: a task, vacuum done in room1 (\"vacuum room 1\""));
  CHECK_THAT(lines, Contains("- mop_room1: a task, mop done in room1 (\"mop room 1\""));
  CHECK_THAT(lines, Contains("- book: an object, true when a robot picks it up ("));
  // Bare letters need no list.
  CHECK(proposition_lines(Vocabulary::from_names({"a", "b"})) ==
        "Use only these propositions: a, b.");
  const auto msgs = command_prompt("Vacuum room 1 before you mop it.", v);
  CHECK_THAT(msgs.back().content, Contains("Command: Vacuum room 1 before you mop it.") &&
                                      Contains("- mop_room1: a task"));
}

TEST_CASE("Prompt: household examples beside the navigation ones", "[nl][prompt]") {
  const auto& hh = household_examples();
  REQUIRE(hh.size() >= 6);
  const auto msgs = command_prompt("go to a then b", {"a", "b"});
  REQUIRE(msgs.size() == 1 + 2 * (command_examples().size() + hh.size()) + 1);
  bool delivery = false, before = false;
  for (const auto& ex : hh) {
    // Each example's formula parses over its own names only, and its names are listed.
    const auto f = tandem::ltl::parse(std::string(ex.formula));
    for (const auto& ap : tandem::ltl::atomic_propositions(f))
      CHECK(std::find(ex.names.begin(), ex.names.end(), ap) != ex.names.end());
    delivery = delivery || ex.construction.find("take X to Y") != std::string_view::npos;
    before = before || ex.construction == "A before B";
  }
  CHECK(delivery);
  CHECK(before);
  const std::size_t first = 1 + 2 * command_examples().size();
  CHECK_THAT(msgs[first].content,
             Contains("Command: " + std::string(hh[0].text)) && Contains("- vacuum_hall: a task"));
  CHECK(msgs[first + 1].content == std::string(hh[0].formula));
}

TEST_CASE("Prompt: commands carry one example per Lang2LTL pattern", "[nl][prompt]") {
  const auto& ex = command_examples();
  CHECK(ex.size() == 15);
  std::vector<std::string_view> patterns;
  for (const auto& e : ex) patterns.push_back(e.pattern);
  std::sort(patterns.begin(), patterns.end());
  CHECK(std::adjacent_find(patterns.begin(), patterns.end()) == patterns.end());
  const auto msgs = command_prompt("go to a then b", {"a", "b"});
  REQUIRE(msgs.size() == 1 + 2 * (ex.size() + household_examples().size()) + 1);
  CHECK(msgs.front().role == "system");
  CHECK_THAT(msgs.front().content, Contains("LTL") && Contains("U (until)"));
  CHECK(msgs[1].role == "user");
  CHECK(msgs[2].role == "assistant");
  CHECK(msgs[2].content == std::string(ex[0].formula));
  CHECK(msgs.back().role == "user");
  CHECK_THAT(msgs.back().content,
             Contains("go to a then b") && Contains("Use only these propositions: a, b"));
}

TEST_CASE("Prompt: preferences use the paper's prompt with the world's task names",
          "[nl][prompt]") {
  const auto msgs = preference_prompt("I hate mopping, please do it", {"vacuum", "mop", "dust"});
  REQUIRE(msgs.size() == 2);
  CHECK(msgs[0].content == "You are a robot trying to do task allocation with human.");
  const std::string& u = msgs[1].content;
  CHECK_THAT(u, Contains("Logical Command for AI:"));
  CHECK_THAT(u, Contains("The tasks are: vacuum, mop, dust."));
  CHECK_THAT(u, Contains("could you please focus on vacuum and mop? Logical Command for AI: "
                         "\"vacuum & mop\""));
  CHECK_THAT(u, Contains("Leave dust to me"));
  CHECK(u.substr(u.size() - 60).find("I hate mopping, please do it Logical Command for AI:") !=
        std::string::npos);
  // Without task names the paper's letters stay.
  const auto plain = preference_prompt("x", {});
  CHECK_THAT(plain[1].content, Contains("focus on e and g? Logical Command for AI: \"e & g\""));
  CHECK_THAT(retry_message(TextKind::preference, "`F a` is not a preference", {"a"}),
             Contains("`F a` is not a preference") && Contains("Use only these propositions: a"));
}

TEST_CASE("Prompt: preferences list the tasks with their words", "[nl][prompt]") {
  const Vocabulary v =
      Vocabulary::from_names({"kitchen", "water_plants", "dishes", "mop_room2", "room2"});
  const std::string u = preference_prompt("I'll handle the watering", v)[1].content;
  CHECK_THAT(u, Contains("The tasks are: water_plants, dishes, mop_room2."));
  CHECK_THAT(u, Contains("- water_plants: "));
  CHECK_THAT(u, Contains("- dishes: ") && Contains("- mop_room2: \"mop room 2\""));
  CHECK(u.find("- kitchen") == std::string::npos);
}

TEST_CASE("Translator: the request and error types", "[nl][translator]") {
  CHECK(to_string(TextKind::command) == "command");
  CHECK(text_kind_from_string("preference") == TextKind::preference);
  CHECK_FALSE(text_kind_from_string("wish"));
  const TranslationError e("go there", "no usable answer", {{"F(", "1:3: expected a formula"}});
  CHECK_THAT(std::string(e.what()), Contains("cannot translate \"go there\"") &&
                                        Contains("attempt 1: \"F(\" -> 1:3: expected a formula"));
  CHECK(e.attempts().size() == 1);
  CHECK(e.reason() == "no usable answer");
  CHECK(e.text() == "go there");
}

}  // namespace language_test
