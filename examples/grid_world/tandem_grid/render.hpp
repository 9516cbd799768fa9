// SPDX-License-Identifier: MIT
#pragma once
/// \file The outputs of a run: the trace JSON of CLI.md, an SVG picture (map, regions,
/// paths, final places) and a self-contained HTML animation (play/pause, a step slider,
/// the DFA state and the events of each step).
///
/// Trace JSON (CLI.md): `width`, `height`, `obstacles` ([x, y] cells), `regions` (as in the
/// scenario), `agents` (robots, then the human), `steps` (`t`, `positions` by agent name,
/// `true`: the propositions true at that step; also `state`, the DFA state after the
/// step's letter, and `events`), `task`, `satisfied`, `makespan`, `distance`; also
/// `planned_makespan` (the plan's, after replanning the last plan's) and `replans`.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <boost/json.hpp>

#include "grid.hpp"
#include "scenario.hpp"
#include "simulate.hpp"
#include "xml_text.hpp"

namespace tandem::grid {

/// The trace as a JSON value; `task` is the task formula as text.
boost::json::object trace_json(const Scenario& scenario, const SimulationResult& run,
                               const std::string& task);
/// The trace as JSON text.
std::string trace_text(const Scenario& scenario, const SimulationResult& run,
                       const std::string& task);
/// An SVG picture of the map, the regions, every agent's path and final place.
std::string render_svg(const Scenario& scenario, const SimulationResult& run);
/// A self-contained HTML page animating the run.
std::string render_html(const Scenario& scenario, const SimulationResult& run,
                        const std::string& task);

// Implementation

namespace detail {

inline boost::json::array cell_json(Cell c) { return boost::json::array{c.x, c.y}; }

inline const char* agent_colour(std::size_t i) {
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                        "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"};
  return colours[i % 10];
}

inline const char* region_colour(std::size_t i) {
  static const char* const colours[] = {"#fdd49e", "#c6dbef", "#c7e9c0", "#dadaeb",
                                        "#fcbba1", "#d9f0a3", "#fee391", "#e7e1ef"};
  return colours[i % 8];
}

}  // namespace detail

inline boost::json::object trace_json(const Scenario& sc, const SimulationResult& run,
                                      const std::string& task) {
  boost::json::object o;
  o["width"] = sc.grid.width();
  o["height"] = sc.grid.height();
  boost::json::array obstacles;
  for (Cell c : sc.grid.obstacles()) obstacles.push_back(detail::cell_json(c));
  o["obstacles"] = std::move(obstacles);
  boost::json::object regions;
  for (const Region& r : sc.regions) {
    boost::json::array rects;
    for (const Rect& q : r.rects) rects.push_back(boost::json::array{q.x0, q.y0, q.x1, q.y1});
    regions[r.name] = std::move(rects);
  }
  o["regions"] = std::move(regions);
  boost::json::array agents;
  for (const auto& a : run.agents) agents.push_back(boost::json::string(a));
  o["agents"] = std::move(agents);
  boost::json::array steps;
  for (std::size_t t = 0; t < run.steps.size(); ++t) {
    const SimStep& s = run.steps[t];
    boost::json::object step;
    step["t"] = t;
    boost::json::object positions;
    for (std::size_t i = 0; i < run.agents.size(); ++i)
      positions[run.agents[i]] = detail::cell_json(s.positions[i]);
    step["positions"] = std::move(positions);
    boost::json::array props;
    for (const auto& p : s.props) props.push_back(boost::json::string(p));
    step["true"] = std::move(props);
    if (s.state) {
      step["state"] = *s.state;
    } else {
      step["state"] = nullptr;
    }
    boost::json::array events;
    for (const auto& e : s.events) events.push_back(boost::json::string(e));
    step["events"] = std::move(events);
    steps.push_back(std::move(step));
  }
  o["steps"] = std::move(steps);
  o["task"] = task;
  o["satisfied"] = run.satisfied;
  o["makespan"] = run.makespan;
  o["distance"] = run.distance;
  // The plan's makespan beside the executed one (the last plan's, after replanning).
  if (std::isfinite(run.final_planned_makespan) &&
      run.final_planned_makespan == std::floor(run.final_planned_makespan))
    o["planned_makespan"] = static_cast<std::int64_t>(run.final_planned_makespan);
  else
    o["planned_makespan"] = run.final_planned_makespan;
  o["replans"] = run.replans;
  if (!run.failure.empty()) o["failure"] = run.failure;
  return o;
}

inline std::string trace_text(const Scenario& sc, const SimulationResult& run,
                              const std::string& task) {
  return boost::json::serialize(trace_json(sc, run, task)) + "\n";
}

inline std::string render_svg(const Scenario& sc, const SimulationResult& run) {
  const Grid& g = sc.grid;
  const int longest = std::max(g.width(), g.height());
  const int cs = std::max(2, std::min(16, 900 / longest));
  const int w = g.width() * cs;
  const int h = g.height() * cs;
  std::string s;
  auto num = [](double v) {
    std::string r = std::to_string(v);
    r.erase(r.find_last_not_of('0') + 1);
    if (!r.empty() && r.back() == '.') r.pop_back();
    return r;
  };
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) + "\" height=\"" +
       std::to_string(h) + "\" viewBox=\"0 0 " + std::to_string(w) + " " + std::to_string(h) +
       "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  // Regions under everything, labelled.
  for (std::size_t k = 0; k < sc.regions.size(); ++k) {
    const Region& r = sc.regions[k];
    for (const Rect& q : r.rects)
      s += "<rect x=\"" + std::to_string(q.x0 * cs) + "\" y=\"" + std::to_string(q.y0 * cs) +
           "\" width=\"" + std::to_string((q.x1 - q.x0 + 1) * cs) + "\" height=\"" +
           std::to_string((q.y1 - q.y0 + 1) * cs) + "\" fill=\"" + detail::region_colour(k) +
           "\" stroke=\"#888\" stroke-width=\"0.5\"><title>" + xml_escape(r.name) +
           "</title></rect>\n";
  }
  // Obstacles, one rectangle per horizontal run.
  s += "<g fill=\"#333333\">\n";
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width();) {
      if (g.free(Cell{x, y})) {
        ++x;
        continue;
      }
      int x1 = x;
      while (x1 < g.width() && !g.free(Cell{x1, y})) ++x1;
      s += "<rect x=\"" + std::to_string(x * cs) + "\" y=\"" + std::to_string(y * cs) +
           "\" width=\"" + std::to_string((x1 - x) * cs) + "\" height=\"" + std::to_string(cs) +
           "\"/>\n";
      x = x1;
    }
  s += "</g>\n";
  for (const Region& r : sc.regions) {
    const Rect& q = r.rects.front();
    s += "<text x=\"" + std::to_string(q.x0 * cs + 2) + "\" y=\"" +
         std::to_string(q.y0 * cs + std::max(8, cs)) +
         "\" font-family=\"sans-serif\" font-size=\"" + std::to_string(std::max(8, cs)) +
         "\" fill=\"#333\">" + xml_escape(r.name) + "</text>\n";
  }
  // Paths and places.
  const double half = cs / 2.0;
  for (std::size_t i = 0; i < run.agents.size(); ++i) {
    if (run.steps.empty()) break;
    std::string pts;
    for (const SimStep& st : run.steps)
      pts += num(st.positions[i].x * cs + half) + "," + num(st.positions[i].y * cs + half) + " ";
    s += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"" + detail::agent_colour(i) +
         "\" stroke-width=\"" + num(std::max(1.0, cs / 4.0)) +
         "\" stroke-opacity=\"0.8\" stroke-linejoin=\"round\"/>\n";
    const Cell a = run.steps.front().positions[i];
    const Cell b = run.steps.back().positions[i];
    s += "<circle cx=\"" + num(a.x * cs + half) + "\" cy=\"" + num(a.y * cs + half) + "\" r=\"" +
         num(half * 0.8) + "\" fill=\"#fff\" stroke=\"" + detail::agent_colour(i) +
         "\" stroke-width=\"1.5\"/>\n";
    s += "<circle cx=\"" + num(b.x * cs + half) + "\" cy=\"" + num(b.y * cs + half) + "\" r=\"" +
         num(half) + "\" fill=\"" + detail::agent_colour(i) + "\"><title>" +
         xml_escape(run.agents[i]) + "</title></circle>\n";
    s += "<text x=\"" + num(b.x * cs + cs + 1) + "\" y=\"" + num(b.y * cs + half + 4) +
         "\" font-family=\"sans-serif\" font-size=\"" + std::to_string(std::max(9, cs)) +
         "\" fill=\"" + detail::agent_colour(i) + "\">" + xml_escape(run.agents[i]) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

inline std::string render_html(const Scenario& sc, const SimulationResult& run,
                               const std::string& task) {
  std::string data = boost::json::serialize(trace_json(sc, run, task));
  // Keep the data inert inside <script>.
  std::string safe;
  for (char c : data) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  std::string h = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>tandem simulation</title>
<style>
body { font-family: sans-serif; margin: 12px; color: #222; }
#bar { margin: 8px 0; display: flex; gap: 10px; align-items: center; }
#slider { width: 420px; }
#info { font-size: 14px; white-space: pre-wrap; }
canvas { border: 1px solid #999; image-rendering: pixelated; }
</style></head><body>
<h3 id="title">tandem simulation</h3>
<canvas id="map"></canvas>
<div id="bar"><button id="play">play</button>
<input id="slider" type="range" min="0" value="0">
<span id="stepno"></span></div>
<div id="info"></div>
<script id="trace" type="application/json">)";
  h += safe;
  h += R"(</script>
<script>
"use strict";
const trace = JSON.parse(document.getElementById("trace").textContent);
const colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"];
const regionColours = ["#fdd49e", "#c6dbef", "#c7e9c0", "#dadaeb", "#fcbba1", "#d9f0a3", "#fee391", "#e7e1ef"];
const cs = Math.max(3, Math.min(16, Math.floor(900 / Math.max(trace.width, trace.height))));
const canvas = document.getElementById("map");
canvas.width = trace.width * cs;
canvas.height = trace.height * cs;
const ctx = canvas.getContext("2d");
const slider = document.getElementById("slider");
slider.max = Math.max(0, trace.steps.length - 1);
document.getElementById("title").textContent =
  "task: " + trace.task + " \u2014 " + (trace.satisfied ? "satisfied" : "NOT satisfied") +
  ", makespan " + trace.makespan + ", distance " + trace.distance;
function draw(t) {
  ctx.fillStyle = "#fff";
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  let k = 0;
  for (const name of Object.keys(trace.regions)) {
    ctx.fillStyle = regionColours[k++ % regionColours.length];
    for (const r of trace.regions[name])
      ctx.fillRect(r[0] * cs, r[1] * cs, (r[2] - r[0] + 1) * cs, (r[3] - r[1] + 1) * cs);
  }
  ctx.fillStyle = "#333";
  for (const o of trace.obstacles) ctx.fillRect(o[0] * cs, o[1] * cs, cs, cs);
  ctx.fillStyle = "#222";
  ctx.font = Math.max(9, cs) + "px sans-serif";
  for (const name of Object.keys(trace.regions)) {
    const r = trace.regions[name][0];
    ctx.fillText(name, r[0] * cs + 2, r[1] * cs + Math.max(9, cs));
  }
  if (trace.steps.length === 0) return;
  const step = trace.steps[t];
  trace.agents.forEach((a, i) => {
    ctx.strokeStyle = colours[i % colours.length];
    ctx.globalAlpha = 0.5;
    ctx.lineWidth = Math.max(1, cs / 4);
    ctx.beginPath();
    for (let u = 0; u <= t; ++u) {
      const p = trace.steps[u].positions[a];
      const x = p[0] * cs + cs / 2, y = p[1] * cs + cs / 2;
      if (u === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.globalAlpha = 1;
    const p = step.positions[a];
    ctx.fillStyle = colours[i % colours.length];
    ctx.beginPath();
    ctx.arc(p[0] * cs + cs / 2, p[1] * cs + cs / 2, Math.max(2, cs / 2), 0, 2 * Math.PI);
    ctx.fill();
    ctx.fillText(a, p[0] * cs + cs + 1, p[1] * cs + cs);
  });
  document.getElementById("stepno").textContent = "step " + t + " / " + (trace.steps.length - 1);
  const events = [];
  for (let u = Math.max(0, t - 4); u <= t; ++u)
    for (const e of trace.steps[u].events) events.push("step " + u + ": " + e);
  document.getElementById("info").textContent =
    "DFA state: " + (step.state === null ? "rejecting sink" : step.state) + "\n" +
    "true: {" + step["true"].join(", ") + "}\n" +
    "events this step: " + (step.events.length ? step.events.join("; ") : "none") + "\n" +
    "recent events:\n  " + (events.length ? events.join("\n  ") : "none");
}
let timer = null;
const play = document.getElementById("play");
function stop() { if (timer !== null) { clearInterval(timer); timer = null; } play.textContent = "play"; }
play.addEventListener("click", () => {
  if (timer !== null) { stop(); return; }
  if (Number(slider.value) >= Number(slider.max)) slider.value = 0;
  play.textContent = "pause";
  timer = setInterval(() => {
    if (Number(slider.value) >= Number(slider.max)) { stop(); return; }
    slider.value = Number(slider.value) + 1;
    draw(Number(slider.value));
  }, 80);
});
slider.addEventListener("input", () => draw(Number(slider.value)));
draw(0);
</script></body></html>
)";
  return h;
}

}  // namespace tandem::grid
