// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem plan` and `tandem simulate`: plan a scenario, run it in the grid world.
///
/// `plan --scenario FILE [--planner greedy|optimal|random] [--seed N]` prints the plan as
/// JSON: the joint assignments in order, `makespan` and `distance`.
/// `simulate --scenario FILE [--planner ...] [--seed N] [--trace OUT.json] [--svg OUT.svg]
/// [--html OUT.html]` runs the plan with collision avoidance and writes the trace (CLI.md);
/// without `--trace` the trace goes to standard output. When no plan exists the tool says
/// why, writes no trace, and exits with 1.
///
/// This header compiles Boost.JSON in header-only mode (`<boost/json/src.hpp>`): the tool is
/// one translation unit, and a second inclusion by another command is a no-op.

#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <boost/json.hpp>
#include <boost/json/src.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/plan/planner.hpp>
#if __has_include(<tandem/nl/offline_translator.hpp>)
#include <tandem/nl/offline_translator.hpp>
#define TANDEM_CLI_PLAN_HAS_TRANSLATOR 1
#endif

#include "args.hpp"
#include "grid_world/tandem_grid/render.hpp"
#include "grid_world/tandem_grid/scenario.hpp"
#include "grid_world/tandem_grid/simulate.hpp"
#include "grid_world/tandem_grid/world.hpp"

namespace tandem::cli {

namespace plan_detail {

/// The scenario's task and preference as formulas (`command`/`preference_text` translated).
struct Mission {
  ltl::Formula task;
  std::optional<ltl::Formula> preference;
};

inline Mission mission_of(const grid::Scenario& s) {
  Mission m;
  if (s.task_formula) {
    m.task = *s.task_formula;
  } else {
#ifdef TANDEM_CLI_PLAN_HAS_TRANSLATOR
    m.task = nl::OfflineTranslator{}.translate(*s.command, nl::TextKind::command, s.vocabulary());
#else
    throw grid::ScenarioError(s.source, "command", "no translator is built into this tool");
#endif
  }
  if (s.preference_formula) {
    m.preference = *s.preference_formula;
  } else if (s.preference_text) {
#ifdef TANDEM_CLI_PLAN_HAS_TRANSLATOR
    m.preference = nl::OfflineTranslator{}.translate(*s.preference_text, nl::TextKind::preference,
                                                     s.task_names());
#else
    throw grid::ScenarioError(s.source, "preference_text", "no translator is built into this tool");
#endif
  }
  return m;
}

struct Planned {
  grid::Scenario scenario;
  std::unique_ptr<grid::GridWorld> world;
  std::optional<automata::Dfa> dfa;
  Mission mission;
  plan::Plan<grid::Cell> plan;
  std::string planner;
};

inline void usage_common(std::ostream& out) {
  out << "  --scenario FILE   the scenario JSON (CLI.md: map, regions, tasks, robots, human,\n"
         "                    task or command, preference or preference_text)\n"
         "  --planner NAME    greedy (default, the paper's Algorithm 1), optimal (least\n"
         "                    makespan, anytime within 10 s), random (the paper's baseline)\n"
         "  --seed N          seed of the random planner and of the motion layer (default 1)\n";
}

inline Planned make_plan(const Args& args, std::ostream& err) {
  const auto file = args.value("scenario");
  if (!file) throw UsageError("--scenario FILE is required");
  const std::string which = args.choice("planner", {"greedy", "optimal", "random"}, "greedy");
  const auto seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1LL << 62));
  Planned p{grid::load_scenario(*file), nullptr, std::nullopt, {}, {}, which};
  p.mission = mission_of(p.scenario);
  p.world = std::make_unique<grid::GridWorld>(p.scenario);
  p.dfa = automata::to_dfa(p.mission.task);
  plan::Preferences prefs;
  if (p.mission.preference) prefs = plan::Preferences::from_formula(*p.mission.preference);
  plan::Planner planner(*p.world);
  if (which == "greedy") {
    p.plan = planner.plan(*p.dfa, prefs, plan::Greedy{});
  } else if (which == "random") {
    plan::Random r;
    r.seed = seed;
    p.plan = planner.plan(*p.dfa, prefs, r);
  } else {
    p.plan = planner.plan(*p.dfa, prefs, plan::Optimal{});
    if (p.plan && !p.plan.proven_optimal)
      err << "plan: the optimal search ran out of budget; best plan found, lower bound "
          << p.plan.lower_bound << "\n";
  }
  return p;
}

/// Whole numbers as JSON integers (Boost.JSON writes every double as `4.6E1`).
inline boost::json::value number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15)
    return static_cast<std::int64_t>(v);
  return v;
}

inline boost::json::object plan_json(const Planned& p) {
  boost::json::object o;
  o["scenario"] = p.scenario.source;
  o["planner"] = p.planner;
  o["task"] = ltl::to_string(p.mission.task);
  if (p.mission.preference) o["preference"] = ltl::to_string(*p.mission.preference);
  boost::json::array steps;
  for (const auto& st : p.plan.steps) {
    boost::json::object s;
    s["time"] = number(st.time);
    boost::json::array props;
    for (const auto& x : st.props) props.push_back(boost::json::string(x));
    s["true"] = std::move(props);
    boost::json::array forbidden;
    for (const auto& x : st.forbidden) forbidden.push_back(boost::json::string(x));
    s["forbidden"] = std::move(forbidden);
    boost::json::array as;
    for (const auto& a : st.assignments)
      as.push_back(boost::json::object{{"agent", p.world->agent_name(a.agent)},
                                       {"proposition", a.proposition},
                                       {"place", boost::json::array{a.place.x, a.place.y}},
                                       {"depart", number(a.depart)},
                                       {"arrive", number(a.arrive)},
                                       {"finish", number(a.finish)},
                                       {"travel", number(a.travel)}});
    s["assignments"] = std::move(as);
    steps.push_back(std::move(s));
  }
  o["steps"] = std::move(steps);
  o["makespan"] = number(p.plan.makespan);
  o["distance"] = number(p.plan.travel);
  if (p.planner == "optimal") o["proven_optimal"] = p.plan.proven_optimal;
  return o;
}

inline std::string no_plan_reason(const plan::Plan<grid::Cell>& p) {
  if (p.failure.rfind("no plan", 0) == 0) return p.failure;
  return "no plan: " + (p.failure.empty() ? std::string("the planner found none") : p.failure);
}

inline bool write_file(const std::string& path, const std::string& text, std::ostream& err) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) {
    err << "error: cannot write " << path << "\n";
    return false;
  }
  return true;
}

}  // namespace plan_detail

inline int run_plan_command(const std::vector<std::string>& argv, std::istream&, std::ostream& out,
                            std::ostream& err) {
  const Args args(argv, {"scenario", "planner", "seed"});
  if (args.flag("help")) {
    out << "usage: tandem plan --scenario FILE [--planner greedy|optimal|random] [--seed N]\n\n"
           "Plans the scenario: which agent makes which proposition true, when. Prints the\n"
           "plan as JSON: the joint assignments in order, makespan (steps until the task is\n"
           "accomplished) and distance (cells moved by all agents, as the planner estimates).\n\n";
    plan_detail::usage_common(out);
    return 0;
  }
  const auto p = plan_detail::make_plan(args, err);
  if (!p.plan) {
    err << "error: " << plan_detail::no_plan_reason(p.plan) << "\n";
    return 1;
  }
  out << boost::json::serialize(plan_detail::plan_json(p)) << "\n";
  return 0;
}

inline int run_simulate_command(const std::vector<std::string>& argv, std::istream&,
                                std::ostream& out, std::ostream& err) {
  const Args args(argv, {"scenario", "planner", "seed", "trace", "svg", "html"});
  if (args.flag("help")) {
    out << "usage: tandem simulate --scenario FILE [--planner greedy|optimal|random] [--seed N]\n"
           "                       [--trace OUT.json] [--svg OUT.svg] [--html OUT.html]\n\n"
           "Plans the scenario and runs the plan in the grid world: robots follow their\n"
           "targets with collision avoidance (prioritized space-time planning), keep out of\n"
           "the regions the task forbids, the human works at its own speed, and a DFA monitor\n"
           "tracks the task. Writes the trace (CLI.md; to standard output without --trace),\n"
           "an SVG of the map, regions, paths and final places, and an HTML animation.\n"
           "Exit status 1 when there is no plan (nothing is written) or the run fails.\n\n";
    plan_detail::usage_common(out);
    out << "  --trace FILE      write the trace JSON there\n"
           "  --svg FILE        write an SVG picture of the run\n"
           "  --html FILE       write a self-contained HTML animation of the run\n";
    return 0;
  }
  const auto p = plan_detail::make_plan(args, err);
  if (!p.plan) {
    err << "error: " << plan_detail::no_plan_reason(p.plan) << "\n";
    return 1;
  }
  grid::SimulationOptions opts;
  opts.seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1LL << 62));
  opts.progress = &err;
  const grid::SimulationResult run = grid::simulate(*p.world, *p.dfa, p.plan, opts);
  const std::string task = ltl::to_string(p.mission.task);
  bool ok = true;
  const std::string trace = grid::trace_text(p.scenario, run, task);
  if (auto f = args.value("trace")) {
    ok = plan_detail::write_file(*f, trace, err) && ok;
  } else {
    out << trace;
  }
  if (auto f = args.value("svg"))
    ok = plan_detail::write_file(*f, grid::render_svg(p.scenario, run), err) && ok;
  if (auto f = args.value("html"))
    ok = plan_detail::write_file(*f, grid::render_html(p.scenario, run, task), err) && ok;
  err << "simulate: " << (run.satisfied ? "satisfied" : "NOT satisfied") << ", makespan "
      << run.makespan << ", distance " << run.distance << ", " << run.steps.size() << " steps, "
      << run.motion_plans << " motion plans, " << static_cast<long long>(run.milliseconds)
      << " ms\n";
  if (!run.satisfied) {
    err << "error: " << run.failure << "\n";
    return 1;
  }
  return ok ? 0 : 1;
}

}  // namespace tandem::cli
