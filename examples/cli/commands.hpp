// SPDX-License-Identifier: MIT
#pragma once
/// \file The table of tandem subcommands. Each subcommand lives in its own header and
/// provides `int run_NAME_command(const std::vector<std::string>& args, std::istream& in,
/// std::ostream& out, std::ostream& err)` in namespace tandem::cli.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

// While the stages are being built, a subcommand joins the table when its header exists.
#if __has_include("parse_command.hpp")
#include "parse_command.hpp"
#define TANDEM_CLI_HAS_PARSE 1
#endif
#if __has_include("dfa_command.hpp")
#include "dfa_command.hpp"
#define TANDEM_CLI_HAS_DFA 1
#endif
#if __has_include("translate_command.hpp")
#include "translate_command.hpp"
#define TANDEM_CLI_HAS_TRANSLATE 1
#endif
#if __has_include("plan_command.hpp")
#include "plan_command.hpp"
#define TANDEM_CLI_HAS_PLAN 1
#endif
#if __has_include("demo_command.hpp")
#include "demo_command.hpp"
#define TANDEM_CLI_HAS_DEMO 1
#endif

namespace tandem::cli {

struct Command {
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>&, std::istream&, std::ostream&, std::ostream&)>
      run;
};

inline const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
#ifdef TANDEM_CLI_HAS_PARSE
      {"parse", "read formulas and print them (spot, unicode, latex, prefix)", run_parse_command},
#endif
#ifdef TANDEM_CLI_HAS_DFA
      {"dfa", "the minimal DFA of a formula (hoa, dot, json, stats)", run_dfa_command},
      {"equiv", "are two formulas equivalent? else a shortest word that tells them apart",
       run_equiv_command},
#endif
#ifdef TANDEM_CLI_HAS_TRANSLATE
      {"translate", "commands and preferences in English to formulas", run_translate_command},
#endif
#ifdef TANDEM_CLI_HAS_PLAN
      {"plan", "plan a scenario: who does what, when", run_plan_command},
      {"simulate", "plan and run a scenario in the grid world", run_simulate_command},
#endif
#ifdef TANDEM_CLI_HAS_DEMO
      {"demo", "the paper's cleanup scenario, end to end", run_demo_command},
#endif
  };
  return table;
}

}  // namespace tandem::cli
