// SPDX-License-Identifier: MIT
/// \file LlmTranslator over a scripted LlmClient: extraction, checks, retries, lifting.

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/llm_translator.hpp>

#include "support/household_world.hpp"

namespace llm_translator_test {

using namespace tandem::nl;
using Catch::Matchers::Contains;
using tandem::ltl::Formula;
using tandem::ltl::parse;

namespace {

/// Answers from a script, and records what it was asked.
struct ScriptedClient {
  std::vector<std::string> answers;
  std::vector<ChatRequest> seen;
  std::size_t next = 0;

  ChatResponse complete(const ChatRequest& r) {
    seen.push_back(r);
    if (next >= answers.size()) throw LlmError("the script has no more answers");
    return {answers[next++], "stop", "scripted"};
  }
};

struct NotAClient {
  std::string complete(int) { return {}; }
};

static_assert(LlmClient<ScriptedClient>);
static_assert(!LlmClient<NotAClient>);
static_assert(!LlmClient<int>);
static_assert(Translator<LlmTranslator<ScriptedClient>>);
static_assert(Translator<LlmTranslator<ScriptedClient&>>);

LlmTranslator<ScriptedClient> scripted(std::vector<std::string> answers,
                                       LlmTranslatorOptions o = {}) {
  return LlmTranslator<ScriptedClient>(ScriptedClient{std::move(answers), {}, 0}, o);
}

}  // namespace

TEST_CASE("LlmTranslator: a chatty answer over placeholders comes back in the world's names",
          "[nl][llm]") {
  auto t = scripted({"Sure! Here it is:\n```\nF(a & F b)\n```"});
  const Formula f = t.translate({"Go to the red room and then to desk a",
                                 TextKind::command,
                                 {"red_room", "desk_a", "kitchen"}});
  CHECK(f == parse("F(red_room & F desk_a)"));
  REQUIRE(t.client().seen.size() == 1);
  const auto& msgs = t.client().seen[0].messages;
  CHECK_THAT(msgs.back().content,
             Contains("Go to a and then to b") && Contains("Use only these propositions: a, b."));
  CHECK(t.client().seen[0].temperature == 0.0);
  CHECK_FALSE(t.client().seen[0].grammar);
}

TEST_CASE("LlmTranslator: bad answers are asked again with the error fed back", "[nl][llm]") {
  auto t = scripted({"F(a & ", "F(a & F zz)", "F(a & F b)"});
  const Formula f = t.translate({"visit a and then b", TextKind::command, {"a", "b"}});
  CHECK(f == parse("F(a & F b)"));
  const auto& seen = t.client().seen;
  REQUIRE(seen.size() == 3);
  // The second request holds the first answer and what was wrong with it.
  REQUIRE(seen[1].messages.size() == seen[0].messages.size() + 2);
  CHECK(seen[1].messages[seen[0].messages.size()].role == "assistant");
  CHECK(seen[1].messages[seen[0].messages.size()].content == "F(a & ");
  CHECK_THAT(seen[1].messages.back().content, Contains("`F(a &` is not a formula"));
  CHECK_THAT(seen[2].messages.back().content, Contains("outside the vocabulary: zz"));
}

TEST_CASE("LlmTranslator: after max_attempts, an error that lists every attempt", "[nl][llm]") {
  LlmTranslatorOptions o;
  o.max_attempts = 3;
  auto t = scripted({"I cannot help with that.", "F(", "G hallway"}, o);
  try {
    t.translate({"visit a", TextKind::command, {"a"}});
    FAIL("no exception");
  } catch (const TranslationError& e) {
    CHECK(e.attempts().size() == 3);
    CHECK(e.text() == "visit a");
    CHECK_THAT(std::string(e.what()), Contains("no usable answer in 3 attempts") &&
                                          Contains("attempt 1") && Contains("attempt 3") &&
                                          Contains("hallway"));
  }
  CHECK(t.client().seen.size() == 3);
}

TEST_CASE("LlmTranslator: prefix, JSON and Unicode answers", "[nl][llm]") {
  CHECK(scripted({"& F a F b"}).translate({"visit a and b", TextKind::command, {"a", "b"}}) ==
        parse("F a & F b"));
  CHECK(scripted({R"j({"ltl": "G(a -> F b)"})j"}).translate({"x", TextKind::command, {}}) ==
        parse("G(a -> F b)"));
  CHECK(scripted({"\xE2\x97\x87(a \xE2\x88\xA7 \xE2\x97\x87"
                  "b)"})  // ◇(a ∧ ◇b)
            .translate({"x", TextKind::command, {"a", "b"}}) == parse("F(a & F b)"));
}

TEST_CASE("LlmTranslator: preferences are conjunctions of task literals", "[nl][llm][pref]") {
  auto t = scripted({"The human wants to mop.\nLogical Command for AI: \"F mop\"",
                     "Logical Command for AI: \"!mop & vacuum\""});
  const Formula f =
      t.translate({"I'll mop, you vacuum", TextKind::preference, {"vacuum", "mop", "dust"}});
  CHECK(f == parse("vacuum & !mop"));
  const auto& seen = t.client().seen;
  REQUIRE(seen.size() == 2);
  CHECK_THAT(seen[0].messages.back().content, Contains("The tasks are: vacuum, mop, dust."));
  CHECK_THAT(seen[1].messages.back().content, Contains("is not a preference"));
  CHECK(is_preference_formula(parse("a & !b & c")));
  CHECK(is_preference_formula(parse("!a")));
  CHECK(is_preference_formula(parse("true")));
  CHECK_FALSE(is_preference_formula(parse("a | b")));
  CHECK_FALSE(is_preference_formula(parse("F a")));
}

TEST_CASE("LlmTranslator: the model server failing ends the translation", "[nl][llm]") {
  auto t = scripted({});
  CHECK_THROWS_WITH(t.translate({"visit a", TextKind::command, {"a"}}),
                    Contains("the model server failed") && Contains("no more answers"));
}

TEST_CASE("LlmTranslator: an ambiguous referring expression is refused before asking",
          "[nl][llm]") {
  auto t = scripted({"F a"});
  CHECK_THROWS_AS(t.translate({"go to table 1c", TextKind::command, {"table_1a", "table_1b"}}),
                  TranslationError);
  CHECK(t.client().seen.empty());
}

TEST_CASE("LlmTranslator: constrained decoding sends the grammar of the lifted vocabulary",
          "[nl][llm]") {
  LlmTranslatorOptions o;
  o.constrain = true;
  o.seed = 11;
  auto t = scripted({"F a"}, o);
  CHECK(t.translate({"go to the kitchen", TextKind::command, {"kitchen", "hall"}}) ==
        parse("F kitchen"));
  const auto& r = t.client().seen.at(0);
  REQUIRE(r.grammar);
  CHECK_THAT(*r.grammar, Contains("prop ::= \"a\"\n"));
  CHECK(r.seed == std::optional<std::uint64_t>(11));
  auto p = scripted({"mop"}, o);
  p.translate({"please mop", TextKind::preference, {"mop", "vacuum"}});
  REQUIRE(p.client().seen.at(0).grammar);
  CHECK_THAT(*p.client().seen.at(0).grammar, Contains("literal ::= \"!\"? prop"));
}

TEST_CASE("read_answer: says why an answer is refused", "[nl][llm]") {
  auto r = read_answer("", TextKind::command, {});
  CHECK_FALSE(r);
  CHECK(r.problem == "the answer is empty");
  r = read_answer("F(a", TextKind::command, {});
  CHECK_FALSE(r);
  CHECK_THAT(r.problem, Contains("is not a formula"));
  r = read_answer("G(a -> F c)", TextKind::command, {"a", "b"});
  CHECK_FALSE(r);
  CHECK_THAT(r.problem, Contains("outside the vocabulary: c") && Contains("allowed: a, b"));
  r = read_answer("G(a -> F b)", TextKind::command, {"a", "b"});
  REQUIRE(r);
  CHECK(*r.formula == parse("G(a -> F b)"));
  r = read_answer("Logical Command for AI: \"mop & !mop\"", TextKind::preference, {"mop"});
  CHECK_FALSE(r);
  CHECK_THAT(r.problem, Contains("contradicts itself"));
}

namespace {

const Vocabulary& household() { return tandem::testing::household_vocabulary(); }

}  // namespace

TEST_CASE("LlmTranslator: the demo sentence reaches the model whole, with mop_room1 named",
          "[nl][llm][household]") {
  // Issue 12: it was sent as "a before you mop it." with only `a` allowed.
  auto t = scripted({"(!mop_room1 U vacuum_room1) & F mop_room1"});
  const Formula f =
      t.translate({"Vacuum room 1 before you mop it.", TextKind::command, household()});
  CHECK(f == parse("(!mop_room1 U vacuum_room1) & F mop_room1"));
  const std::string& ask = t.client().seen.at(0).messages.back().content;
  CHECK_THAT(ask, Contains("Command: Vacuum room 1 before you mop it.") &&
                      Contains("- mop_room1: a task, mop done in room1 (\"mop room 1\"") &&
                      Contains("- vacuum_room1: a task, vacuum done in room1"));
}

TEST_CASE("LlmTranslator: the model is sent the verb and object of every task mentioned",
          "[nl][llm][household]") {
  // Each text with the tasks it mentions: the model must get the text as written (every
  // verb with its object, a pronoun with what it refers to) and each task listed with its
  // verb and place.
  struct Case {
    const char* text;
    std::vector<std::string> tasks;
  };
  const std::vector<Case> cases = {
      {"Vacuum room 1 before you mop it, and take the book to desk a",
       {"vacuum_room1", "mop_room1"}},
      {"Once room 1 is vacuumed, mop it; do the same for room 2.",
       {"vacuum_room1", "mop_room1", "vacuum_room2", "mop_room2"}},
      {"Mop room 1 only after you have vacuumed it.", {"mop_room1", "vacuum_room1"}},
      {"please do the dishes and then take out the trash", {"dishes", "trash"}},
      {"Vacuum all four rooms.", {"vacuum_room1", "vacuum_room4"}},
      {"The mopping of room 2 comes first, then water the plants", {"mop_room2", "water_plants"}},
      {"I'll handle the watering; you take the rubbish out", {"water_plants", "trash"}},
  };
  for (const Case& c : cases) {
    auto t = scripted({"F dishes"});
    t.translate({c.text, TextKind::command, household()});
    const std::string& ask = t.client().seen.at(0).messages.back().content;
    INFO(c.text << "\n" << ask);
    CHECK_THAT(ask, Contains("Command: " + std::string(c.text) + "\n"));
    for (const std::string& task : c.tasks) {
      const VocabularyEntry* e = household().find(task);
      REQUIRE(e != nullptr);
      std::string listed = "- " + task + ": a task";
      if (!e->verb.empty() && !e->place.empty()) listed += ", " + e->verb + " done in " + e->place;
      CHECK_THAT(ask, Contains(listed));
    }
  }
}

TEST_CASE("LlmTranslator: places and objects alone are still lifted, with their kinds",
          "[nl][llm][household]") {
  auto t = scripted({"F(a & F b) & G !c"});
  const Formula f = t.translate(
      {"bring the juice to desk b and never enter the kitchen", TextKind::command, household()});
  CHECK(f == parse("F(juice & F desk_b) & G !kitchen"));
  const std::string& ask = t.client().seen.at(0).messages.back().content;
  CHECK_THAT(ask, Contains("Command: bring a to b and never enter c") &&
                      Contains("Use only these propositions: a, b, c.") &&
                      Contains("- a: an object, true when a robot picks it up") &&
                      Contains("- b: a place"));
}

TEST_CASE("LlmTranslator: a preference is asked over the tasks, with their words",
          "[nl][llm][household][pref]") {
  LlmTranslatorOptions o;
  o.constrain = true;
  auto t = scripted({"Logical Command for AI: \"!water_plants\""}, o);
  CHECK(t.translate({"I'll handle the watering", TextKind::preference, household()}) ==
        parse("!water_plants"));
  const auto& r = t.client().seen.at(0);
  CHECK_THAT(r.messages.back().content, Contains("The tasks are: vacuum_room1,") &&
                                            Contains("- mop_room2: \"mop room 2\"") &&
                                            !Contains("- kitchen"));
  REQUIRE(r.grammar);
  CHECK_THAT(*r.grammar, Contains("\"water_plants\"") && !Contains("\"kitchen\""));
}

TEST_CASE("LlmTranslator: a time budget ends the translation", "[nl][llm][budget]") {
  struct Slow {
    int calls = 0;
    ChatResponse complete(const ChatRequest& r) {
      ++calls;
      REQUIRE(r.deadline);
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
      return {"not a formula (", "stop", ""};
    }
  };
  LlmTranslatorOptions o;
  o.max_attempts = 50;
  o.time_budget = std::chrono::milliseconds(150);
  LlmTranslator<Slow> t(Slow{}, o);
  CHECK_THROWS_WITH(t.translate({"visit a", TextKind::command, {"a"}}),
                    Contains("the time budget of 0.15 s ran out after"));
  CHECK(t.client().calls >= 2);
  CHECK(t.client().calls <= 4);
}

TEST_CASE("read_answer: a proposition with control characters is refused", "[nl][llm]") {
  auto r = read_answer("F \"\x1b[2J\"", TextKind::command, {});
  CHECK_FALSE(r);
  CHECK_THAT(r.problem, Contains("control characters") && Contains("\\x1b[2J"));
}

}  // namespace llm_translator_test
