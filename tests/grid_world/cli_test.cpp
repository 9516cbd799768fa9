// SPDX-License-Identifier: MIT
/// \file `tandem plan` and `tandem simulate` as the CLI contract says (called in-process).
///
/// This TU compiles Boost.JSON (header-only mode, through plan_command.hpp) for the whole
/// grid_world_tests program.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include "cli/demo_command.hpp"
#include "cli/dfa_command.hpp"
#include "cli/output_file.hpp"
#include "cli/plan_command.hpp"
#include "grid_world/trace_checker.hpp"

namespace cli_test {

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

namespace {

/// A small scenario file in a fresh folder.
std::filesystem::path scenario_file(const std::string& folder, const std::string& json) {
  const auto dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.json") << json;
  return dir / "s.json";
}

const char* two_rooms = R"({
    "map": {"width": 12, "height": 6, "rows": [
      "............", ".....@......", ".....@......", ".....@......",
      "............", "............"]},
    "regions": {"room1": [[0, 0, 2, 2]], "room3": [[9, 0, 11, 2]], "desk_a": [[10, 5, 11, 5]]},
    "tasks": {"vacuum": {"region": "room3", "duration": 2}},
    "robots": [{"name": "r1", "start": [0, 5]}, {"name": "r2", "start": [6, 4]}],
    "human": {"name": "human", "start": [7, 3], "speed": 0.5},
    "task": "F(vacuum & F desk_a) & G !room1",
    "preference": "!vacuum"
  })";

}  // namespace

TEST_CASE("CLI: no file lost: an output never names an input, is written whole, says why",
          "[grid_world][cli][files]") {
  using tandem::cli::run_simulate_command;
  const auto scenario = scenario_file("tandem_cli_files", two_rooms);
  const auto dir = scenario.parent_path();
  const std::string before = slurp(scenario);
  // The pre-stop check of the project runs exactly this: the scenario must survive.
  CHECK_THROWS_WITH(
      run(run_simulate_command, {"--scenario", scenario.string(), "--trace", scenario.string()}),
      Catch::Contains("would write over an input"));
  CHECK(slurp(scenario) == before);
  // Another spelling of the same file, and two outputs on one file.
  CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", scenario.string(), "--svg",
                                               (dir / "." / "s.json").string()}),
                    Catch::Contains("input"));
  CHECK_THROWS_WITH(
      run(run_simulate_command, {"--scenario", scenario.string(), "--svg", (dir / "x").string(),
                                 "--html", (dir / "x").string()}),
      Catch::Contains("name the same file"));
  CHECK_THROWS_WITH(
      run(run_simulate_command, {"--scenario", scenario.string(), "--trace", dir.string()}),
      Catch::Contains("is a directory"));
  CHECK(slurp(scenario) == before);
  // A directory as the scenario says so.
  CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", dir.string()}),
                    Catch::Contains("is a directory, not a scenario file"));
  // A folder that does not exist: the reason from the system, nothing left behind.
  CHECK_THROWS_WITH(
      run(run_simulate_command,
          {"--scenario", scenario.string(), "--trace", (dir / "absent" / "t.json").string()}),
      Catch::Contains("cannot write") && Catch::Contains("No such file or directory"));
  // Written whole: no temporary file is left beside the output.
  const Run ok = run(run_simulate_command,
                     {"--scenario", scenario.string(), "--trace", (dir / "t.json").string()});
  REQUIRE(ok.status == 0);
  CHECK(boost::json::parse(slurp(dir / "t.json")).as_object().at("satisfied").as_bool());
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  }
  CHECK(files == 2);
  // The writer itself.
  tandem::cli::write_file_atomically(dir / "w.txt", "one");
  tandem::cli::write_file_atomically(dir / "w.txt", "two");
  CHECK(slurp(dir / "w.txt") == "two");
  CHECK_THROWS_WITH(tandem::cli::write_file_atomically(dir, "x"),
                    Catch::Contains("it is a directory"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("CLI: an output folder with files the tool did not write is refused unless forced",
          "[grid_world][cli][files]") {
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / "tandem_cli_folder";
  fs::remove_all(dir);
  {
    tandem::cli::OutputFolder f(dir, false, "demo");  // created
    f.write("trace.json", "{}");
  }
  {
    tandem::cli::OutputFolder again(dir, false, "demo");  // only its own files: fine
    again.write("trace.json", "{}\n");
  }
  std::ofstream(dir / "notes.txt") << "mine";
  CHECK_THROWS_WITH(tandem::cli::OutputFolder(dir, false, "demo"),
                    Catch::Contains("notes.txt") && Catch::Contains("--force"));
  tandem::cli::OutputFolder forced(dir, true, "demo");
  forced.write("plan.json", "{}");
  CHECK(slurp(dir / "notes.txt") == "mine");
  std::ofstream(dir / "plain") << "x";
  CHECK_THROWS_AS(tandem::cli::OutputFolder(dir / "plain", false, "demo"), tandem::cli::UsageError);
  fs::remove_all(dir);
}

TEST_CASE("CLI: plan refuses extra arguments; plan and simulate count distance alike",
          "[grid_world][cli]") {
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  const auto scenario = scenario_file("tandem_cli_distance", two_rooms);
  CHECK_THROWS_WITH(run(run_plan_command, {"--scenario", scenario.string(), "extra"}),
                    Catch::Contains("unexpected argument 'extra'"));
  CHECK_THROWS_AS(run(run_simulate_command, {"extra", "--scenario", scenario.string()}),
                  tandem::cli::UsageError);
  for (const char* planner : {"anytime", "greedy", "optimal", "random"}) {
    INFO(planner);
    // --budget 10: the anytime search ends by its own count, not by a loaded machine's clock.
    const Run p = run(run_plan_command,
                      {"--scenario", scenario.string(), "--planner", planner, "--budget", "10"});
    REQUIRE(p.status == 0);
    const auto plan = boost::json::parse(p.out).as_object();
    // distance: the robots' cells only (the human vacuums, and walks, by the preference).
    double robots = 0, all = 0;
    for (const auto& st : plan.at("steps").as_array()) {
      CHECK(st.as_object().contains("after"));
      for (const auto& a : st.at("assignments").as_array()) {
        const double t = a.at("travel").to_number<double>();
        all += t;
        if (a.at("agent").as_string() != "human") robots += t;
      }
    }
    CHECK(plan.at("distance").to_number<double>() == robots);
    CHECK(plan.at("travel").to_number<double>() == all);
    CHECK(all > robots);
    const Run s = run(run_simulate_command, {"--scenario", scenario.string(), "--planner", planner,
                                             "--budget", "10", "--quiet"});
    REQUIRE(s.status == 0);
    const auto trace = boost::json::parse(s.out).as_object();
    // The executed distance counts the robots' moves (the human's are not in it) and the
    // executed makespan is reported beside the planned one.
    CHECK(trace.at("planned_makespan").to_number<double>() ==
          plan.at("makespan").to_number<double>());
    CHECK_THAT(s.err, Catch::Contains("(planned "));
  }
  std::filesystem::remove_all(scenario.parent_path());
}

TEST_CASE("CLI: delays, budgets and the planner to try say what they mean",
          "[grid_world][cli][budget]") {
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  const auto scenario = scenario_file("tandem_cli_delays", two_rooms);
  const auto dir = scenario.parent_path();
  // Delays: the run still satisfies the task; its trace passes the checker.
  const Run d = run(run_simulate_command, {"--scenario", scenario.string(), "--delays", "0.2:3",
                                           "--seed", "4", "--trace", (dir / "t.json").string()});
  INFO(d.err);
  REQUIRE(d.status == 0);
  CHECK_THAT(d.err, Catch::Contains("delays"));
  CHECK(tandem::testing::check_trace(boost::json::parse(slurp(dir / "t.json")), "human",
                                     {{"vacuum", {"room3", 2}}}) == "");
  for (const char* bad : {"0.2", "2:3", "0.1:0", "x:y"})
    CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", scenario.string(), "--delays", bad}),
                      Catch::Contains("--delays: expected P:K"));
  CHECK_THROWS_WITH(run(run_plan_command, {"--scenario", scenario.string(), "--budget", "0"}),
                    Catch::Contains("--budget must be"));
  // The automaton's state budget: the message names the option of this command.
  const auto big = scenario_file("tandem_cli_budget", R"({
    "map": {"width": 6, "height": 1, "rows": ["......"]},
    "regions": {"a": [[0,0,0,0]], "b": [[1,0,1,0]], "c": [[2,0,2,0]], "d": [[3,0,3,0]],
                "e": [[4,0,4,0]]},
    "robots": [{"name": "r1", "start": [5, 0]}],
    "task": "F a & F b & F c & F d & F e"})");
  CHECK_THROWS_WITH(run(run_plan_command, {"--scenario", big.string(), "--max-states", "10"}),
                    Catch::Contains("--max-states") && Catch::Contains("state budget"));
  CHECK(run(run_plan_command, {"--scenario", big.string(), "--max-states", "64"}).status == 0);
  // A planner that finds no plan where another does says which to try.
  const auto dead = scenario_file("tandem_cli_dead_end", R"json({
    "map": {"width": 12, "height": 1, "rows": ["............"]},
    "regions": {"c": [[2,0,2,0]], "d": [[5,0,5,0]]},
    "robots": [{"name": "r0", "start": [1, 0]}, {"name": "r1", "start": [11, 0]}],
    "task": "F c & F d & G(c -> G c)"})json");
  const Run g = run(run_plan_command, {"--scenario", dead.string(), "--planner", "greedy"});
  CHECK(g.status == 1);
  CHECK_THAT(g.err, Catch::Contains("dead end") && Catch::Contains("--planner anytime finds one"));
  CHECK(run(run_plan_command, {"--scenario", dead.string()}).status == 0);
  for (const auto& f : {big, dead}) std::filesystem::remove_all(f.parent_path());
  std::filesystem::remove_all(dir);
}

TEST_CASE("CLI: progress lines go to a terminal, or where asked; --quiet silences them",
          "[grid_world][cli][progress]") {
  std::ostringstream err;
  const tandem::cli::Args plain({}, {}, {"quiet"});
  const tandem::cli::Args quiet({"--quiet"}, {}, {"quiet"});
  ::unsetenv("TANDEM_PROGRESS");
  CHECK(tandem::cli::progress_stream(plain, err) == nullptr);  // not a terminal
  ::setenv("TANDEM_PROGRESS", "always", 1);
  CHECK(tandem::cli::progress_stream(plain, err) == &err);
  CHECK(tandem::cli::progress_stream(quiet, err) == nullptr);
  ::unsetenv("TANDEM_PROGRESS");
  tandem::cli::ProgressClock none(nullptr);
  CHECK_FALSE(none.due());
  tandem::cli::ProgressClock clock(&err);
  CHECK_FALSE(clock.due());  // nothing in the first second
}

namespace {

/// `F a0 & F a1 & ... & F a(n-1)` over one-cell regions of an n x 2 map, one robot.
std::string visits_scenario(int n) {
  std::string regions, task, row(static_cast<std::size_t>(n), '.');
  for (int i = 0; i < n; ++i) {
    const std::string k = std::to_string(i);
    regions += (i == 0 ? "" : ", ") + std::string("\"a") + k + "\": [[" + k + ",0," + k + ",0]]";
    task += (i == 0 ? "" : " & ") + std::string("F a") + k;
  }
  return R"({"map": {"width": )" + std::to_string(n) + R"(, "height": 2, "rows": [")" + row +
         R"(", ")" + row + R"("]}, "regions": {)" + regions +
         R"(}, "robots": [{"name": "r1", "start": [0, 1]}], "task": ")" + task + R"("})";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("CLI: every long command reports progress the same way; --quiet silences it",
          "[grid_world][cli][progress]") {
  using tandem::cli::run_dfa_command;
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  const auto scenario = scenario_file("tandem_cli_progress", visits_scenario(12));
  std::string visits;
  for (int i = 0; i < 12; ++i) visits += (i == 0 ? "F p" : " & F p") + std::to_string(i);
  // As a log would have them: TANDEM_PROGRESS=always, from the first check on.
  ::setenv("TANDEM_PROGRESS", "always", 1);
  ::setenv("TANDEM_PROGRESS_AFTER", "0", 1);
  const Run d = run(run_dfa_command, {"--to", "stats", visits});
  CHECK_THAT(d.out, Catch::StartsWith("states: 4096 "));
  CHECK_THAT(d.err, Catch::StartsWith("dfa: ") && Catch::Contains(" states") &&
                        Catch::Contains("diagram nodes") && Catch::EndsWith(" s\n"));
  CHECK(d.err.find("\r") == std::string::npos);  // lines, not a terminal's line in place
  CHECK(d.err.find(" 0 MiB") == std::string::npos);
  CHECK(run(run_dfa_command, {"--to", "stats", "--quiet", visits}).err.empty());
  const Run p = run(run_plan_command, {"--scenario", scenario.string(), "--planner", "greedy"});
  REQUIRE(p.status == 0);
  CHECK_THAT(p.err, Catch::StartsWith("plan: the task's automaton: ") &&
                        Catch::Contains(" states") && Catch::Contains("diagram nodes"));
  const Run o = run(run_plan_command,
                    {"--scenario", scenario_file("tandem_cli_progress2", two_rooms).string(),
                     "--planner", "optimal"});
  REQUIRE(o.status == 0);
  CHECK_THAT(o.err, Catch::Contains("plan: optimal search: "));
  const Run s = run(run_simulate_command, {"--scenario", scenario.string(), "--planner", "greedy"});
  REQUIRE(s.status == 0);
  CHECK_THAT(s.err, Catch::StartsWith("simulate: the task's automaton: "));
  // The run's own line, from the first step with TANDEM_PROGRESS_AFTER=0 (it waited a
  // second whatever the variable said).
  CHECK_THAT(s.err, Catch::Contains("\nsimulate: step 0, 0/") &&
                        Catch::Contains(" plan steps done, 0 replans, "));
  // --quiet: only the run's summary line.
  const Run sq = run(run_simulate_command,
                     {"--scenario", scenario.string(), "--planner", "greedy", "--quiet"});
  REQUIRE(sq.status == 0);
  CHECK_THAT(sq.err, Catch::StartsWith("simulate: satisfied"));
  CHECK(count(sq.err, "\n") == 1);
  CHECK(sq.err.find("simulate: step") == std::string::npos);
  CHECK(run(run_plan_command, {"--scenario", scenario.string(), "--planner", "greedy", "--quiet"})
            .err.empty());
  // TANDEM_PROGRESS=never: nothing either.
  ::setenv("TANDEM_PROGRESS", "never", 1);
  CHECK(run(run_dfa_command, {"--to", "stats", visits}).err.empty());
  ::unsetenv("TANDEM_PROGRESS");
  ::unsetenv("TANDEM_PROGRESS_AFTER");
  // Not a terminal, not asked: nothing.
  CHECK(run(run_dfa_command, {"--to", "stats", visits}).err.empty());
  std::filesystem::remove_all(scenario.parent_path());
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / "tandem_cli_progress2");
}

TEST_CASE("CLI: a budget message names the budget once and the option of the command run",
          "[grid_world][cli][budget]") {
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  // "Visit 30 places": far more states than the budget given.
  const auto scenario = scenario_file("tandem_cli_budget30", visits_scenario(30));
  for (const auto command : {run_plan_command, run_simulate_command}) {
    std::string message;
    try {
      run(command, {"--scenario", scenario.string(), "--max-states", "1000", "--quiet"});
    } catch (const tandem::Error& e) {
      message = e.what();
    }
    INFO(message);
    CHECK(count(message, "budget ran out") == 1);
    CHECK_THAT(message, Catch::StartsWith("the task's automaton: the state budget ran out") &&
                            Catch::Contains("raise it with --max-states N (now 1000)"));
    CHECK(message.find("max_states") == std::string::npos);  // DfaOptions' name, not an option
    CHECK(message.find("DfaOptions") == std::string::npos);
  }
  std::filesystem::remove_all(scenario.parent_path());
}

TEST_CASE("CLI: an input under another name, a read-only folder, a folder of someone else's",
          "[grid_world][cli][files]") {
  namespace fs = std::filesystem;
  using tandem::cli::run_plan_command;
  using tandem::cli::run_simulate_command;
  const auto scenario = scenario_file("tandem_cli_names", two_rooms);
  const auto dir = scenario.parent_path();
  const std::string before = slurp(scenario);
  // ./s.json from the scenario's folder, and a symbolic link to it.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", "s.json", "--trace", "./s.json"}),
                    Catch::Contains("would write over an input"));
  fs::current_path(cwd);
  fs::create_symlink(scenario, dir / "link.json");
  CHECK_THROWS_WITH(run(run_simulate_command,
                        {"--scenario", scenario.string(), "--trace", (dir / "link.json").string()}),
                    Catch::Contains("would write over an input"));
  CHECK_THROWS_WITH(run(run_simulate_command,
                        {"--scenario", (dir / "link.json").string(), "--html", scenario.string()}),
                    Catch::Contains("would write over an input"));
  CHECK(slurp(scenario) == before);
  CHECK(fs::is_symlink(dir / "link.json"));
  // A directory as --scenario says it is one, for plan as for simulate.
  CHECK_THROWS_WITH(run(run_plan_command, {"--scenario", dir.string()}),
                    Catch::Contains("is a directory, not a scenario file"));
  // A read-only folder: the system's reason, and nothing written.
  const auto locked = dir / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() == 0) {
    WARN(
        "running as root: a read-only folder is writable, the Permission denied check is "
        "skipped");
  } else {
    CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", scenario.string(), "--trace",
                                                 (locked / "t.json").string(), "--quiet"}),
                      Catch::Contains("cannot write " + (locked / "t.json").string()) &&
                          Catch::Contains("Permission denied"));
    CHECK(fs::is_empty(locked));
  }
  fs::permissions(locked, fs::perms::owner_all);
  // tandem demo --out into a folder with a file the tool did not write: refused before any
  // work, the file untouched, nothing written; the message says how to go on.
  const auto out = dir / "demo";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  ::unsetenv("TANDEM_LLM_URL");  // offline: this build has no HTTP client
  CHECK_THROWS_WITH(run(tandem::cli::run_demo_command, {"--out", out.string(), "--quiet"}),
                    Catch::Contains("notes.txt") && Catch::Contains("--force"));
  CHECK(slurp(out / "notes.txt") == "mine");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++files;
  CHECK(files == 1);
  fs::remove_all(dir);
}

TEST_CASE("CLI: demo --out with --force keeps the stranger's file; errors name the reason",
          "[grid_world][cli][files]") {
  namespace fs = std::filesystem;
  using tandem::cli::run_demo_command;
  using tandem::cli::run_simulate_command;
  const auto scenario = scenario_file("tandem_cli_force", two_rooms);
  const auto dir = scenario.parent_path();
  ::unsetenv("TANDEM_LLM_URL");  // offline: this build has no HTTP client
  // A folder with a file the tool did not write: refused without --force (the test above),
  // written with it, the stranger's file untouched, every output whole.
  const auto out = dir / "demo";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  const Run forced = run(run_demo_command, {"--out", out.string(), "--quiet", "--force"});
  REQUIRE(forced.status == 0);
  CHECK(slurp(out / "notes.txt") == "mine");
  CHECK(boost::json::parse(slurp(out / "trace.json")).as_object().at("satisfied").as_bool());
  CHECK(fs::exists(out / "scenario.json"));
  CHECK(fs::exists(out / "plan.json"));
  for (const auto& e : fs::directory_iterator(out))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  // Forcing once does not adopt the file: the next run without --force is refused again.
  CHECK_THROWS_WITH(run(run_demo_command, {"--out", out.string(), "--quiet"}),
                    Catch::Contains("notes.txt") && Catch::Contains("--force"));
  // A reason root meets too (Permission denied needs a user): a path through a regular
  // file, "Not a directory", for an output file, an output folder and an input.
  const fs::path through = scenario / "t.json";
  CHECK_THROWS_WITH(
      run(run_simulate_command, {"--scenario", scenario.string(), "--trace", through.string()}),
      Catch::Contains("cannot write " + through.string()) && Catch::Contains("Not a directory"));
  CHECK_THROWS_WITH(tandem::cli::write_file_atomically(through, "x"),
                    Catch::Contains("cannot write") && Catch::Contains("Not a directory"));
  CHECK_THROWS_WITH(run(run_demo_command, {"--out", (scenario / "out").string(), "--quiet"}),
                    Catch::Contains("Not a directory"));
  CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", through.string()}),
                    Catch::Contains("cannot open the scenario file: Not a directory"));
  CHECK_THROWS_WITH(run(run_simulate_command, {"--scenario", (dir / "absent.json").string()}),
                    Catch::Contains("cannot open the scenario file: No such file or directory"));
  CHECK(fs::is_regular_file(scenario));
  fs::remove_all(dir);
}

}  // namespace cli_test
