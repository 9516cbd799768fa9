// SPDX-License-Identifier: MIT
/// \file LlmTranslator over a scripted LlmClient: extraction, checks, retries, lifting.

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/llm_translator.hpp>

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
