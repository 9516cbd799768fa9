// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem dfa` and `tandem equiv` (CLI.md, "Automata").
///
/// `tandem dfa [--semantics finite|cosafe] [--minimal state|transition]
/// [--to hoa|dot|json|stats] FORMULA` prints the minimal DFA of the formula; `tandem equiv
/// [--semantics ...] F G` prints `equivalent`, or `different: ` and a shortest word on which
/// the two disagree (exit 1). Both bound the construction by the budgets of DfaOptions
/// (--max-states, --max-nodes, --max-memory, --timeout), say which one ran out and which
/// option raises it, and show a progress line on a terminal once a build passes a second
/// (output_file.hpp's rules: TANDEM_PROGRESS, --quiet).

#include <cstddef>
#include <cstdio>
#include <iostream>
#include <istream>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <tandem/automata/budget.hpp>
#include <tandem/automata/dot.hpp>
#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/hoa.hpp>
#include <tandem/automata/json.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/automata/transition_based.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/safe_text.hpp>

#include "args.hpp"
#include "output_file.hpp"

namespace tandem::cli {

namespace detail::dfa {

inline automata::Semantics semantics(const Args& args) {
  return args.choice("semantics", {"finite", "cosafe"}, "finite") == "cosafe"
             ? automata::Semantics::cosafe
             : automata::Semantics::finite;
}

/// Parse `text`; on a bad formula print the error (with its line and caret) and return
/// nullopt. `line` is the argument's number, for the `LINE:COLUMN` of the message.
inline std::optional<ltl::Formula> read_formula(const std::string& text, std::size_t line,
                                                std::ostream& err) {
  const ltl::ParseResult r = ltl::try_parse(text);
  if (r) return *r.formula;
  std::string pretty = r.error->pretty();
  if (line > 1) {
    // pretty() counts lines within the text; name the argument instead.
    const auto colon = pretty.find(':');
    if (colon != std::string::npos && r.error->line() == 1)
      pretty = std::to_string(line) + pretty.substr(colon);
  }
  err << "error: " << pretty;
  if (pretty.empty() || pretty.back() != '\n') err << '\n';
  return std::nullopt;
}

/// The option of `tandem dfa` and `tandem equiv` that raises a budget.
inline const char* option_for(automata::Resource r) {
  switch (r) {
    case automata::Resource::states:
      return "--max-states";
    case automata::Resource::nodes:
      return "--max-nodes";
    case automata::Resource::memory:
      return "--max-memory";
    case automata::Resource::time:
      return "--timeout";
    default:
      return "--max-propositions";
  }
}

/// The message of a budget that ran out, with the option that raises it.
inline std::string budget_message(const automata::BudgetError& e) {
  if (!e.raisable()) return e.reason();
  return e.reason() + "; raise it with " + option_for(e.resource());
}

/// The progress line (output_file.hpp: the same for every long command).
using ProgressLine = tandem::cli::ProgressLine;
using tandem::cli::is_terminal;

/// The progress line of `command` (`dfa`, `equiv`): on when `progress_stream` says so
/// (a terminal, or TANDEM_PROGRESS=always; never with --quiet), in place on a terminal.
inline ProgressLine progress_line(const Args& args, std::ostream& err, const char* command) {
  return ProgressLine(err, progress_stream(args, err) != nullptr, is_terminal(err), command);
}

inline automata::DfaOptions options(const Args& args, ProgressLine& line) {
  automata::DfaOptions o;
  o.max_states = static_cast<std::size_t>(args.integer("max-states", 1'000'000, 1, 1'000'000'000));
  o.max_nodes =
      static_cast<std::size_t>(args.integer("max-nodes", 100'000'000, 1000, 4'000'000'000LL));
  o.max_memory = static_cast<std::size_t>(args.integer("max-memory", 4096, 1, 1'048'576)) << 20U;
  o.max_propositions =
      static_cast<std::size_t>(args.integer("max-propositions", 100'000, 1, 10'000'000));
  if (const auto t = args.value("timeout")) {
    std::size_t used = 0;
    double s = 0;
    try {
      s = std::stod(*t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t->size() || !(s >= 0.001 && s <= 1e6))
      throw UsageError("--timeout must be a number of seconds from 0.001 to 1000000, not '" + *t +
                       "'");
    o.max_seconds = s;
  }
  const std::string c =
      args.choice("construction", {"automatic", "direct", "compositional"}, "automatic");
  o.construction = c == "direct"          ? automata::Construction::direct
                   : c == "compositional" ? automata::Construction::compositional
                                          : automata::Construction::automatic;
  line.attach(o);
  return o;
}

inline const char* options_help() {
  return "  --semantics     finite (default): LTL on finite non-empty traces (X weak, X[!]\n"
         "                  strong); cosafe: the good prefixes of a co-safe LTL formula\n"
         "  --construction  automatic (default), direct (derivatives of the whole formula) or\n"
         "                  compositional (a DFA per operand of a boolean top, then products);\n"
         "                  the automaton is the same, only the time differs\n"
         "  --max-states    give up (exit 1) past this many states explored (default 1000000)\n"
         "  --max-nodes     ... past this many decision-diagram nodes (default 100000000)\n"
         "  --max-memory    ... past this many MiB of tables (default 4096)\n"
         "  --timeout       ... past this many seconds (default: none)\n"
         "  --max-propositions  ... for a formula with more (default 100000)\n"
         "  --quiet         no progress line (shown on a terminal for builds longer than a\n"
         "                  second, or anywhere with TANDEM_PROGRESS=always)\n";
}

inline const std::vector<std::string>& valued_options() {
  static const std::vector<std::string> v{"semantics",   "max-states", "max-nodes",
                                          "max-memory",  "timeout",    "max-propositions",
                                          "construction"};
  return v;
}

}  // namespace detail::dfa

inline int run_dfa_command(const std::vector<std::string>& argv, std::istream& in,
                           std::ostream& out, std::ostream& err) {
  std::set<std::string> valued(detail::dfa::valued_options().begin(),
                               detail::dfa::valued_options().end());
  valued.insert("to");
  valued.insert("minimal");
  const Args args(argv, valued, {"quiet"});
  if (args.flag("help")) {
    out << "usage: tandem dfa [--semantics finite|cosafe] [--minimal state|transition]\n"
           "                  [--to hoa|dot|json|stats] FORMULA\n"
           "\n"
           "Prints the minimal DFA of FORMULA (without FORMULA: of each line of standard\n"
           "input, in turn). The rejecting sink is left out: a letter with no edge is rejected.\n"
           "  --minimal       state (default): the smallest DFA with accepting states (the\n"
           "                  planner's); transition: the smallest with acceptance on edges\n"
           "                  (a word is accepted when its last edge is marked), as Spot's\n"
           "                  ltlf2dfa minimizes; it can have fewer states ('G a': 1, not 2)\n"
        << detail::dfa::options_help()
        << "  --to            hoa (default): HOA v1 with transition-based acceptance Inf(0),\n"
           "                  as Spot's ltlf2dfa writes it: the state-based minimum with the\n"
           "                  edges into accepting states marked {0}, or with --minimal\n"
           "                  transition the transition-based minimum; dot: Graphviz; json;\n"
           "                  stats: 'states: N edges: M'\n";
    return 0;
  }
  const std::string to = args.choice("to", {"hoa", "dot", "json", "stats"}, "hoa");
  const bool transition = args.choice("minimal", {"state", "transition"}, "state") == "transition";
  const automata::Semantics sem = detail::dfa::semantics(args);
  detail::dfa::ProgressLine progress = detail::dfa::progress_line(args, err, "dfa");
  const automata::DfaOptions opts = detail::dfa::options(args, progress);
  auto one = [&](const std::string& text, std::size_t line) {
    const auto f = detail::dfa::read_formula(text, line, err);
    if (!f) return false;
    automata::Dfa dfa;
    try {
      dfa = automata::to_dfa(*f, sem, opts);
    } catch (const automata::BudgetError& e) {
      progress.clear();
      throw Error(detail::dfa::budget_message(e));
    }
    progress.clear();
    const std::string name = ltl::to_string(*f);
    if (transition) {
      const automata::TransitionBasedDfa t = automata::minimal_transition_based(dfa);
      if (to == "stats") {
        out << "states: " << t.num_states() << " edges: " << t.num_edges() << '\n';
      } else if (to == "hoa") {
        automata::write_hoa(out, t, name);
      } else if (to == "dot") {
        automata::write_dot(out, t, name);
      } else {
        automata::write_json(out, t);
      }
      return true;
    }
    if (to == "stats") {
      // Every state of the result is reachable and can reach acceptance, except the one
      // state of an empty language.
      const bool empty = dfa.num_states() == 1 && !dfa.accepting(0) && dfa.num_edges() == 0;
      out << "states: " << (empty ? 0 : dfa.num_states()) << " edges: " << dfa.num_edges() << '\n';
    } else if (to == "hoa") {
      automata::write_hoa(out, dfa, name);
    } else if (to == "dot") {
      automata::write_dot(out, dfa, name);
    } else {
      automata::write_json(out, dfa);
    }
    return true;
  };
  if (!args.positional().empty()) {
    std::string text;
    for (const auto& p : args.positional()) text += (text.empty() ? "" : " ") + p;
    return one(text, 1) ? 0 : 1;
  }
  // One formula a line from standard input (blank lines skipped); a bad line is reported
  // and the others still run.
  bool ok = true;
  bool any = false;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    any = true;
    try {
      ok = one(line, number) && ok;
    } catch (const Error& e) {
      err << "error: " << number << ": " << nl::printable(e.what()) << '\n';
      ok = false;
    }
  }
  if (!any) throw UsageError("a formula is needed (as an argument, or lines on standard input)");
  return ok ? 0 : 1;
}

inline int run_equiv_command(const std::vector<std::string>& argv, std::istream&, std::ostream& out,
                             std::ostream& err) {
  const Args args(argv,
                  std::set<std::string>(detail::dfa::valued_options().begin(),
                                        detail::dfa::valued_options().end()),
                  {"quiet"});
  if (args.flag("help")) {
    out << "usage: tandem equiv [--semantics finite|cosafe] F G\n"
           "\n"
           "Prints 'equivalent' when F and G have the same language, else 'different: ' and\n"
           "a shortest word on which they disagree, letters as sets of the propositions true\n"
           "in them ({a,b};{}), and exits with status 1.\n"
        << detail::dfa::options_help();
    return 0;
  }
  if (args.positional().size() != 2)
    throw UsageError(std::string("two formulas are needed, not ") +
                     std::to_string(args.positional().size()));
  const automata::Semantics sem = detail::dfa::semantics(args);
  const auto f = detail::dfa::read_formula(args.positional()[0], 1, err);
  const auto g = detail::dfa::read_formula(args.positional()[1], 2, err);
  if (!f || !g) return 1;
  detail::dfa::ProgressLine progress = detail::dfa::progress_line(args, err, "equiv");
  const automata::DfaOptions o = detail::dfa::options(args, progress);
  std::optional<automata::Word> word;
  try {
    word =
        automata::distinguishing_word(automata::to_dfa(*f, sem, o), automata::to_dfa(*g, sem, o));
  } catch (const automata::BudgetError& e) {
    progress.clear();
    throw Error(detail::dfa::budget_message(e));
  }
  progress.clear();
  if (!word) {
    out << "equivalent\n";
    return 0;
  }
  out << "different: " << automata::to_string(*word) << '\n';
  return 1;
}

}  // namespace tandem::cli
