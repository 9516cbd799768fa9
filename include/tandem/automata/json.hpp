// SPDX-License-Identifier: MIT
#pragma once
/// \file JSON output of a DFA: propositions, states (acceptance, formula), the initial
/// state, the accepting states, and edges with their guards as text and as cubes.

#include <cstddef>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include <tandem/automata/dfa.hpp>
#include <tandem/automata/guard.hpp>
#include <tandem/ltl/print.hpp>

namespace tandem::automata {

/// Write `dfa` as one JSON object. Each cube lists the propositions it requires true and
/// those it requires false.
void write_json(std::ostream& out, const Dfa& dfa);

namespace detail {

inline std::string json_string(std::string_view s) {
  std::string r = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\t':
        r += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          r += buf;
        } else {
          r += c;
        }
    }
  }
  r += '"';
  return r;
}

/// The cubes of a guard as `{"true": [...], "false": [...]}` objects, comma-separated.
inline void write_json_cubes(std::ostream& out, const Guard& guard,
                             const std::vector<std::string>& aps) {
  bool first_cube = true;
  guard.for_each_cube([&](const auto& c) {
    out << (first_cube ? "" : ", ") << "{\"true\": [";
    first_cube = false;
    for (const bool polarity : {true, false}) {
      if (!polarity) out << "], \"false\": [";
      bool f1 = true;
      for_each_literal(c, [&](std::size_t i, bool positive) {
        if (positive != polarity) return;
        out << (f1 ? "" : ", ") << json_string(aps[i]);
        f1 = false;
      });
    }
    out << "]}";
  });
}

/// One edge as `{"source": .., "target": .., ["accepting": ..,] "guard": .., "cubes": [..]}`,
/// after a separator unless `first` (which it clears).
inline void write_json_edge(std::ostream& out, bool& first, std::size_t source, std::size_t target,
                            std::optional<bool> accepting, const Guard& guard,
                            const std::vector<std::string>& aps) {
  out << (first ? "\n   " : ",\n   ") << "{\"source\": " << source << ", \"target\": " << target;
  if (accepting) out << ", \"accepting\": " << (*accepting ? "true" : "false");
  out << ", \"guard\": " << json_string(to_string(guard, aps)) << ", \"cubes\": [";
  first = false;
  write_json_cubes(out, guard, aps);
  out << "]}";
}

}  // namespace detail

// Implementation

inline void write_json(std::ostream& out, const Dfa& dfa) {
  const DfaGraph& g = dfa.graph();
  const auto& aps = dfa.aps();
  out << "{\"aps\": [";
  for (std::size_t i = 0; i < aps.size(); ++i)
    out << (i ? ", " : "") << detail::json_string(aps[i]);
  out << "],\n \"initial\": " << dfa.initial() << ",\n \"states\": [";
  for (State s = 0; s < dfa.num_states(); ++s) {
    out << (s ? ",\n   " : "\n   ") << "{\"id\": " << s
        << ", \"accepting\": " << (dfa.accepting(s) ? "true" : "false");
    if (const auto& f = dfa.formula(s))
      out << ", \"formula\": " << detail::json_string(ltl::to_string(*f));
    out << '}';
  }
  out << "],\n \"accepting\": [";
  bool first = true;
  for (State s = 0; s < dfa.num_states(); ++s) {
    if (!dfa.accepting(s)) continue;
    out << (first ? "" : ", ") << s;
    first = false;
  }
  out << "],\n \"edges\": [";
  first = true;
  for (State s = 0; s < dfa.num_states(); ++s) {
    for (auto e : boost::make_iterator_range(boost::out_edges(s, g)))
      detail::write_json_edge(out, first, s, boost::target(e, g), std::nullopt, g[e].guard, aps);
  }
  out << "]}\n";
}

}  // namespace tandem::automata
