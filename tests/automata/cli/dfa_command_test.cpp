// SPDX-License-Identifier: MIT
/// \file `tandem dfa` and `tandem equiv`: budgets name the option that raises them, the
/// transition-based minimum, the progress line, bad options.

#include "dfa_command.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace dfa_command_test {

namespace {

struct Run {
  int status = 0;
  std::string out;
  std::string err;
};

Run dfa(std::vector<std::string> args, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  Run r;
  r.status = tandem::cli::run_dfa_command(args, in, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string visits(int n) {
  std::string f;
  for (int i = 0; i < n; ++i) f += (i ? " & F p" : "F p") + std::to_string(i);
  return f;
}

}  // namespace

TEST_CASE("tandem dfa: a budget that runs out names the option that raises it", "[automata][cli]") {
  // Issue 14: 'tandem dfa --max-states 100 "F p0 & ... & F p23"' ran past 60 s.
  for (const char* c : {"automatic", "direct", "compositional"}) {
    CHECK_THROWS_WITH(dfa({"--construction", c, "--max-states", "100", visits(24)}),
                      Catch::Contains("more than 100 states") &&
                          Catch::Contains("raise it with --max-states") &&
                          !Catch::Contains("DfaOptions"));
  }
  CHECK_THROWS_WITH(dfa({"--timeout", "0.2", visits(40)}),
                    Catch::Contains("time budget") && Catch::Contains("raise it with --timeout"));
  CHECK_THROWS_WITH(
      dfa({"--max-memory", "8", "--construction", "direct", visits(40)}),
      Catch::Contains("memory budget") && Catch::Contains("raise it with --max-memory"));
  CHECK_THROWS_WITH(dfa({"--max-nodes", "5000", "--construction", "direct", visits(30)}),
                    Catch::Contains("node budget") && Catch::Contains("raise it with --max-nodes"));
  CHECK_THROWS_WITH(dfa({"--max-propositions", "3", visits(4)}),
                    Catch::Contains("4 atomic propositions") &&
                        Catch::Contains("raise it with --max-propositions"));
  // Formulas on standard input: the line, and the others still run.
  const Run r = dfa({"--to", "stats", "--max-states", "50"}, "F a\n" + visits(10) + "\nG b\n");
  CHECK(r.status == 1);
  CHECK(r.out == "states: 2 edges: 3\nstates: 2 edges: 2\n");
  CHECK(r.err.find("error: 2: the state budget ran out") != std::string::npos);
  CHECK(r.err.find("--max-states") != std::string::npos);
  // Bad values are usage errors.
  CHECK_THROWS_AS(dfa({"--timeout", "soon", "a"}), tandem::cli::UsageError);
  CHECK_THROWS_AS(dfa({"--max-memory", "0", "a"}), tandem::cli::UsageError);
  CHECK_THROWS_AS(dfa({"--construction", "clever", "a"}), tandem::cli::UsageError);
  CHECK_THROWS_AS(dfa({"--minimal", "edge", "a"}), tandem::cli::UsageError);
}

TEST_CASE("tandem dfa: --minimal transition, and the help says which minimum it prints",
          "[automata][cli]") {
  CHECK(dfa({"--to", "stats", "G p1"}).out == "states: 2 edges: 2\n");
  CHECK(dfa({"--minimal", "transition", "--to", "stats", "G p1"}).out == "states: 1 edges: 1\n");
  const Run h = dfa({"--minimal", "transition", "G p1"});
  CHECK(h.out.find("States: 1\n") != std::string::npos);
  CHECK(h.out.find("[0] 0 {0}\n") != std::string::npos);
  const std::string help = dfa({"--help"}).out;
  CHECK(help.find("--minimal") != std::string::npos);
  CHECK(help.find("state (default)") != std::string::npos);
  CHECK(help.find("transition") != std::string::npos);
  CHECK(help.find("--timeout") != std::string::npos);
  // The constructions print the same automaton.
  const std::string f = "(G F a -> G F b) & (G F c -> G F d) & G !(a & c) & (a U d)";
  CHECK(dfa({"--construction", "direct", f}).out ==
        dfa({"--construction", "compositional", f}).out);
}

TEST_CASE("tandem dfa: the progress line", "[automata][cli]") {
  // Not a terminal: nothing on standard error.
  const Run r = dfa({"--to", "stats", visits(12)});
  CHECK(r.err.empty());
  // On a terminal: a line rewritten in place, erased at the end.
  std::ostringstream err;
  {
    tandem::cli::detail::dfa::ProgressLine line(err, true);
    tandem::automata::DfaProgress p;
    p.states = 123456;
    p.frontier = 789;
    p.bdd_nodes = 2'500'000;
    p.seconds = 1.25;
    p.phase = "exploring";
    line.show(p);
  }
  CHECK(err.str().rfind("\rtandem: exploring: 123,456 states (789 to expand), 2.5 M diagram nodes",
                        0) == 0);
  CHECK(err.str().find("1.2 s") != std::string::npos);
  CHECK(err.str().substr(err.str().size() - 4) == "\r\x1b[K");
}

TEST_CASE("tandem equiv: budgets too", "[automata][cli]") {
  std::istringstream in;
  std::ostringstream out;
  std::ostringstream err;
  CHECK_THROWS_WITH(
      tandem::cli::run_equiv_command({"--max-states", "10", visits(8), "F p0"}, in, out, err),
      Catch::Contains("raise it with --max-states"));
  CHECK(tandem::cli::run_equiv_command({"a U b", "F b"}, in, out, err) == 1);
  CHECK(out.str() == "different: {};{b}\n");
}

}  // namespace dfa_command_test
