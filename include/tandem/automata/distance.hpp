// SPDX-License-Identifier: MIT
#pragma once
/// \file Reachability and distance to acceptance (the planner's heuristic).

#include <cstddef>
#include <limits>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include <tandem/automata/dfa.hpp>

namespace tandem::automata {

/// Distance value of a state that cannot reach acceptance.
inline constexpr std::size_t unreachable = std::numeric_limits<std::size_t>::max();

/// For every state, the fewest letters that lead to an accepting state (0 if the state is
/// accepting; `unreachable` if none does). Backward breadth-first search over the edges.
template <class Graph, class AcceptingFn>
std::vector<std::size_t> distance_to_acceptance(const Graph& g, AcceptingFn&& accepting) {
  const std::size_t n = boost::num_vertices(g);
  std::vector<std::size_t> dist(n, unreachable);
  std::vector<typename boost::graph_traits<Graph>::vertex_descriptor> queue;
  queue.reserve(n);
  for (auto v : boost::make_iterator_range(boost::vertices(g))) {
    if (accepting(v)) {
      dist[v] = 0;
      queue.push_back(v);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto v = queue[head];
    for (auto e : boost::make_iterator_range(boost::in_edges(v, g))) {
      const auto u = boost::source(e, g);
      if (dist[u] != unreachable || g[e].guard.is_false()) continue;
      dist[u] = dist[v] + 1;
      queue.push_back(u);
    }
  }
  return dist;
}

/// Letters from each state to acceptance; 0 if accepting, `unreachable` if impossible
/// (only the initial state of an empty language, for a Dfa from to_dfa).
inline std::vector<std::size_t> distance_to_acceptance(const Dfa& dfa) {
  return distance_to_acceptance(dfa.graph(), [&](State s) { return dfa.accepting(s); });
}

/// The states reachable from the initial state (true at their index).
inline std::vector<bool> reachable_states(const Dfa& dfa) {
  const DfaGraph& g = dfa.graph();
  std::vector<bool> seen(dfa.num_states(), false);
  std::vector<State> stack{dfa.initial()};
  seen[dfa.initial()] = true;
  while (!stack.empty()) {
    const State s = stack.back();
    stack.pop_back();
    for (auto e : boost::make_iterator_range(boost::out_edges(s, g))) {
      const State t = boost::target(e, g);
      if (!seen[t] && !g[e].guard.is_false()) {
        seen[t] = true;
        stack.push_back(t);
      }
    }
  }
  return seen;
}

/// The states from which an accepting state can be reached (in zero or more letters).
inline std::vector<bool> coreachable_states(const Dfa& dfa) {
  const auto d = distance_to_acceptance(dfa);
  std::vector<bool> r(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) r[i] = d[i] != unreachable;
  return r;
}

}  // namespace tandem::automata
