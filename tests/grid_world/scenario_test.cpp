// SPDX-License-Identifier: MIT
/// \file Scenario files: what a good one gives, and the field every bad one names.

#include "tandem_grid/scenario.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include <tandem/ltl/print.hpp>

#include "cli/parse_command.hpp"

namespace scenario_test {

using namespace tandem::grid;

namespace {

const char* const good = R"({
  "map": {"width": 6, "height": 4, "rows": ["......", ".@@...", "......", "...G.."]},
  "regions": { "room1": [[0, 0, 1, 1]], "desk_a": [[4, 2, 5, 3], [0, 3, 0, 3]], "dock": [5, 0, 5, 0] },
  "tasks":   { "vacuum": { "region": "room1", "duration": 3 }, "mop": { "region": "desk_a" } },
  "robots":  [ { "name": "r1", "start": [2, 0] }, { "start": [3, 3] } ],
  "human":   { "name": "ann", "start": [5, 3], "speed": 0.5 },
  "task": "F(vacuum & F mop) & G !dock",
  "preference": "!vacuum",
  "_note": "keys starting with _ are comments"
})";

/// The field named by the error of a scenario text (fails the test when it parses).
std::string error_field(const std::string& text, std::string* message = nullptr) {
  try {
    parse_scenario(text);
  } catch (const ScenarioError& e) {
    if (message != nullptr) *message = e.what();
    return e.field();
  }
  FAIL("the scenario was accepted: " << text);
  return "";
}

/// `good` with `from` replaced by `to` (which must occur).
std::string with(const std::string& from, const std::string& to) {
  std::string s = good;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("Scenario: a good scenario gives its map, regions, tasks, agents and formulas",
          "[grid_world][scenario]") {
  const Scenario s = parse_scenario(good);
  CHECK(s.map == "inline");
  CHECK(s.grid.width() == 6);
  CHECK(s.grid.height() == 4);
  CHECK_FALSE(s.grid.free(Cell{1, 1}));
  CHECK(s.grid.free(Cell{3, 3}));  // G is free
  REQUIRE(s.regions.size() == 3);
  CHECK(s.region("desk_a")->rects.size() == 2);
  CHECK(s.region("desk_a")->contains(Cell{0, 3}));
  CHECK(s.region("dock")->rects == std::vector<Rect>{{5, 0, 5, 0}});
  REQUIRE(s.tasks.size() == 2);
  CHECK(s.task_spec("vacuum")->duration == 3);
  CHECK(s.task_spec("mop")->duration == 1);
  CHECK(s.task_spec("mop")->region == "desk_a");
  REQUIRE(s.robots.size() == 2);
  CHECK(s.robots[1].name == "r2");
  CHECK(s.robots[1].start == Cell{3, 3});
  REQUIRE(s.human);
  CHECK(s.human->name == "ann");
  CHECK(s.human->speed == 0.5);
  REQUIRE(s.task_formula);
  CHECK(tandem::ltl::to_string(*s.task_formula) ==
        tandem::ltl::to_string(tandem::ltl::parse(*s.task)));
  REQUIRE(s.preference_formula);
  CHECK(s.vocabulary() == std::vector<std::string>{"room1", "desk_a", "dock", "vacuum", "mop"});
}

TEST_CASE("Scenario: every bad scenario names its field", "[grid_world][scenario][errors]") {
  std::string msg;
  // Malformed JSON, with line and column.
  CHECK(error_field("{\n  \"map\": [1, 2,\n}", &msg).empty());
  CHECK_THAT(msg, Catch::Contains("malformed JSON at 3:1"));
  CHECK(error_field("{\"map\": 1} trailing", &msg).empty());
  CHECK_THAT(msg, Catch::Contains("malformed JSON at 1:"));
  CHECK(error_field("[]") == "(top level)");
  // Missing fields and wrong types.
  CHECK(error_field(R"({"robots": [], "task": "true"})") == "map");
  CHECK(error_field(with(R"("robots":  [)", R"("robotz": 1, "robots":  [)"), &msg) == "robotz");
  CHECK_THAT(msg, Catch::Contains("unknown field"));
  CHECK(error_field(with(R"("task": "F(vacuum & F mop) & G !dock",)", "")) == "task");
  CHECK(error_field(with(R"("task": "F(vacuum & F mop) & G !dock")", R"("task": 3)"), &msg) ==
        "task");
  CHECK_THAT(msg, Catch::Contains("expected a string"));
  CHECK(error_field(with(R"({ "start": [3, 3] })", R"({ "start": [3] })")) == "robots[1].start");
  CHECK(error_field(with(R"({ "start": [3, 3] })", R"({ "start": ["3", 3] })")) ==
        "robots[1].start[0]");
  CHECK(error_field(with(R"({ "start": [3, 3] })", R"({ "name": "r9" })")) == "robots[1].start");
  CHECK(error_field(with(R"("duration": 3)", R"("duration": 0)")) == "tasks.vacuum.duration");
  CHECK(error_field(with(R"("duration": 3)", R"("duration": 2.5)")) == "tasks.vacuum.duration");
  CHECK(error_field(with(R"("width": 6)", R"("width": 7)")) == "map.rows[0]");
  CHECK(error_field(with(R"("height": 4)", R"("height": 5)")) == "map.rows");
  CHECK(error_field(with(R"("speed": 0.5)", R"("speed": 2)")) == "human.speed");
  // Robots off the map, on obstacles, on one cell; names.
  CHECK(error_field(with("[2, 0]", "[6, 0]"), &msg) == "robots[0].start");
  CHECK_THAT(msg, Catch::Contains("off the 6x4 map"));
  CHECK(error_field(with("[2, 0]", "[1, 1]"), &msg) == "robots[0].start");
  CHECK_THAT(msg, Catch::Contains("obstacle"));
  CHECK(error_field(with("[2, 0]", "[3, 3]"), &msg) == "robots[1].start");
  CHECK_THAT(msg, Catch::Contains("also the start of robots[0]"));
  CHECK(error_field(with("[5, 3]", "[3, 3]")) == "human.start");
  CHECK(error_field(with(R"("name": "ann")", R"("name": "r1")")) == "human.name");
  CHECK(error_field(with(R"("robots":  [ {)", R"("robots":  [)")).rfind("", 0) == 0);
  // Regions off the map, inverted, all obstacles, bad names.
  CHECK(error_field(with("[[4, 2, 5, 3]", "[[4, 2, 6, 3]"), &msg) == "regions.desk_a[0]");
  CHECK_THAT(msg, Catch::Contains("off the 6x4 map"));
  CHECK(error_field(with("[[0, 0, 1, 1]]", "[[1, 1, 0, 0]]")) == "regions.room1[0]");
  CHECK(error_field(with("[[0, 0, 1, 1]]", "[[1, 1, 2, 1]]")) == "regions.room1");
  CHECK(error_field(with("\"dock\": [5, 0, 5, 0]", "\"dock\": [5, 0, 5]")) == "regions.dock");
  CHECK(error_field(with("\"dock\"", "\"F\"")) == "regions.F");
  // Unknown region in a task, unknown propositions in the formulas.
  CHECK(error_field(with(R"("region": "room1")", R"("region": "room9")"), &msg) ==
        "tasks.vacuum.region");
  CHECK_THAT(msg, Catch::Contains("room9") && Catch::Contains("room1, desk_a, dock"));
  CHECK(error_field(with("G !dock", "G !kitchen"), &msg) == "task");
  CHECK_THAT(msg, Catch::Contains("kitchen"));
  CHECK(error_field(with("G !dock\"", "G !(dock\""), &msg) == "task");
  CHECK(error_field(with(R"("preference": "!vacuum")", R"("preference": "!dock")"), &msg) ==
        "preference");
  CHECK(error_field(with(R"("preference": "!vacuum")",
                         R"("preference": "!vacuum", "preference_text": "I mop")")) ==
        "preference_text");
  CHECK(error_field(with(R"("task": )", R"("command": "mop", "task": )")) == "command");
}

TEST_CASE("Scenario: a MovingAI map file is read relative to the scenario",
          "[grid_world][scenario]") {
  const auto dir = std::filesystem::temp_directory_path() / "tandem_grid_scenario_test";
  std::filesystem::create_directories(dir / "maps");
  {
    std::ofstream(dir / "maps" / "tiny.map")
        << "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n";
    std::ofstream(dir / "s.json") << R"({"map": "maps/tiny.map", "regions": {"a": [[3, 2, 3, 2]]},
      "robots": [{"name": "r1", "start": [0, 0]}], "task": "F a"})";
    std::ofstream(dir / "bad.json") << R"({"map": "maps/none.map", "robots": [], "task": "F a"})";
  }
  const Scenario s = load_scenario(dir / "s.json");
  CHECK(s.map == "maps/tiny.map");
  CHECK(s.grid.width() == 4);
  CHECK_FALSE(s.grid.free(Cell{2, 1}));
  try {
    load_scenario(dir / "bad.json");
    FAIL("accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.field() == "map");
    CHECK_THAT(e.what(), Catch::Contains("bad.json") && Catch::Contains("not found"));
  }
  CHECK_THROWS_AS(load_scenario(dir / "absent.json"), ScenarioError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Scenario: a file is read up to its limit; a byte-order mark is skipped",
          "[grid_world][scenario][errors]") {
  CHECK(max_scenario_bytes == std::size_t{64} << 20);
  // Issue 14: `--scenario /dev/zero` ended in a bare std::bad_alloc after 19 s.
  try {
    load_scenario("/dev/zero");
    FAIL("accepted");
  } catch (const ScenarioError& e) {
    CHECK_THAT(e.what(), Catch::Contains("/dev/zero: is larger than 64 MiB, the limit for a "
                                         "scenario file"));
  }
  CHECK_THROWS_WITH(load_scenario(std::filesystem::temp_directory_path()),
                    Catch::Contains("is a directory, not a scenario file"));
  const Scenario s = parse_scenario("\xEF\xBB\xBF" + std::string(good));
  CHECK(s.robots.size() == 2);
  // After the mark, a JSON error's column counts from the first character of the JSON.
  std::string message;
  CHECK(error_field("\xEF\xBB\xBF{]", &message).empty());
  CHECK_THAT(message, Catch::Contains("malformed JSON at 1:"));
  // An unknown map character in inline rows names its row and column.
  CHECK(error_field(with("\".@@...\"", "\".@x...\""), &message) == "map.rows[1]");
  CHECK_THAT(message, Catch::Contains("map.rows[1]: column 2: unknown map character 'x'"));
}

TEST_CASE("Scenario and parse errors never print raw control characters from the input",
          "[grid_world][scenario][errors]") {
  // Issue 14: a region named `\x1b[2Jx` printed `regions.^[[2Jx` raw: a terminal clears.
  std::string message;
  const std::string field = error_field(with("\"room1\"", "\"\\u001b[2Jx\""), &message);
  CHECK(field == "regions.\\x1b[2Jx");
  CHECK(message.find('\x1b') == std::string::npos);
  CHECK_THAT(message, Catch::Contains("regions.\\x1b[2Jx: '\\x1b[2Jx' cannot be a proposition"));
  // A formula's error quotes the formula: escaped too (and a C1 control, U+009B).
  error_field(with("\"F(vacuum & F mop) & G !dock\"", "\"F \\u009b2J \\u0007\""), &message);
  CHECK(message.find('\x07') == std::string::npos);
  CHECK(message.find("\xC2\x9B") == std::string::npos);
  // `tandem parse`: the message and the echoed line escaped, the caret under the column.
  std::istringstream in("\x1b]0;x\x07 & (\n");
  std::ostringstream out, err;
  CHECK(tandem::cli::run_parse_command({}, in, out, err) == 1);
  const std::string e = err.str();
  CHECK(e.find('\x1b') == std::string::npos);
  CHECK(e.find('\x07') == std::string::npos);
  const auto first = e.find('\n');
  REQUIRE(first != std::string::npos);
  const auto second = e.find('\n', first + 1);
  REQUIRE(second != std::string::npos);
  const std::string shown = e.substr(first + 1, second - first - 1);
  const std::string caret = e.substr(second + 1, e.find('\n', second + 1) - second - 1);
  INFO(e);
  CHECK(shown.rfind("\\x1b]0;x\\x07", 0) == 0);
  REQUIRE(caret.size() >= 1);
  CHECK(caret.back() == '^');
  CHECK(caret.size() <= shown.size() + 1);  // the caret stays on the shown line (or one past)
}

}  // namespace scenario_test
