// SPDX-License-Identifier: MIT
/// \file Every budget of to_dfa bounds the work inside a derivative too, says which budget
/// ran out, and long builds report their progress.

#include <chrono>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata.hpp>

namespace budget_test {

namespace {

using tandem::automata::Construction;
using tandem::automata::DfaOptions;
using tandem::automata::Resource;
using tandem::automata::Semantics;
using tandem::ltl::Formula;

/// F p0 & F p1 & ... & F p(n-1): 2^n states, and the first derivative alone has 2^n
/// successors (issue 14's reproduction).
Formula visits(int n) {
  std::vector<Formula> v;
  for (int i = 0; i < n; ++i) v.push_back(finally(Formula::ap("p" + std::to_string(i))));
  return tandem::ltl::conjunction(v);
}

double seconds_of(const std::function<void()>& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The resource of the BudgetError that `fn` throws (fails if it throws none).
Resource budget_that_runs_out(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const tandem::automata::BudgetError& e) {
    INFO("message: " << e.what());
    return e.resource();
  }
  FAIL("no budget ran out");
  return Resource::states;
}

}  // namespace

TEST_CASE("Budgets: the state budget stops a derivative that alone has millions of successors",
          "[automata][budget]") {
  for (const Construction c : {Construction::direct, Construction::compositional}) {
    DfaOptions o;
    o.max_states = 100;
    o.construction = c;
    // Before: the state budget was checked after the first derivative was built whole
    // (2^24 leaves, more than 60 s). A generous bound on the time: it must not hang.
    const double t = seconds_of([&] {
      CHECK_THROWS_AS(tandem::automata::to_dfa(visits(24), Semantics::finite, o),
                      tandem::automata::StateBudgetError);
    });
    CHECK(t < 20);
    try {
      (void)tandem::automata::to_dfa(visits(24), Semantics::finite, o);
    } catch (const tandem::automata::StateBudgetError& e) {
      CHECK(e.resource() == Resource::states);
      CHECK(e.budget() == 100);
      CHECK(std::string(e.what()).find("100 states") != std::string::npos);
      CHECK(std::string(e.what()).find("max_states") != std::string::npos);
    }
  }
  // Within the budget, the slow path that counts successors gives the same automaton.
  DfaOptions tight;
  tight.max_states = 300;
  tight.construction = Construction::direct;
  const auto d = tandem::automata::to_dfa(visits(8), Semantics::finite, tight);
  CHECK(d.num_states() == 256);
  CHECK(tandem::automata::equivalent(d, tandem::automata::to_dfa(visits(8))));
}

TEST_CASE("Budgets: nodes, memory, time and propositions each stop the build and say so",
          "[automata][budget]") {
  DfaOptions nodes;
  nodes.max_nodes = 20'000;
  nodes.construction = Construction::direct;
  CHECK(budget_that_runs_out([&] {
          (void)tandem::automata::to_dfa(visits(30), Semantics::finite, nodes);
        }) == Resource::nodes);
  // Issue 14: 40 propositions grew past 760 MB and ended in a bare std::bad_alloc.
  DfaOptions memory;
  memory.max_memory = std::size_t{16} << 20U;
  for (const Construction c : {Construction::direct, Construction::compositional}) {
    memory.construction = c;
    CHECK(budget_that_runs_out([&] {
            (void)tandem::automata::to_dfa(visits(40), Semantics::finite, memory);
          }) == Resource::memory);
  }
  DfaOptions time;
  time.max_seconds = 0.2;
  const double t = seconds_of([&] {
    CHECK(budget_that_runs_out([&] {
            (void)tandem::automata::to_dfa(visits(40), Semantics::finite, time);
          }) == Resource::time);
  });
  CHECK(t < 10);
  DfaOptions props;
  props.max_propositions = 10;
  CHECK_THROWS_AS(tandem::automata::to_dfa(visits(11), Semantics::finite, props),
                  tandem::automata::PropositionBudgetError);
  CHECK_THROWS_WITH(
      tandem::automata::to_dfa(visits(11), Semantics::finite, props),
      Catch::Contains("11 atomic propositions") && Catch::Contains("max_propositions"));
  CHECK(tandem::automata::option_name(Resource::nodes) == "max_nodes");
}

TEST_CASE("Budgets: a long build reports its progress", "[automata][budget][progress]") {
  DfaOptions o;
  o.progress_after = 0;
  o.progress_every = 0;
  std::vector<tandem::automata::DfaProgress> seen;
  o.progress = [&](const tandem::automata::DfaProgress& p) { seen.push_back(p); };
  o.construction = Construction::direct;
  const auto d = tandem::automata::to_dfa(visits(12), Semantics::finite, o);
  CHECK(d.num_states() == 4096);
  REQUIRE(seen.size() >= 2);
  CHECK(seen.back().states >= seen.front().states);
  CHECK(seen.back().bdd_nodes > 0);
  CHECK(seen.back().seconds >= seen.front().seconds);
  bool explored = false;
  for (const auto& p : seen) explored = explored || (p.phase == "exploring" && p.states > 0);
  CHECK(explored);
  // No callback before progress_after.
  DfaOptions late;
  late.progress_after = 1e9;
  int calls = 0;
  late.progress = [&](const tandem::automata::DfaProgress&) { ++calls; };
  (void)tandem::automata::to_dfa(visits(10), Semantics::finite, late);
  CHECK(calls == 0);
}

}  // namespace budget_test
