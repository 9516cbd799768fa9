// SPDX-License-Identifier: MIT
/// \file `tandem plan` and `tandem simulate` as the CLI contract says (called in-process).
///
/// This TU compiles Boost.JSON (header-only mode, through plan_command.hpp) for the whole
/// grid_world_tests program.

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include "cli/plan_command.hpp"
#include "grid_world/trace_checker.hpp"

namespace {

struct Run {
  int status = 0;
  std::string out, err;
};

Run run(int (*command)(const std::vector<std::string>&, std::istream&, std::ostream&,
                       std::ostream&),
        const std::vector<std::string>& args) {
  std::istringstream in;
  std::ostringstream out, err;
  Run r;
  r.status = command(args, in, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("CLI: plan and simulate a scenario, trace checked by the independent checker",
          "[grid_world][cli]") {
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  const auto dir = std::filesystem::temp_directory_path() / "tandem_grid_cli_test";
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "s.json";
  std::ofstream(scenario) << R"({
    "map": {"width": 12, "height": 8, "rows": [
      "............", ".....@......", ".....@......", ".....@......",
      "............", "..@@@@......", "............", "............"]},
    "regions": {"room1": [[0, 0, 3, 3]], "room3": [[8, 0, 11, 3]], "desk_a": [[10, 7, 11, 7]]},
    "tasks": {"vacuum": {"region": "room3", "duration": 3}, "mop": {"region": "room3", "duration": 2}},
    "robots": [{"name": "r1", "start": [0, 7]}, {"name": "r2", "start": [6, 6]}],
    "human": {"name": "human", "start": [7, 4]},
    "task": "F(vacuum & F mop) & F desk_a & G !room1",
    "preference": "!mop"
  })";
  for (const std::string planner : {"greedy", "optimal", "random"}) {
    INFO(planner);
    const Run p = run(run_plan_command, {"--scenario", scenario.string(), "--planner", planner});
    INFO(p.err);
    REQUIRE(p.status == 0);
    const auto plan = boost::json::parse(p.out).as_object();
    CHECK(plan.at("makespan").is_number());
    CHECK(plan.at("distance").is_number());
    // Every task and the desk become true at some step (joint steps may share a time).
    std::set<std::string> made_true;
    for (const auto& step : plan.at("steps").as_array())
      for (const auto& p_true : step.at("true").as_array())
        made_true.insert(std::string(p_true.as_string()));
    CHECK(made_true.count("vacuum") == 1);
    CHECK(made_true.count("mop") == 1);
    CHECK(made_true.count("desk_a") == 1);
    const auto trace_file = dir / ("trace-" + planner + ".json");
    const Run s =
        run(run_simulate_command, {"--scenario", scenario.string(), "--planner", planner, "--trace",
                                   trace_file.string(), "--svg", (dir / "run.svg").string(),
                                   "--html", (dir / "run.html").string(), "--seed", "7"});
    INFO(s.err);
    REQUIRE(s.status == 0);
    const boost::json::value trace = boost::json::parse(slurp(trace_file));
    std::map<std::string, tandem::testing::TaskInfo> tasks = {{"vacuum", {"room3", 3}},
                                                              {"mop", {"room3", 2}}};
    CHECK(tandem::testing::check_trace(trace, "human", tasks) == "");
    CHECK(trace.as_object().at("agents").as_array().size() == 3);
    CHECK(slurp(dir / "run.svg").rfind("<svg", 0) == 0);
    CHECK_THAT(slurp(dir / "run.html"), Catch::Contains("<canvas"));
    // The preference: the human mops.
    bool human_mopped = false;
    for (const auto& st : trace.as_object().at("steps").as_array())
      for (const auto& e : st.as_object().at("events").as_array())
        human_mopped = human_mopped || e.as_string() == "human finished mop";
    CHECK(human_mopped);
  }
  // Without --trace the trace goes to standard output.
  const Run s = run(run_simulate_command, {"--scenario", scenario.string()});
  REQUIRE(s.status == 0);
  CHECK(boost::json::parse(s.out).as_object().at("satisfied").as_bool());
  std::filesystem::remove_all(dir);
}

TEST_CASE("CLI: no plan says why and writes no trace; usage errors", "[grid_world][cli]") {
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  const auto dir = std::filesystem::temp_directory_path() / "tandem_grid_cli_test2";
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "s.json";
  std::ofstream(scenario)
      << R"({"map": {"width": 5, "height": 3, "rows": [".....", "..@@@", "..@.@"]},
    "regions": {"vault": [[3, 2, 3, 2]], "door": [[0, 0, 0, 0]]},
    "robots": [{"name": "r1", "start": [1, 1]}], "task": "F door & F vault"})";
  const auto trace = dir / "t.json";
  const Run s =
      run(run_simulate_command, {"--scenario", scenario.string(), "--trace", trace.string()});
  CHECK(s.status == 1);
  CHECK_THAT(s.err, Catch::Contains("no plan") && Catch::Contains("vault"));
  CHECK_FALSE(std::filesystem::exists(trace));
  CHECK(run(run_plan_command, {"--scenario", scenario.string()}).status == 1);
  CHECK(run(run_plan_command, {"--help"}).status == 0);
  CHECK_THAT(run(run_simulate_command, {"--help"}).out, Catch::Contains("--html"));
  CHECK_THROWS_AS(run(run_plan_command, {}), tandem::cli::UsageError);
  CHECK_THROWS_AS(run(run_plan_command, {"--scenario", scenario.string(), "--planner", "fast"}),
                  tandem::cli::UsageError);
  CHECK_THROWS_AS(run(run_plan_command, {"--scenario", (dir / "absent.json").string()}),
                  tandem::grid::ScenarioError);
  std::filesystem::remove_all(dir);
}
