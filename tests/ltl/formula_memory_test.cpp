// SPDX-License-Identifier: MIT
// Formula memory: a node lives while a handle or a parent refers to it, then it is freed and
// its memory reused; identity, copies, moves and threads keep working through all of it.

#include <cstdint>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/formula.hpp>

namespace formula_memory_test {

using tandem::ltl::Formula;
using tandem::ltl::formula_table_stats;
using tandem::ltl::interned_node_count;
using namespace tandem::ltl;

namespace {

Formula ap(const std::string& name) { return Formula::ap(name); }

/// Formula number i of a family whose members share subformulas: a few propositions, and
/// operators chosen by i (distinct for distinct i up to 2^20).
Formula family(std::uint32_t i) {
  Formula f = ap("m" + std::to_string(i % 5));
  for (std::uint32_t bit = 0; bit < 20; ++bit) {
    const Formula p = ap("m" + std::to_string((i + bit) % 7));
    f = ((i >> bit) & 1U) != 0 ? until(p, f) : next(f) & p;
  }
  return f;
}

}  // namespace

TEST_CASE("Formula memory: a formula no handle refers to is freed, with its subformulas",
          "[ltl][formula][memory]") {
  const std::size_t before = interned_node_count();
  {
    const Formula f = until(ap("mem_a"), finally(ap("mem_b") & next(ap("mem_c"))));
    // mem_a, mem_b, mem_c, X mem_c, mem_b & X mem_c, F(...), and the until.
    CHECK(interned_node_count() == before + 7);
  }
  CHECK(interned_node_count() == before);

  // A subformula kept by a handle outlives the formula it came from, and only it.
  Formula inner;
  {
    const Formula f = finally(ap("mem_d") & ap("mem_e") & ap("mem_f"));
    inner = f[0];
  }
  CHECK(interned_node_count() == before + 4);
  REQUIRE(inner.arity() == 3);
  CHECK(inner[0].ap_name() == "mem_d");
  CHECK(inner[2].ap_name() == "mem_f");
  inner = Formula();
  CHECK(interned_node_count() == before);

  // Constants are never counted or freed.
  {
    const Formula t = Formula::tt();
    const Formula copy = t;
    CHECK(copy.is_tt());
  }
  CHECK(interned_node_count() == before);
}

TEST_CASE("Formula memory: a formula 200,000 deep is freed without recursion",
          "[ltl][formula][memory]") {
  const std::size_t before = interned_node_count();
  {
    Formula f = ap("mem_deep");
    for (int i = 0; i < 200000; ++i) f = next(f);
    CHECK(f.depth() == 200001);
    CHECK(interned_node_count() == before + 200001);
  }  // one release frees the whole chain (a worklist under the table's lock)
  CHECK(interned_node_count() == before);
}

TEST_CASE("Formula memory: building and dropping distinct formulas reuses the memory",
          "[ltl][formula][memory]") {
  // Warm up: the first rounds may take a few fresh ids.
  for (int round = 0; round < 10; ++round)
    (void)until(ap("w"), next(ap("w" + std::to_string(round))));
  const auto start = formula_table_stats();
  for (int round = 0; round < 20000; ++round) {
    const std::string name = "churn" + std::to_string(round);
    const Formula f = until(ap(name), finally(ap("x") & next(ap(name + "_next"))) | ap("y"));
    CHECK(f.tree_size() == 9);
  }
  const auto end = formula_table_stats();
  CHECK(end.live_nodes == start.live_nodes);
  // 20,000 distinct formulas of 9 nodes and 40,000 distinct names went through the table:
  // the memory of the first was used for all the others.
  CHECK(end.peak_nodes <= start.peak_nodes + 16);
}

TEST_CASE("Formula memory: identity holds while ids and memory are reused",
          "[ltl][formula][memory]") {
  Formula a1 = ap("mem_x") & ap("mem_y");
  const std::uint64_t hash = a1.structural_hash();
  a1 = Formula();                               // freed: its id may go to the next node
  const Formula b = ap("mem_z") | ap("mem_w");  // (takes the freed memory)
  const Formula a2 = ap("mem_x") & ap("mem_y");
  CHECK(a2 != b);
  CHECK(a2.structural_hash() == hash);  // the same formula in every run, whatever its memory
  CHECK(a2 == (ap("mem_y") & ap("mem_x")));
  CHECK(b[0].ap_name() == "mem_w");
  CHECK(std::hash<Formula>{}(a2) != std::hash<Formula>{}(b));
}

TEST_CASE("Formula memory: copies, moves and temporaries", "[ltl][formula][memory]") {
  const std::size_t before = interned_node_count();
  {
    Formula f = ap("mem_m") & ap("mem_n");
    Formula g = std::move(f);
    CHECK(f.is_tt());  // NOLINT(bugprone-use-after-move): a moved-from formula is `true`
    CHECK(g.arity() == 2);
    f = g;
    CHECK(f == g);
    const Formula& alias = f;
    f = alias;  // assignment to itself keeps the node
    CHECK(f.arity() == 2);
    Formula h = ap("mem_o");
    h = std::move(f);
    CHECK(h == g);
    CHECK(interned_node_count() == before + 3);  // mem_o was freed by the assignment
  }
  CHECK(interned_node_count() == before);

  // The children of a temporary: the range holds its formula.
  std::vector<std::string> names;
  for (const Formula k : (ap("mem_p") | ap("mem_q") | ap("mem_r")).children())
    names.emplace_back(k.ap_name());
  CHECK(names == std::vector<std::string>{"mem_p", "mem_q", "mem_r"});
  CHECK(interned_node_count() == before);
}

TEST_CASE("Formula memory: building, copying and dropping from several threads",
          "[ltl][formula][memory]") {
  // Half the family is held by this thread (the workers find those nodes); the other half
  // nobody holds, so the workers build, find, free and rebuild the same nodes at once:
  // every lookup that meets a node being freed is exercised. Each result is checked
  // against its structural hash and size from a single-threaded build.
  constexpr std::uint32_t members = 256;
  std::vector<std::uint64_t> hashes;
  std::vector<std::uint32_t> sizes;
  for (std::uint32_t i = 0; i < members; ++i) {
    const Formula f = family(i);
    hashes.push_back(f.structural_hash());
    sizes.push_back(f.tree_size());
  }
  const std::size_t before = interned_node_count();
  std::vector<Formula> held;
  for (std::uint32_t i = 0; i < members; i += 2) held.push_back(family(i));

  std::vector<int> wrong(4, 0);
  std::vector<std::vector<Formula>> handed(4);  // formulas a worker leaves for this thread
  std::vector<std::thread> workers;
  for (std::size_t t = 0; t < 4; ++t) {
    workers.emplace_back([&, t] {
      std::mt19937 rng(static_cast<unsigned>(t));
      for (int k = 0; k < 3000; ++k) {
        const std::uint32_t i = rng() % members;
        const Formula f = family(i);
        if (f.structural_hash() != hashes[i] || f.tree_size() != sizes[i]) ++wrong[t];
        if (i % 2 == 0 && !(f == held[i / 2])) ++wrong[t];
        Formula copy = held[rng() % held.size()];  // copies of shared handles, dropped at once
        const Formula both = copy & f;
        if (!(both == (f & copy))) ++wrong[t];
        if (k % 100 == 0) handed[t].push_back(both);
      }
    });
  }
  for (std::thread& w : workers) w.join();
  for (const int w : wrong) CHECK(w == 0);
  // What the workers handed over is still whole after they ended.
  for (const auto& list : handed) {
    for (const Formula& f : list) {
      REQUIRE(f.op() == Op::conjunction);
      std::uint32_t size = 1;
      for (const Formula k : f.children()) size += k.tree_size();
      CHECK(f.tree_size() == size);
    }
  }
  handed.clear();
  held.clear();
  CHECK(interned_node_count() == before);
}

}  // namespace formula_memory_test
