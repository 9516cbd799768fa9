// SPDX-License-Identifier: MIT
/// \file The tool's language commands offline (`tandem translate` batches), and the
/// scenario fields the language stage reads (`objects`).

#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "grid_world/tandem_grid/scenario.hpp"
#include "llm_client/cli_commands.hpp"

namespace language_cli_test {

using Catch::Matchers::Contains;

namespace {

using Run = tandem::testing::CommandRun;

Run translate(const std::vector<std::string>& args, const std::string& input = "") {
  return tandem::testing::run_translate(args, input);
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

const char* const objects_scenario = R"({
  "map": {"width": 6, "height": 3, "rows": ["......", "......", "......"]},
  "regions": { "room1": [[0, 0, 1, 1]], "desk_a": [[4, 0, 5, 0]] },
  "objects": { "book": [[2, 2, 2, 2]], "juice": [3, 2, 3, 2] },
  "tasks":   { "vacuum_room1": { "region": "room1", "duration": 2 } },
  "robots":  [ { "start": [0, 2] } ],
  "task": "F(book & F desk_a) & F vacuum_room1"
})";

std::string scenario_error(const std::string& text) {
  try {
    tandem::grid::parse_scenario(text);
  } catch (const tandem::grid::ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = objects_scenario;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("translate: standard input gives one line per line, a refused one empty",
          "[cli][translate][batch]") {
  // The project's pre-stop check: the garage is no name of the vocabulary.
  const Run r =
      translate({"--vocabulary", "room1,room2"}, "go to room 1\ngo to the garage\ngo to room 2\n");
  CHECK(r.status == 1);
  CHECK(r.out == "F room1\n\nF room2\n");
  CHECK(lines(r.out) == 3);
  CHECK_THAT(r.err,
             Contains("error: 2: cannot translate \"go to the garage\"") && Contains("garage"));
  CHECK(lines(r.err) == 1);
}

TEST_CASE("translate: blank lines, a byte-order mark, CRLF and a last line without newline",
          "[cli][translate][batch]") {
  const Run r = translate({"--vocabulary", "room1,room2"},
                          "\xEF\xBB\xBFgo to room 1\r\n\r\n   \ngo to room 2");
  CHECK(r.status == 0);
  CHECK(r.out == "F room1\n\n\nF room2\n");
  CHECK(r.err.empty());
}

TEST_CASE("translate: from the arguments, a refused text prints only its error",
          "[cli][translate]") {
  const Run r = translate({"--vocabulary", "room1,room2", "go to room 1", "go to the garage"});
  CHECK(r.status == 1);
  CHECK(r.out == "F room1\n");
  CHECK_THAT(r.err, Contains("error: cannot translate \"go to the garage\""));
}

TEST_CASE("translate: text echoed in an error is escaped", "[cli][translate][safe_text]") {
  const Run r = translate({"--vocabulary", "room1"}, "go to \x1b[2Jthe garage\n");
  CHECK(r.status == 1);
  CHECK(r.err.find('\x1b') == std::string::npos);
  CHECK_THAT(r.err, Contains("\\x1b[2J"));
}

TEST_CASE("Scenario: objects lie in regions, and are regions of the world",
          "[grid_world][scenario][objects]") {
  const auto s = tandem::grid::parse_scenario(objects_scenario);
  CHECK(s.objects == std::vector<std::string>{"book", "juice"});
  CHECK(s.is_object("book"));
  CHECK_FALSE(s.is_object("room1"));
  REQUIRE(s.region("book") != nullptr);
  CHECK(s.region("book")->contains({2, 2}));
  CHECK(s.region("juice")->contains({3, 2}));
  CHECK(s.vocabulary() ==
        std::vector<std::string>{"room1", "desk_a", "book", "juice", "vacuum_room1"});
  REQUIRE(s.task_formula);
}

TEST_CASE("Scenario: bad objects name their field", "[grid_world][scenario][objects]") {
  CHECK_THAT(scenario_error(with(R"("book": [[2, 2, 2, 2]])", R"("room1": [[2, 2, 2, 2]])")),
             Contains("objects.room1: 'room1' is already the name of a region"));
  CHECK_THAT(scenario_error(with(R"("book": [[2, 2, 2, 2]])", R"("book": [[2, 2, 9, 2]])")),
             Contains("objects.book[0]: rectangle [2, 2, 9, 2] is off the 6x3 map"));
  CHECK_THAT(scenario_error(with(R"("book": [[2, 2, 2, 2]])", R"("G": [[2, 2, 2, 2]])")),
             Contains("objects.G: 'G' cannot be a proposition"));
  CHECK_THAT(scenario_error(with(R"("objects": { "book": [[2, 2, 2, 2]], "juice": [3, 2, 3, 2] })",
                                 R"("objects": 3)")),
             Contains("objects: expected an object, found an integer"));
  CHECK_THAT(scenario_error(with("F vacuum_room1", "F cup")),
             Contains("task: ") && Contains("cup"));
}

TEST_CASE("Scenario: sizes out of range say the range", "[grid_world][scenario]") {
  // Issue 14: width 2^31 said only "must be a positive integer".
  CHECK_THAT(scenario_error(with(R"("width": 6)", R"("width": 2147483648)")),
             Contains("map.width: must be a whole number from 1 to 100000, not 2147483648"));
  CHECK_THAT(scenario_error(with(R"("height": 3)", R"("height": 0)")),
             Contains("map.height: must be a whole number from 1 to 100000, not 0"));
  CHECK_THAT(scenario_error(with(R"("duration": 2)", R"("duration": 2000000)")),
             Contains("tasks.vacuum_room1.duration: must be a whole number of steps from 1 to "
                      "1000000, not 2000000"));
}

}  // namespace language_cli_test
