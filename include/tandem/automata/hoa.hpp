// SPDX-License-Identifier: MIT
#pragma once
/// \file HOA v1 output, as Spot's `ltlf2dfa` writes a DFA: transition-based acceptance
/// `Inf(0)`, an edge marked `{0}` when it enters an accepting state, labels over
/// proposition indices. A word is accepted when the last edge it takes is marked. The
/// rejecting sink is left out (a letter with no edge is rejected). Linear in the output.

#include <ostream>
#include <string>
#include <string_view>

#include <boost/graph/adjacency_list.hpp>

#include <tandem/automata/dfa.hpp>
#include <tandem/automata/guard.hpp>

namespace tandem::automata {

/// Write `dfa` in HOA v1; `name` (e.g. the formula) goes in a `name:` header if not empty.
void write_hoa(std::ostream& out, const Dfa& dfa, std::string_view name = {});

namespace detail {

/// A string in double quotes with `"` and `\` escaped (HOA and DOT).
inline std::string quoted(std::string_view s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    r += c;
  }
  r += '"';
  return r;
}

}  // namespace detail

// Implementation

inline void write_hoa(std::ostream& out, const Dfa& dfa, std::string_view name) {
  const DfaGraph& g = dfa.graph();
  out << "HOA: v1\n";
  if (!name.empty()) out << "name: " << detail::quoted(name) << '\n';
  out << "States: " << dfa.num_states() << '\n';
  out << "Start: " << dfa.initial() << '\n';
  out << "AP: " << dfa.aps().size();
  for (const auto& p : dfa.aps()) out << ' ' << detail::quoted(p);
  out << '\n';
  out << "acc-name: Buchi\nAcceptance: 1 Inf(0)\n";
  out << "properties: trans-labels explicit-labels trans-acc deterministic\n";
  out << "--BODY--\n";
  for (State s = 0; s < dfa.num_states(); ++s) {
    out << "State: " << s << '\n';
    for (auto e : boost::make_iterator_range(boost::out_edges(s, g))) {
      const State t = boost::target(e, g);
      out << '[' << to_hoa_label(g[e].guard) << "] " << t;
      if (dfa.accepting(t)) out << " {0}";
      out << '\n';
    }
  }
  out << "--END--\n";
}

}  // namespace tandem::automata
