// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem dfa` and `tandem equiv` (CLI.md, "Automata").
///
/// `tandem dfa [--semantics finite|cosafe] [--to hoa|dot|json|stats] FORMULA` prints the
/// minimal DFA of the formula; `tandem equiv [--semantics ...] F G` prints `equivalent`,
/// or `different: ` and a shortest word on which the two disagree (exit 1).

#include <cstddef>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <tandem/automata/dot.hpp>
#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/hoa.hpp>
#include <tandem/automata/json.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>

#include "args.hpp"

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

inline automata::DfaOptions options(const Args& args, std::ostream& err) {
  automata::DfaOptions o;
  o.max_states = static_cast<std::size_t>(args.integer("max-states", 1'000'000, 1, 1'000'000'000));
  if (!args.flag("quiet")) {
    o.progress = [&err](const automata::DfaProgress& p) {
      err << "tandem: " << p.states << " states explored (" << p.bdd_nodes
          << " diagram nodes)...\n";
    };
    o.progress_interval = 65536;
  }
  return o;
}

inline const char* options_help() {
  return "  --semantics   finite (default): LTL on finite non-empty traces (X weak, X[!] strong);\n"
         "                cosafe: the good prefixes of a co-safe LTL formula\n"
         "  --max-states  give up (exit 1) past this many states (default 1000000)\n"
         "  --quiet       no progress messages on standard error for long builds\n";
}

}  // namespace detail::dfa

inline int run_dfa_command(const std::vector<std::string>& argv, std::istream& in,
                           std::ostream& out, std::ostream& err) {
  const Args args(argv, {"semantics", "to", "max-states"}, {"quiet"});
  if (args.flag("help")) {
    out << "usage: tandem dfa [--semantics finite|cosafe] [--to hoa|dot|json|stats] FORMULA\n"
           "\n"
           "Prints the minimal DFA of FORMULA (without FORMULA: of each line of standard\n"
           "input, in turn).\n"
           "The rejecting sink is left out: a letter with no edge is rejected.\n"
        << detail::dfa::options_help()
        << "  --to          hoa (default): HOA v1 as Spot's ltlf2dfa writes it (Inf(0), an edge\n"
           "                marked {0} enters an accepting state); dot: Graphviz; json;\n"
           "                stats: 'states: N edges: M'\n";
    return 0;
  }
  const std::string to = args.choice("to", {"hoa", "dot", "json", "stats"}, "hoa");
  const automata::Semantics sem = detail::dfa::semantics(args);
  const automata::DfaOptions opts = detail::dfa::options(args, err);
  auto one = [&](const std::string& text, std::size_t line) {
    const auto f = detail::dfa::read_formula(text, line, err);
    if (!f) return false;
    const automata::Dfa dfa = automata::to_dfa(*f, sem, opts);
    if (to == "stats") {
      // Every state of the result is reachable and can reach acceptance, except the one
      // state of an empty language.
      const bool empty = dfa.num_states() == 1 && !dfa.accepting(0) && dfa.num_edges() == 0;
      out << "states: " << (empty ? 0 : dfa.num_states()) << " edges: " << dfa.num_edges() << '\n';
    } else if (to == "hoa") {
      automata::write_hoa(out, dfa, ltl::to_string(*f));
    } else if (to == "dot") {
      automata::write_dot(out, dfa, ltl::to_string(*f));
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
      err << "error: " << number << ": " << e.what() << '\n';
      ok = false;
    }
  }
  if (!any) throw UsageError("a formula is needed (as an argument, or lines on standard input)");
  return ok ? 0 : 1;
}

inline int run_equiv_command(const std::vector<std::string>& argv, std::istream&, std::ostream& out,
                             std::ostream& err) {
  const Args args(argv, {"semantics", "max-states"}, {"quiet"});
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
  const automata::DfaOptions o = detail::dfa::options(args, err);
  const auto word =
      automata::distinguishing_word(automata::to_dfa(*f, sem, o), automata::to_dfa(*g, sem, o));
  if (!word) {
    out << "equivalent\n";
    return 0;
  }
  out << "different: " << automata::to_string(*word) << '\n';
  return 1;
}

}  // namespace tandem::cli
