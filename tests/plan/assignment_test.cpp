// SPDX-License-Identifier: MIT
/// \file The Hungarian and bottleneck assignments against brute force; the World and Cost
/// concepts on their archetypes; the graph world's distances against Floyd-Warshall.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <tandem/automata/to_dfa.hpp>
#include <tandem/plan.hpp>

#include "support/archetypes.hpp"

namespace assignment_test {

using namespace tandem;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Every injective map of rows to columns: least sum, and least (max, sum of secondary).
struct Brute {
  double best_sum = inf;
  double best_max = inf, best_secondary = inf;
};

Brute brute(const Eigen::MatrixXd& m, const Eigen::MatrixXd& secondary) {
  Brute b;
  std::vector<std::size_t> cols(static_cast<std::size_t>(m.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  const auto rows = static_cast<std::size_t>(m.rows());
  // Permutations of the columns; the first `rows` entries are the chosen ones.
  do {
    double sum = 0, mx = 0, sec = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const double v = m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(cols[r]));
      sum += v;
      mx = std::max(mx, v);
      sec += secondary(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(cols[r]));
    }
    if (!std::isfinite(sum)) continue;
    b.best_sum = std::min(b.best_sum, sum);
    if (mx < b.best_max || (mx == b.best_max && sec < b.best_secondary)) {
      b.best_max = mx;
      b.best_secondary = sec;
    }
  } while (std::next_permutation(cols.begin(), cols.end()));
  return b;
}

}  // namespace

TEST_CASE("Assignment: Hungarian equals brute force on small matrices", "[plan][assignment]") {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 400; ++k) {
    const auto rows = static_cast<Eigen::Index>(1 + rng() % 4);
    const auto cols = rows + static_cast<Eigen::Index>(rng() % 3);
    Eigen::MatrixXd m(rows, cols), s(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r)
      for (Eigen::Index c = 0; c < cols; ++c) {
        m(r, c) = rng() % 5 == 0 ? inf : static_cast<double>(rng() % 10);
        s(r, c) = static_cast<double>(rng() % 10);
      }
    const Brute b = brute(m, s);
    const auto h = plan::hungarian(m);
    INFO("matrix\n" << m);
    if (!std::isfinite(b.best_sum)) {
      CHECK(!h);
      CHECK(!plan::bottleneck_assignment(m, s));
      continue;
    }
    REQUIRE(h);
    CHECK(h->total == Approx(b.best_sum));
    std::vector<std::size_t> used = h->column;
    std::sort(used.begin(), used.end());
    CHECK(std::adjacent_find(used.begin(), used.end()) == used.end());
    const auto bn = plan::bottleneck_assignment(m, s);
    REQUIRE(bn);
    double mx = 0;
    for (std::size_t r = 0; r < bn->column.size(); ++r)
      mx = std::max(mx, m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(bn->column[r])));
    CHECK(mx == b.best_max);
    CHECK(bn->total == Approx(b.best_secondary));
  }
}

TEST_CASE("Assignment: edge cases", "[plan][assignment]") {
  CHECK(plan::hungarian(Eigen::MatrixXd(0, 3))->column.empty());
  CHECK(!plan::hungarian(Eigen::MatrixXd::Zero(3, 2)));  // more rows than columns
  Eigen::MatrixXd all_inf = Eigen::MatrixXd::Constant(2, 2, inf);
  CHECK(!plan::hungarian(all_inf));
  Eigen::MatrixXd m(2, 2);
  m << 1, 2, 3, 100;
  const auto h = plan::hungarian(m);
  REQUIRE(h);
  CHECK(h->column == std::vector<std::size_t>{1, 0});
  CHECK(h->total == 5.0);
}

TEST_CASE("Concepts: the archetypes model World and Cost, incomplete worlds do not",
          "[plan][concepts]") {
  static_assert(plan::World<testing::WorldArchetype>);
  static_assert(plan::World<plan::GraphWorld>);
  static_assert(!plan::World<testing::WorldWithoutTargets>);
  static_assert(!plan::detail::HasTargets<testing::WorldWithoutTargets>);
  static_assert(plan::detail::HasRegionsAt<testing::WorldWithoutTargets>);
  static_assert(!plan::World<int>);
  static_assert(plan::Cost<testing::CostArchetype, testing::WorldArchetype>);
  static_assert(plan::Cost<plan::DefaultCost, plan::GraphWorld>);
  static_assert(!plan::Cost<int, plan::GraphWorld>);
  static_assert(plan::detail::HasAvoidingTravelCost<plan::GraphWorld>);
  static_assert(!plan::detail::HasAvoidingTravelCost<testing::WorldArchetype>);
  // The planner runs on the archetypes: it asks for nothing more than the concepts.
  const testing::WorldArchetype world{};
  plan::Planner<testing::WorldArchetype, testing::CostArchetype> planner{world};
  const auto dfa = automata::to_dfa(ltl::finally(ltl::Formula::ap("p")));
  for (int k = 0; k < 3; ++k) {
    plan::Plan<testing::WorldArchetype::Place> p;
    if (k == 0) p = planner.plan(dfa, plan::Greedy{});
    if (k == 1) p = planner.plan(dfa, plan::Random{1});
    if (k == 2) p = planner.plan(dfa, plan::Optimal{});
    REQUIRE(p);
    CHECK(p.makespan == 3.0);
    CHECK(plan::check_plan(dfa, p));
  }
}

TEST_CASE("Cost terms: the paper's terms and their weighted sums", "[plan][cost]") {
  plan::GraphWorld w;
  for (int i = 0; i < 3; ++i) w.add_place();
  w.add_road(0, 1, 2);
  w.add_road(1, 2, 3);
  w.add_agent("r0", 0);
  w.add_agent("r1", 2);
  std::vector<plan::Assignment<std::size_t>> as(2);
  as[0] = {0, "a", 1, 4.0, 6.0, 7.0, 2.0, 1.0};  // busy until 4 (now is 3)
  as[1] = {1, "b", 0, 0.0, 5.0, 7.0, 5.0, 0.0};
  plan::StepView<plan::GraphWorld> v{w, 3.0, 7.0, as};
  CHECK(plan::makespan()(v) == 7.0);
  CHECK(plan::travel()(v) == 7.0);
  CHECK(plan::mean_travel()(v) == 3.5);
  CHECK(plan::busy_time()(v) == 1.0);
  CHECK(plan::remoteness(std::size_t{2})(v) == (3.0 + 5.0) / 2);  // from places 1 and 0 to 2
  const auto c = 1.0 * plan::makespan() + 0.5 * plan::travel() + 2.0 * plan::busy_time();
  CHECK(c(v) == 7.0 + 3.5 + 2.0);
  const auto paper = plan::paper_cost(std::size_t{2}, 1.0, 2.0, 3.0);
  CHECK(paper(v) == 1.0 + 7.0 + 12.0);
  auto user = plan::term([](const plan::StepView<plan::GraphWorld>& s) { return s.now; });
  CHECK((0.5 * user + plan::makespan())(v) == 1.5 + 7.0);
}

TEST_CASE("GraphWorld: Dijkstra distances equal Floyd-Warshall, avoidance detours",
          "[plan][graph_world]") {
  std::mt19937_64 rng(3);
  const std::size_t n = 12;
  plan::GraphWorld w;
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (std::size_t i = 0; i < n; ++i) {
    w.add_place("p" + std::to_string(i));
    d[i][i] = 0;
  }
  for (int k = 0; k < 20; ++k) {
    const std::size_t a = rng() % n, b = rng() % n;
    const double len = static_cast<double>(1 + rng() % 9);
    w.add_road(a, b, len);
    d[a][b] = std::min(d[a][b], len);
    d[b][a] = std::min(d[b][a], len);
  }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  w.add_agent("slow", 0, false, 0.5);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      CHECK(w.distance(i, j) == d[i][j]);
      CHECK(w.travel_cost(0, i, j) == d[i][j] / 0.5);
    }
  CHECK(w.place("p3") == std::optional<std::size_t>{3});
  CHECK(!w.place("nowhere"));
  CHECK_THROWS_AS(w.add_place("p3"), plan::PlanError);
  // A region on a cut place: avoiding it disconnects, unless it is an end of the path.
  plan::GraphWorld line;
  for (int i = 0; i < 3; ++i) line.add_place();
  line.add_road(0, 1, 1);
  line.add_road(1, 2, 1);
  line.add_region("hall", {1});
  CHECK(line.distance(0, 2) == 2.0);
  CHECK(line.distance(0, 2, {"hall"}) == inf);
  CHECK(line.distance(0, 1, {"hall"}) == 1.0);
  CHECK(line.distance(1, 2, {"hall"}) == 1.0);
  CHECK(line.regions_at(1) == std::vector<std::string>{"hall"});
  CHECK(line.regions_at(0).empty());
  // The grid builder: a wall with one gap.
  auto grid =
      plan::GraphWorld::grid(5, 5, [](std::size_t x, std::size_t y) { return x == 2 && y != 4; });
  CHECK(grid.distance(0, 4) == 4.0 + 8.0);  // down to row 4, across, back up
  CHECK(grid.distance(0, 2) == inf);        // a wall cell has no roads
}

}  // namespace assignment_test
