// SPDX-License-Identifier: MIT
#pragma once
/// \file What the demo found, as one value (`DemoReport`), and its two renderings: the text the
/// tool prints and the self-contained `report.html`. The HTML is a template with escaped
/// slots (html_template.hpp): sentences, formulas and names only ever go in escaped.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <tandem/automata/dfa.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>

#include "demo_run.hpp"
#include "grid_world/tandem_grid/render.hpp"
#include "grid_world/tandem_grid/world.hpp"
#include "grid_world/tandem_grid/xml_text.hpp"
#include "html_template.hpp"

namespace tandem::cli::demo_detail {

inline std::string fmt(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(v == std::floor(v) ? 0 : 1) << v;
  return s.str();
}

/// Everything the demo shows, gathered as it runs; rendered once it is done.
struct DemoReport {
  std::filesystem::path dir;               ///< where the files were written
  const grid::GridWorld* world = nullptr;  ///< names of the agents in the plan tables
  int width = 0, height = 0, robots = 0;
  std::string translator;                   ///< "the offline translator", "the model at URL"
  std::string command, preference, second;  ///< the person's sentences
  ltl::Formula task, preference_formula, second_formula;
  double translate_ms = 0, second_ms = 0, dfa_ms = 0, total_ms = 0;
  std::size_t states = 0, edges = 0, accepting = 0, initial = 0;
  std::vector<std::string> initial_edges;  ///< "q -> q'  [guard]", at most 8
  std::string events_dot;                  ///< the DFA's picture, as DOT
  std::string dfa_svg;                     ///< the picture drawn by Graphviz; empty without it
  std::string planner, planner_title;
  Episode episode;                                       ///< the run with `planner`
  std::vector<double> random_makespan, random_distance;  ///< the random planner's runs
};

inline std::string plan_table_text(const plan::Plan<grid::Cell>& p, const grid::GridWorld& w,
                                   const grid::SimulationResult* run = nullptr,
                                   std::size_t from = 0) {
  std::ostringstream s;
  const auto when = run != nullptr ? executed_times(*run, w, from)
                                   : std::map<std::pair<std::size_t, std::string>, std::size_t>{};
  for (const auto& st : p.steps)
    for (const auto& a : st.assignments) {
      s << "    t=" << std::setw(4) << fmt(st.time) << "  " << std::setw(6) << std::left
        << w.agent_name(a.agent) << std::right << " " << std::setw(14) << std::left << a.proposition
        << std::right << " at (" << a.place.x << "," << a.place.y << ")"
        << "  leaves " << fmt(a.depart) << ", arrives " << fmt(a.arrive) << ", done "
        << fmt(a.finish);
      if (run != nullptr) {
        auto it = when.find({a.agent, a.proposition});
        s << "; executed: "
          << (it == when.end() ? std::string("-") : "done " + std::to_string(it->second));
      }
      s << "\n";
    }
  return s.str();
}

inline std::string plan_table_html(const plan::Plan<grid::Cell>& p, const grid::GridWorld& w,
                                   const grid::SimulationResult& run, std::size_t from) {
  const auto when = executed_times(run, w, from);
  std::string rows;
  for (const auto& st : p.steps)
    for (const auto& a : st.assignments) {
      auto it = when.find({a.agent, a.proposition});
      rows += HtmlTemplate(
                  "<tr><td>{{time}}</td><td>{{agent}}</td><td>{{task}}</td><td>({{x}},{{y}})</td>"
                  "<td>{{leaves}}</td><td>{{arrives}}</td><td>{{done}}</td><td>{{executed}}</td>"
                  "</tr>\n")
                  .text("time", fmt(st.time))
                  .text("agent", w.agent_name(a.agent))
                  .text("task", a.proposition)
                  .text("x", std::to_string(a.place.x))
                  .text("y", std::to_string(a.place.y))
                  .text("leaves", fmt(a.depart))
                  .text("arrives", fmt(a.arrive))
                  .text("done", fmt(a.finish))
                  .text("executed", it == when.end() ? "-" : std::to_string(it->second))
                  .render();
    }
  return HtmlTemplate(
             "<table><tr><th>step time</th><th>agent</th><th>task</th><th>place</th>"
             "<th>leaves</th><th>arrives</th><th>done (planned)</th><th>done (executed)</th></tr>\n"
             "{{{rows}}}</table>\n")
      .markup("rows", rows)
      .render();
}

/// A readable picture of a DFA: only the edges on which one proposition alone becomes true
/// (labelled by it), no self-loops; accepting states doubled. The full DFA is in task.dot.
inline std::string event_dot(const automata::Dfa& dfa, const std::string& title) {
  std::ostringstream s;
  s << "digraph \"events\" {\n  rankdir=LR;\n  label=\"" << grid::xml_escape(title)
    << "\\n(edges where one proposition becomes true; the full DFA is in task.dot)\";\n"
    << "  labelloc=\"t\";\n  node [shape=circle, fontsize=10];\n  edge [fontsize=8];\n"
    << "  start [shape=point, label=\"\", width=0.1];\n  start -> " << dfa.initial() << ";\n";
  for (std::size_t q = 0; q < dfa.num_states(); ++q)
    if (dfa.accepting(q)) s << "  " << q << " [shape=doublecircle];\n";
  for (std::size_t q = 0; q < dfa.num_states(); ++q)
    for (const std::string& p : dfa.aps()) {
      const auto to = dfa.successor(q, dfa.letter({p}));
      if (to && *to != q) s << "  " << q << " -> " << *to << " [label=\"" << p << "\"];\n";
    }
  s << "}\n";
  return s.str();
}

inline double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

/// The run's events, one line each ("step 12: r1 reached room1").
inline std::vector<std::string> event_lines(const grid::SimulationResult& run) {
  std::vector<std::string> events;
  for (std::size_t t = 0; t < run.steps.size(); ++t)
    for (const auto& e : run.steps[t].events)
      events.push_back("step " + std::to_string(t) + ": " + e);
  return events;
}

/// The text the tool prints: the stages in order, from the sentences to the files.
inline void write_text(std::ostream& out, const DemoReport& r) {
  const Episode& ep = r.episode;
  const grid::GridWorld& world = *r.world;
  out << "Tandem demo: the cleanup scenario of the paper, in a " << r.width << "x" << r.height
      << " office with " << r.robots << " robot" << (r.robots > 1 ? "s" : "")
      << " and a human; language by " << r.translator << ".\n\n";
  out << "1. The person says\n   command:    \"" << r.command << "\"\n   preference: \""
      << r.preference << "\"\n\n";
  out << "2. Formulas (" << fmt(r.translate_ms) << " ms)\n   task:       " << ltl::to_string(r.task)
      << "\n   preference: " << ltl::to_string(r.preference_formula)
      << "   (a: a robot must do a; !a: the human does a)\n\n";
  out << "3. Minimal DFA (" << fmt(r.dfa_ms) << " ms): " << r.states << " states, " << r.edges
      << " edges, " << r.accepting << " accepting, initial " << r.initial
      << "; the rejecting sink is implicit\n";
  for (const auto& e : r.initial_edges) out << "   " << e << "\n";
  if (r.edges > r.initial_edges.size())
    out << "   ... (" << r.edges - r.initial_edges.size() << " more edges in task.dot)\n";
  out << "   wrote " << (r.dir / "task.dot").string() << ", " << (r.dir / "task.hoa").string()
      << (r.dfa_svg.empty() ? std::string(" (no Graphviz 'dot': no SVG)")
                            : ", " + (r.dir / "task.svg").string())
      << "\n\n";

  out << "4. Allocation by " << r.planner_title << ": who does what, when; planned makespan "
      << fmt(ep.first.makespan) << ", travel " << fmt(ep.first.travel) << "\n";
  if (!ep.first.budget_ended.empty() && r.planner == "optimal")
    out << "   (the optimal search ended at " << ep.first.budget_ended
        << ": the best plan it found, no proof; lower bound " << fmt(ep.first.lower_bound) << ")\n";
  out << plan_table_text(ep.first, world) << "\n5. The run\n";
  out << "   --- step " << ep.cut << ": a second command arrives: \"" << r.second << "\"\n";
  out << "   translated (" << fmt(r.second_ms) << " ms): " << ltl::to_string(r.second_formula)
      << "   (conjoined from now on: the task is now " << ltl::to_string(r.task & r.second_formula)
      << ")\n";
  out << "   replanned from where everyone stands at step " << ep.cut << " (planned makespan "
      << fmt(ep.second.makespan) << "):\n"
      << plan_table_text(ep.second, world);
  std::string done;
  for (const auto& d : ep.done_at_cut) done += (done.empty() ? "" : ", ") + d;
  out << "   (when it arrived, the run had done: " << (done.empty() ? "nothing" : done) << ")\n";
  for (const auto& e : event_lines(ep.run)) out << "   " << e << "\n";
  out << "   the task is " << (ep.run.satisfied ? "accomplished" : "NOT accomplished")
      << " at step " << ep.run.makespan << " (planned: " << fmt(ep.second.makespan) << ")\n";
  out << "   executed against planned (step at which each task was done):\n"
      << plan_table_text(ep.first, world, &ep.run, 0) << "   after the second command:\n"
      << plan_table_text(ep.second, world, &ep.run, ep.cut) << "\n";

  const double rm = mean(r.random_makespan), rd = mean(r.random_distance);
  const double ms = static_cast<double>(ep.run.makespan);
  const double dist = static_cast<double>(ep.run.distance);
  out << "6. Result\n   " << r.planner << ": makespan " << ep.run.makespan
      << " steps executed (planned " << fmt(ep.second.makespan) << "), travel " << ep.run.distance
      << " cells\n";
  if (!r.random_makespan.empty())
    out << "   random:  makespan " << fmt(rm) << " steps, travel " << fmt(rd) << " cells (mean of "
        << r.random_makespan.size() << " seeds)\n"
        << "   saving:  " << fmt(100.0 * (rm - ms) / rm) << "% makespan, "
        << fmt(100.0 * (rd - dist) / rd) << "% travel against the random planner's order\n";
  out << "\n7. Files in " << r.dir.string() << "/: report.html (open it in a browser), trace.json, "
      << "run.html, run.svg, task.dot, task.hoa"
      << (r.dfa_svg.empty() ? "" : ", task-events.dot, task.svg")
      << ", plan.json, scenario.json, office.map\n   done in " << fmt(r.total_ms / 1000.0)
      << " s\n";
}

/// The page `report.html`: the same stages, with the DFA's picture, the plans against the run,
/// and the run's animation (`animation`, a page of its own, shown in a frame) and picture.
inline std::string report_html(const DemoReport& r, const std::string& animation,
                               const std::string& run_svg) {
  const Episode& ep = r.episode;
  std::string picture;
  if (!r.dfa_svg.empty())
    picture = HtmlTemplate(
                  "<p>The picture keeps the edges on which one proposition alone becomes true; "
                  "task.dot has every edge with its guard.</p><div class=\"svg\">{{{svg}}}</div>\n")
                  .markup("svg", r.dfa_svg)
                  .render();
  else
    picture =
        HtmlTemplate(
            "<p>(Graphviz is not installed: the DOT text of the edges on which one "
            "proposition alone becomes true; task.dot has every edge)</p><pre>{{dot}}</pre>\n")
            .text("dot", r.events_dot)
            .render();
  std::string events;
  for (const auto& e : event_lines(ep.run))
    events += HtmlTemplate("<li>{{event}}</li>").text("event", e).render();
  const double rm = mean(r.random_makespan), rd = mean(r.random_distance);
  const double ms = static_cast<double>(ep.run.makespan);
  const double dist = static_cast<double>(ep.run.distance);
  std::string random_rows;
  if (!r.random_makespan.empty())
    random_rows = HtmlTemplate(
                      "<tr><td>random (mean of {{runs}})</td><td>{{makespan}}</td><td></td>"
                      "<td>{{travel}}</td></tr><tr><td>saving</td><td>{{makespan_saving}}%</td>"
                      "<td></td><td>{{travel_saving}}%</td></tr>")
                      .text("runs", std::to_string(r.random_makespan.size()))
                      .text("makespan", fmt(rm))
                      .text("travel", fmt(rd))
                      .text("makespan_saving", fmt(100.0 * (rm - ms) / rm))
                      .text("travel_saving", fmt(100.0 * (rd - dist) / rd))
                      .render();
  return HtmlTemplate(
             "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Tandem demo</title>\n"
             "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}"
             "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 8px}"
             "code,pre{background:#f4f4f4}pre{overflow:auto;max-height:30em}"
             ".svg svg{max-width:100%;height:auto}</style></head><body>\n"
             "<h1>Tandem demo: the cleanup scenario</h1>\n"
             "<h2>1. The person says</h2><p>Command: <q>{{command}}</q></p>"
             "<p>Preference: <q>{{preference}}</q></p><p>Mid-run (step {{cut}}): <q>{{second}}</q>"
             "</p><p>Translated by {{translator}}.</p>\n"
             "<h2>2. Formulas</h2><table><tr><th>task</th><td><code>{{task}}</code></td></tr>"
             "<tr><th>preference</th><td><code>{{preference_formula}}</code></td></tr>"
             "<tr><th>second command</th><td><code>{{second_formula}}</code></td></tr></table>\n"
             "<h2>3. The task's minimal DFA</h2><p>{{states}} states, {{edges}} edges, "
             "{{accepting}} accepting.</p>\n{{{picture}}}"
             "<h2>4. Allocation ({{planner_title}}): planned against executed</h2>{{{first_plan}}}"
             "<p>After the second command, replanned from step {{cut}}:</p>{{{second_plan}}}"
             "<h2>5. The run</h2><iframe style=\"width:100%;height:900px;border:0\" "
             "srcdoc=\"{{animation}}\"></iframe>\n<div class=\"svg\">{{{run_svg}}}</div>\n"
             "<ul>{{{events}}}</ul>\n"
             "<h2>6. Result</h2><table><tr><th></th><th>makespan (executed)</th>"
             "<th>makespan (planned)</th><th>travel</th></tr><tr><td>{{planner}}</td>"
             "<td>{{makespan}}</td><td>{{planned_makespan}}</td><td>{{travel}}</td></tr>"
             "{{{random_rows}}}</table>\n</body></html>\n")
      .text("command", r.command)
      .text("preference", r.preference)
      .text("cut", std::to_string(ep.cut))
      .text("second", r.second)
      .text("translator", r.translator)
      .text("task", ltl::to_string(r.task))
      .text("preference_formula", ltl::to_string(r.preference_formula))
      .text("second_formula", ltl::to_string(r.second_formula))
      .text("states", std::to_string(r.states))
      .text("edges", std::to_string(r.edges))
      .text("accepting", std::to_string(r.accepting))
      .markup("picture", picture)
      .text("planner_title", r.planner_title)
      .markup("first_plan", plan_table_html(ep.first, *r.world, ep.run, 0))
      .markup("second_plan", plan_table_html(ep.second, *r.world, ep.run, ep.cut))
      .text("animation", animation)
      .markup("run_svg", run_svg)
      .markup("events", events)
      .text("planner", r.planner)
      .text("makespan", std::to_string(ep.run.makespan))
      .text("planned_makespan", fmt(ep.second.makespan))
      .text("travel", std::to_string(ep.run.distance))
      .markup("random_rows", random_rows)
      .render();
}

}  // namespace tandem::cli::demo_detail
