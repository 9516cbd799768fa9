// SPDX-License-Identifier: MIT
/// \file `tandem explain`, and `tandem translate --scenario` / `--explain`: vocabularies
/// from scenarios (places, tasks in their regions, objects) and formulas read back.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <catch2/catch.hpp>

#include "grid_world/tandem_grid/vocabulary.hpp"
#include "llm_client/cli_commands.hpp"

namespace explain_cli_test {

using Catch::Matchers::Contains;

namespace {

using Run = tandem::testing::CommandRun;

Run explain(const std::vector<std::string>& args, const std::string& input = "") {
  return tandem::testing::run_explain(args, input);
}

Run translate(const std::vector<std::string>& args, const std::string& input = "") {
  return tandem::testing::run_translate(args, input);
}

const char* const house = R"({
  "map": {"width": 8, "height": 3, "rows": ["........", "........", "........"]},
  "regions": { "room1": [[0, 0, 1, 1]], "room2": [[2, 0, 3, 1]], "kitchen": [[4, 0, 5, 1]],
               "desk_a": [[7, 0, 7, 0]] },
  "objects": { "book": [[6, 2, 6, 2]] },
  "tasks":   { "vacuum_room1": { "region": "room1" }, "mop_room1": { "region": "room1" },
               "dishes": { "region": "kitchen", "duration": 3 }, "vacuum": { "region": "room2" } },
  "robots":  [ { "start": [0, 2] } ],
  "task": "F vacuum_room1"
})";

/// `house` written to a file of its own (removed when the test ends).
struct ScenarioFile {
  std::filesystem::path path;
  ScenarioFile() {
    path = std::filesystem::temp_directory_path() /
           ("tandem_explain_cli_" + std::to_string(::getpid()) + ".json");
    std::ofstream(path) << house;
  }
  ~ScenarioFile() { std::filesystem::remove(path); }
};

}  // namespace

TEST_CASE("scenario_vocabulary: regions are places, objects objects, tasks done in their region",
          "[cli][vocabulary]") {
  const auto v = tandem::grid::scenario_vocabulary(tandem::grid::parse_scenario(house));
  using tandem::nl::EntryKind;
  CHECK(v.names() == std::vector<std::string>{"room1", "room2", "kitchen", "desk_a", "book",
                                              "vacuum_room1", "mop_room1", "dishes", "vacuum"});
  CHECK(v.find("room1")->kind == EntryKind::place);
  CHECK(v.find("book")->kind == EntryKind::object);
  const auto* mop = v.find("mop_room1");
  REQUIRE(mop != nullptr);
  CHECK(mop->kind == EntryKind::task);
  CHECK(mop->verb == "mop");
  CHECK(mop->place == "room1");
  // A task named by its verb alone is done in its region: "vacuum room 2".
  const auto* vacuum = v.find("vacuum");
  CHECK(vacuum->kind == EntryKind::task);
  CHECK(vacuum->verb == "vacuum");
  CHECK(vacuum->place == "room2");
  // A task named by its thing keeps it, and no place.
  const auto* dishes = v.find("dishes");
  CHECK(dishes->kind == EntryKind::task);
  CHECK(dishes->thing == "dishes");
  CHECK(dishes->place.empty());
}

TEST_CASE("explain: formulas in the vocabulary's words, one line each", "[cli][explain]") {
  const Run r = explain({"--vocabulary", "room1,kitchen,vacuum_room1,mop_room1",
                         "(!mop_room1 U vacuum_room1) & F mop_room1 & G !kitchen"});
  CHECK(r.status == 0);
  CHECK(r.out == "vacuum room 1 before you mop room 1; never enter the kitchen\n");
  CHECK(r.err.empty());
  const Run p = explain(
      {"--kind", "preference", "--vocabulary", "dishes,water_plants", "!water_plants & dishes"});
  CHECK(p.out == "I'll water the plants myself; you do the dishes\n");
}

TEST_CASE("explain: standard input keeps lines aligned; a bad formula says where",
          "[cli][explain]") {
  const Run r = explain({"--vocabulary", "a,b"}, "F a\nF(a &\n\nG !c\nG !b\n");
  CHECK(r.status == 1);
  CHECK(r.out == "go to a\n\n\n\nnever enter b\n");
  CHECK_THAT(r.err,
             Contains("error: 2:") && Contains("F(a &") && Contains("error: 4:") && Contains("c"));
}

TEST_CASE("explain: --strict refuses a literal reading", "[cli][explain]") {
  const Run loose = explain({"--vocabulary", "a", "X[!] a"});
  CHECK(loose.status == 0);
  CHECK(loose.out == "there is a next step, and at it you are in a\n");
  const Run strict = explain({"--vocabulary", "a", "--strict", "X[!] a"});
  CHECK(strict.status == 1);
  CHECK(strict.out.empty());
  CHECK_THAT(strict.err, Contains("no construction reads all of it"));
}

TEST_CASE("explain and translate: --scenario gives the vocabulary", "[cli][explain][scenario]") {
  const ScenarioFile file;
  const Run r = explain({"--scenario", file.path.string(), "F(book & F desk_a) & F vacuum"});
  CHECK(r.status == 0);
  CHECK(r.out == "take the book to desk A; vacuum room 2\n");
  const Run t = translate({"--scenario", file.path.string(), "go to room 1, then the kitchen"});
  CHECK(t.status == 0);
  CHECK(t.out == "F(room1 & F kitchen)\n");
  const Run bad = translate({"--scenario", file.path.string(), "go to the garage"});
  CHECK(bad.status == 1);
  CHECK_THAT(bad.err, Contains("garage"));
  const Run missing = translate({"--scenario", "/nonexistent/s.json", "go to room 1"});
  CHECK(missing.status == 1);
  CHECK_THAT(missing.err, Contains("error: /nonexistent/s.json") && Contains("cannot open"));
  CHECK_THROWS_AS(translate({"--scenario", file.path.string(), "--vocabulary", "a", "x"}),
                  tandem::cli::UsageError);
}

TEST_CASE("translate --explain: each formula read back on standard error", "[cli][explain]") {
  const Run r = translate({"--vocabulary", "room1,room2", "--explain"},
                          "go to room 1, then room 2\ngo to the garage\n");
  CHECK(r.status == 1);
  CHECK(r.out == "F(room1 & F room2)\n\n");
  CHECK_THAT(r.err, Contains("explain: 1: go to room 1, then go to room 2\n") &&
                        Contains("error: 2: cannot translate"));
  const Run one = translate({"--vocabulary", "room1,room2", "--explain", "never enter room 2"});
  CHECK(one.out == "G !room2\n");
  CHECK_THAT(one.err, Contains("explain: never enter room 2\n"));
}

TEST_CASE("translate --explain: the other reading of an ambiguous sentence, and its rules",
          "[cli][explain]") {
  // The demo's sentence: "before" is read as an order, and also as a sequence.
  const Run r = translate({"--vocabulary", "room1,kitchen,vacuum_room1,mop_room1", "--explain",
                           "Vacuum room 1 before you mop it."});
  CHECK(r.status == 0);
  CHECK(r.out == "F mop_room1 & F vacuum_room1 & (!mop_room1 U vacuum_room1)\n");
  CHECK_THAT(r.err, Contains("explain: vacuum room 1 before you mop room 1\n") &&
                        Contains("explain: other reading: F(vacuum_room1 & F mop_room1): vacuum "
                                 "room 1, then mop room 1\n") &&
                        Contains("explain: rule verb-pronoun reads \"mop it\" (column 26)\n"));
}

}  // namespace explain_cli_test
