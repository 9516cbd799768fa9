// SPDX-License-Identifier: MIT
#pragma once
/// \file An independent checker of simulation traces against CLI.md's rules (test utility).
///
/// It reads only the trace JSON (and, for tasks, their regions and durations), never the
/// simulator's data structures:
///  - every step gives a position for every agent; `t` counts from 0;
///  - each step moves each agent to a 4-neighbour or keeps it in place;
///  - no two agents share a cell at a step, nor swap cells between two steps;
///  - no agent stands on an obstacle or off the map;
///  - `true` lists exactly the regions occupied by robots (the human makes no region true)
///    and tasks; a task is listed only when an agent has stood in its region for at least
///    its duration of consecutive steps up to then;
///  - the task formula holds on the sequence of `true` sets (brute-force LTLf evaluation);
///  - `makespan` is the last step, `distance` the cells moved by robots, `satisfied` true.

#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <boost/json.hpp>

#include <tandem/ltl/parse.hpp>

#include "support/ltlf_eval.hpp"

namespace tandem::testing {

struct TaskInfo {
  std::string region;
  int duration = 1;
};

/// "" when the trace obeys every rule, else the first broken one. `human`: the human's
/// name ("" when none); `tasks`: the scenario's tasks by name.
inline std::string check_trace(const boost::json::value& trace_value, const std::string& human,
                               const std::map<std::string, TaskInfo>& tasks) {
  try {
    const auto& tr = trace_value.as_object();
    const auto w = tr.at("width").to_number<int>();
    const auto h = tr.at("height").to_number<int>();
    std::set<std::pair<int, int>> obstacles;
    for (const auto& o : tr.at("obstacles").as_array())
      obstacles.insert({o.as_array().at(0).to_number<int>(), o.as_array().at(1).to_number<int>()});
    struct R {
      int x0, y0, x1, y1;
    };
    std::map<std::string, std::vector<R>> regions;
    for (const auto& kv : tr.at("regions").as_object())
      for (const auto& r : kv.value().as_array()) {
        const auto& a = r.as_array();
        regions[std::string(kv.key())].push_back(
            {a.at(0).to_number<int>(), a.at(1).to_number<int>(), a.at(2).to_number<int>(),
             a.at(3).to_number<int>()});
      }
    auto inside = [&](const std::string& region, std::pair<int, int> c) {
      for (const R& r : regions.at(region))
        if (c.first >= r.x0 && c.first <= r.x1 && c.second >= r.y0 && c.second <= r.y1) return true;
      return false;
    };
    std::vector<std::string> agents;
    for (const auto& a : tr.at("agents").as_array()) agents.emplace_back(a.as_string());
    const auto& steps = tr.at("steps").as_array();
    if (steps.empty()) return "no steps";
    std::vector<std::vector<std::pair<int, int>>> pos;  // [t][agent]
    std::vector<std::set<std::string>> truth;
    std::size_t robot_moves = 0;
    for (std::size_t t = 0; t < steps.size(); ++t) {
      const auto& st = steps[t].as_object();
      const std::string at = "step " + std::to_string(t) + ": ";
      if (st.at("t").to_number<std::size_t>() != t) return at + "t is not the index";
      std::vector<std::pair<int, int>> here;
      std::set<std::pair<int, int>> seen;
      for (const auto& a : agents) {
        const auto& c = st.at("positions").as_object().at(a).as_array();
        const std::pair<int, int> p{c.at(0).to_number<int>(), c.at(1).to_number<int>()};
        if (p.first < 0 || p.second < 0 || p.first >= w || p.second >= h)
          return at + a + " is off the map";
        if (obstacles.count(p) != 0) return at + a + " is on an obstacle";
        if (!seen.insert(p).second) return at + a + " shares a cell";
        here.push_back(p);
      }
      if (t > 0) {
        for (std::size_t i = 0; i < agents.size(); ++i) {
          const auto& a = pos[t - 1][i];
          const auto& b = here[i];
          const int d = std::abs(a.first - b.first) + std::abs(a.second - b.second);
          if (d > 1) return at + agents[i] + " jumps";
          if (d == 1 && agents[i] != human) ++robot_moves;
          for (std::size_t j = 0; j < agents.size(); ++j)
            if (j != i && d == 1 && pos[t - 1][j] == b && here[j] == a)
              return at + agents[i] + " and " + agents[j] + " swap";
        }
      }
      std::set<std::string> listed;
      for (const auto& p : st.at("true").as_array()) listed.emplace(p.as_string());
      for (const auto& kv : regions) {
        bool occupied = false;
        for (std::size_t i = 0; i < agents.size(); ++i)
          if (agents[i] != human && inside(kv.first, here[i])) occupied = true;
        if (occupied != (listed.count(kv.first) != 0))
          return at + "region " + kv.first +
                 (occupied ? " occupied but not listed" : " listed but empty");
      }
      pos.push_back(here);
      for (const auto& p : listed) {
        if (regions.count(p) != 0) continue;
        auto task = tasks.find(p);
        if (task == tasks.end()) return at + "unknown proposition " + p + " listed";
        bool worked = false;
        for (std::size_t i = 0; i < agents.size() && !worked; ++i) {
          int run = 0;
          for (std::size_t u = t + 1; u-- > 0 && inside(task->second.region, pos[u][i]);) ++run;
          worked = run >= task->second.duration;
        }
        if (!worked) return at + "task " + p + " listed but nobody worked its duration there";
      }
      truth.push_back(listed);
    }
    if (tr.at("makespan").to_number<std::size_t>() != steps.size() - 1) return "makespan";
    if (tr.at("distance").to_number<std::size_t>() != robot_moves) return "distance";
    if (!tr.at("satisfied").as_bool()) return "not satisfied";
    // The formula on the sequence of true sets.
    const ltl::Formula f = ltl::parse(std::string(tr.at("task").as_string()));
    std::vector<std::string> aps;
    for (const auto& kv : regions) aps.push_back(kv.first);
    for (const auto& kv : tasks) aps.push_back(kv.first);
    LtlfEvaluator eval(aps);
    Trace word;
    for (const auto& set : truth) {
      Letter l = 0;
      for (std::size_t i = 0; i < aps.size(); ++i)
        if (set.count(aps[i]) != 0) l |= Letter{1} << i;
      word.push_back(l);
    }
    if (!eval.holds(f, word)) return "the task formula does not hold on the trace";
  } catch (const std::exception& e) {
    return std::string("malformed trace: ") + e.what();
  }
  return "";
}

}  // namespace tandem::testing
