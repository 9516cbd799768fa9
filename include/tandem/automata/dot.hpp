// SPDX-License-Identifier: MIT
#pragma once
/// \file Graphviz DOT output for drawing a DFA: states numbered, accepting states doubled,
/// an arrow into the initial state, guards as readable formulas (`book & !desk_a`).

#include <ostream>
#include <string_view>

#include <boost/graph/adjacency_list.hpp>

#include <tandem/automata/dfa.hpp>
#include <tandem/automata/guard.hpp>
#include <tandem/automata/hoa.hpp>

namespace tandem::automata {

/// Write `dfa` as a DOT digraph; `title` (e.g. the formula) becomes the graph label.
void write_dot(std::ostream& out, const Dfa& dfa, std::string_view title = {});

// Implementation

inline void write_dot(std::ostream& out, const Dfa& dfa, std::string_view title) {
  const DfaGraph& g = dfa.graph();
  out << "digraph \"dfa\" {\n  rankdir=LR;\n";
  if (!title.empty()) out << "  label=" << detail::quoted(title) << ";\n  labelloc=\"t\";\n";
  out << "  node [shape=circle];\n";
  out << "  start [shape=point, label=\"\", width=0.1];\n";
  out << "  start -> " << dfa.initial() << ";\n";
  for (State s = 0; s < dfa.num_states(); ++s) {
    out << "  " << s << " [label=\"" << s << '"';
    if (dfa.accepting(s)) out << ", shape=doublecircle";
    out << "];\n";
  }
  for (State s = 0; s < dfa.num_states(); ++s)
    for (auto e : boost::make_iterator_range(boost::out_edges(s, g)))
      out << "  " << s << " -> " << boost::target(e, g)
          << " [label=" << detail::quoted(to_string(g[e].guard, dfa.aps())) << "];\n";
  out << "}\n";
}

}  // namespace tandem::automata
