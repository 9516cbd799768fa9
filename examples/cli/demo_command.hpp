// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem demo`: the paper's cleanup scenario end to end (sentences, formulas, DFA,
/// allocation, simulated run with a second command mid-run, result, HTML report).
///
/// `demo [--out DIR] [--force] [--llm URL] [--model NAME] [--seed N] [--robots N]
/// [--planner NAME] [--budget S] [--quiet]`
///
/// The stages, each in its own header: the scenario and the person's sentences
/// (demo_scenario.hpp) are translated for real (the offline translator, or a model server with
/// `--llm`): the task, the preference (the human cleans rooms 1 and 2), and, when the run has
/// half the tasks done, a second command conjoined on the fly (`Mission::conjoin`) at the DFA
/// state the run reached (demo_run.hpp: the executor replans from where everyone stands and
/// the team goes on, in the same run). The tool's default planner (anytime) plans; the same
/// run is repeated with the random planner (a few seeds) for the saving. What it found is one
/// value, `DemoReport`, rendered as text and as `report.html` (demo_report.hpp). Writes
/// `report.html` (self-contained), `trace.json` (CLI.md), `run.html` (the animation),
/// `run.svg`, `task.dot`, `task.hoa`, `task-events.dot` and `task.svg` (with Graphviz, run
/// without a shell), `plan.json`, each whole or not at all; a folder holding files the demo did
/// not write (it lists its own in `.tandem-files`) is refused unless `--force`.

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <boost/json.hpp>

#include <tandem/automata/dot.hpp>
#include <tandem/automata/hoa.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/offline_translator.hpp>
#include <tandem/nl/translator.hpp>

#include "args.hpp"
#include "demo_report.hpp"
#include "demo_run.hpp"
#include "demo_scenario.hpp"
#include "grid_world/tandem_grid/render.hpp"
#include "grid_world/tandem_grid/scenario.hpp"
#include "grid_world/tandem_grid/world.hpp"
#include "output_file.hpp"
#include "plan_command.hpp"
#include "run_program.hpp"
#include "translate_command.hpp"

namespace tandem::cli {

namespace demo_detail {

using TranslateFn =
    std::function<ltl::Formula(const std::string&, nl::TextKind, const std::vector<std::string>&)>;

/// Draws `dot_file` as SVG with Graphviz's `dot` at `dot` (no shell; a temporary file
/// renamed once whole by the folder); the SVG text, or empty when Graphviz fails.
inline std::string draw_with_graphviz(const std::filesystem::path& dot,
                                      const std::filesystem::path& dot_file,
                                      const std::filesystem::path& tmp) {
  const auto status = run_program(dot, {"-Tsvg", dot_file.string(), "-o", tmp.string()});
  std::string svg;
  if (status && *status == 0) {
    std::ifstream f(tmp, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    svg = s.str();
  }
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  return svg;
}

inline void usage(std::ostream& out) {
  out << "usage: tandem demo [--out DIR] [--force] [--llm URL] [--model NAME] [--seed N]\n"
         "                  [--robots N] [--planner NAME] [--budget SECONDS] [--quiet]\n\n"
         "The paper's cleanup scenario, end to end: a person's sentences are translated to a\n"
         "task and a preference, the task becomes a minimal DFA, the planner allocates the\n"
         "tasks to the robots and the human, and the team runs in a 100x100 office with\n"
         "collision avoidance. Half-way, a second command arrives and is conjoined on the\n"
         "fly; the run replans from where everyone stands and goes on without restarting. The\n"
         "executed makespan is shown against the planned one, and the same is done with the\n"
         "random planner for comparison. Writes report.html (self-contained), trace.json,\n"
         "run.html, run.svg, task.dot, task.hoa, task-events.dot and task.svg (with\n"
         "Graphviz), scenario.json, office.map, plan.json, each whole or not at all.\n\n"
         "  --out DIR      the folder to write to (default: tandem-demo); a folder holding\n"
         "                 files the demo did not write is refused\n"
         "  --force        write into such a folder anyway\n"
         "  --planner NAME anytime (default), greedy, optimal or random, as for tandem plan\n"
         "  --budget S     wall-clock budget of the anytime planner, in seconds (default 0.04)\n"
         "  --quiet        no progress lines on standard error\n"
         "  --llm URL      translate with an OpenAI-compatible server (default: the embedded\n"
         "                 offline translator; also $TANDEM_LLM_URL)\n"
         "  --model NAME   the model to ask for (default: $TANDEM_LLM_MODEL)\n"
         "  --seed N       seed of the motion layer and of the first random baseline (default 1)\n"
         "  --robots N     robots in the corridor, 1 to 6 (default 3)\n";
}

}  // namespace demo_detail

inline int run_demo_command(const std::vector<std::string>& argv, std::istream&, std::ostream& out,
                            std::ostream& err) {
  namespace dd = demo_detail;
  namespace fs = std::filesystem;
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  const Args args(argv, {"out", "llm", "model", "seed", "robots", "planner", "budget"},
                  {"force", "quiet"});
  if (args.flag("help")) {
    dd::usage(out);
    return 0;
  }
  if (!args.positional().empty())
    throw UsageError("unexpected argument '" + args.positional().front() + "'");
  const fs::path dir = args.value_or("out", "tandem-demo");
  const auto seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1LL << 40));
  const int robots = static_cast<int>(args.integer("robots", 3, 1, 6));
  plan_detail::PlannerChoice choice = plan_detail::planner_choice(args, err);
  choice.seed = seed;
  std::ostream* progress = choice.progress;
  std::optional<std::string> url = args.value("llm");
  if (!url)
    if (const char* env = std::getenv("TANDEM_LLM_URL"); env != nullptr && *env != '\0') url = env;
  if (url && (url->empty() || *url == "offline")) url.reset();
  std::string model = args.value_or("model", "");
  if (model.empty())
    if (const char* env = std::getenv("TANDEM_LLM_MODEL")) model = env;

  // The translator.
  dd::TranslateFn translate;
  std::string translator_name = "the offline translator";
  nl::OfflineTranslator offline;
#if defined(TANDEM_HAS_LLM_CLIENT)
  std::optional<llm_client::OpenAiClient> client;
  std::optional<nl::LlmTranslator<llm_client::OpenAiClient&>> llm;
#endif
  if (url) {
#if defined(TANDEM_HAS_LLM_CLIENT)
    const llm_client::ClientOptions options = llm_client_options(*url, model);
    client.emplace(options);
    llm.emplace(*client);
    translator_name = "the model at " + options.base_url;
    translate = [&](const std::string& text, nl::TextKind kind,
                    const std::vector<std::string>& vocabulary) {
      return llm->translate({text, kind, vocabulary});
    };
#else
    err << "error: this tandem was built without the HTTP client, so --llm (or TANDEM_LLM_URL) "
           "cannot be used; rebuild with the tandem_llm_client target linked\n";
    return 1;
#endif
  } else {
    translate = [&](const std::string& text, nl::TextKind kind,
                    const std::vector<std::string>& vocabulary) {
      return offline.translate({text, kind, vocabulary});
    };
  }

  // The folder: only one the tool wrote before (or an empty one) unless --force.
  OutputFolder folder(dir, args.flag("force"), "demo");
  // The scenario, written out so `tandem simulate --scenario DIR/scenario.json` replays it.
  folder.write("office.map", dd::office_map_text());
  const std::string scenario_text = boost::json::serialize(dd::scenario_json(robots));
  folder.write("scenario.json", scenario_text + "\n");
  const grid::Scenario sc =
      grid::parse_scenario(scenario_text, dir, (dir / "scenario.json").string());
  const grid::GridWorld world(sc);

  dd::DemoReport report;
  report.dir = dir;
  report.world = &world;
  report.width = sc.grid.width();
  report.height = sc.grid.height();
  report.robots = robots;
  report.translator = translator_name;
  report.command = dd::command_text;
  report.preference = dd::preference_text;
  report.second = dd::second_text;
  report.planner = choice.name;
  report.planner_title = choice.name == "anytime"
                             ? "the anytime planner (the default: greedy, improved by rollouts, "
                               "neighbourhood search and a bounded A* within " +
                                   dd::fmt(choice.budget * 1000) + " ms)"
                             : "the " + choice.name + " planner";

  if (progress != nullptr) *progress << "demo: translating with " << translator_name << "\n";
  const auto t_tr = Clock::now();
  report.task = translate(dd::command_text, nl::TextKind::command, sc.vocabulary());
  report.preference_formula =
      translate(dd::preference_text, nl::TextKind::preference, sc.task_names());
  report.translate_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_tr).count();

  const auto t_dfa = Clock::now();
  const automata::Dfa dfa = plan_detail::task_dfa(report.task, args, progress);
  report.dfa_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_dfa).count();
  report.states = dfa.num_states();
  report.initial = dfa.initial();
  for (std::size_t q = 0; q < dfa.num_states(); ++q) {
    report.edges += boost::out_degree(q, dfa.graph());
    if (dfa.accepting(q)) ++report.accepting;
  }
  {
    const auto& g = dfa.graph();
    for (auto [e, end] = boost::out_edges(dfa.initial(), g);
         e != end && report.initial_edges.size() < 8; ++e)
      report.initial_edges.push_back(std::to_string(boost::source(*e, g)) + " -> " +
                                     std::to_string(boost::target(*e, g)) + "  [" +
                                     automata::to_string(g[*e].guard, dfa.aps()) + "]");
  }
  const std::string task_text = ltl::to_string(report.task);
  {
    std::ostringstream dot, hoa;
    automata::write_dot(dot, dfa, task_text);
    automata::write_hoa(hoa, dfa, task_text);
    folder.write("task.dot", dot.str());
    folder.write("task.hoa", hoa.str());
  }
  report.events_dot = dd::event_dot(dfa, task_text);
  if (const auto dot = find_program("dot")) {
    folder.write("task-events.dot", report.events_dot);
    report.dfa_svg = dd::draw_with_graphviz(*dot, dir / "task-events.dot", dir / ".task.svg.tmp");
    if (!report.dfa_svg.empty()) {
      folder.write("task.svg", report.dfa_svg);
      if (auto p = report.dfa_svg.find("<svg"); p != std::string::npos)
        report.dfa_svg = report.dfa_svg.substr(p);  // inline in the page: no XML prolog
    }
  }

  dd::Setup su;
  su.scenario = &sc;
  su.world = &world;
  su.dfa = &dfa;
  su.task = report.task;
  su.preferences = plan::Preferences::from_formula(report.preference_formula);
  su.seed = seed;

  // The demo's run: the tool's default planner (anytime), or --planner.
  auto second_now = [&](std::size_t cut) {
    if (progress != nullptr) *progress << "demo: step " << cut << ": the second command arrives\n";
    const auto t = Clock::now();
    const ltl::Formula f = translate(dd::second_text, nl::TextKind::command, sc.vocabulary());
    report.second_ms = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    return f;
  };
  if (progress != nullptr) *progress << "demo: running the " << choice.name << " plan\n";
  report.episode = dd::run_episode(su, choice, second_now, progress);
  report.second_formula = *report.episode.second_formula;

  // The random baseline, on the same scenario and the same second command.
  const ltl::Formula extra = report.second_formula;
  auto same_second = [&](std::size_t) { return extra; };
  constexpr int baseline_runs = 3;
  if (progress != nullptr)
    *progress << "demo: running the random planner (" << baseline_runs << " seeds)\n";
  for (int k = 0; k < baseline_runs; ++k) {
    plan_detail::PlannerChoice r;
    r.name = "random";
    r.seed = seed + static_cast<std::uint64_t>(k);
    try {
      const dd::Episode rep = dd::run_episode(su, r, same_second, nullptr);
      report.random_makespan.push_back(static_cast<double>(rep.run.makespan));
      report.random_distance.push_back(static_cast<double>(rep.run.distance));
    } catch (const dd::DemoError& e) {
      err << "demo: random seed " << r.seed << ": " << e.what() << "\n";
    }
  }

  // The files.
  const dd::Episode& ep = report.episode;
  const std::string whole_task = ltl::to_string(report.task & extra);
  folder.write("trace.json", grid::trace_text(sc, ep.run, whole_task));
  const std::string animation = grid::render_html(sc, ep.run, whole_task);
  folder.write("run.html", animation);
  const std::string run_svg = grid::render_svg(sc, ep.run);
  folder.write("run.svg", run_svg);
  {
    boost::json::object pj;
    pj["task"] = task_text;
    pj["preference"] = ltl::to_string(report.preference_formula);
    pj["second_command"] = ltl::to_string(extra);
    pj["second_command_step"] = ep.cut;
    pj["planner"] = choice.name;
    pj["makespan"] = ep.run.makespan;
    pj["planned_makespan"] = plan_detail::number(ep.second.makespan);
    pj["first_planned_makespan"] = plan_detail::number(ep.first.makespan);
    pj["distance"] = ep.run.distance;
    if (!report.random_makespan.empty()) {
      pj["random_makespan_mean"] = dd::mean(report.random_makespan);
      pj["random_distance_mean"] = dd::mean(report.random_distance);
    }
    folder.write("plan.json", boost::json::serialize(pj) + "\n");
  }
  folder.write("report.html", dd::report_html(report, animation, run_svg));
  report.total_ms = std::chrono::duration<double, std::milli>(Clock::now() - began).count();
  dd::write_text(out, report);
  return 0;
}

}  // namespace tandem::cli
