// SPDX-License-Identifier: MIT
#pragma once
/// \file A weighted Earley chart parser with skipped words: the K cheapest parses of a
/// sequence of lexical edges under a table of weighted rules.
///
/// Symbols are integers: below `terminals` a terminal (a category of lexical edge), from it
/// on a nonterminal. A rule has a weight; a lexical edge a cost; a word may be skipped at
/// its cost between two children of a rule (never before the first child nor after the
/// last, so each skip belongs to one rule), or anywhere by the root. The cost of a parse is
/// the sum of all three. Items are finalised cheapest first per chart position (costs are
/// never negative), as in Knuth's generalisation of Dijkstra's algorithm, and each item
/// keeps its `max_parses` cheapest derivations, so the K best parses come out exactly. No
/// rule may be empty, and the table must have no cycle of unit rules (checked by
/// `check_rules`).
///
/// Cost: the lexical edges are indexed by (position, terminal), so an item waiting for a
/// terminal meets only the edges that fit it; and a derivation is kept only while it can
/// still be one of its item's `max_parses` cheapest at its position (one that cannot would
/// be dropped when finalised, so dropping it when made changes no parse). The budget counts
/// the derivations kept.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/config.hpp>

namespace tandem::nl::grammar {

/// One rule of a chart grammar: `lhs -> rhs` at a cost.
struct ChartRule {
  int lhs = 0;
  std::vector<int> rhs;
  double weight = 0;
};

/// A lexical edge: words [from, to) read as terminal `term` at a cost.
struct LexEdge {
  std::size_t from = 0, to = 0;
  int term = 0;
  double cost = 0;
};

/// A parse tree: a rule over children (subtrees and lexical edges), with skipped words.
struct ParseTree {
  int rule = -1;                     ///< the rule, or -1 for a lexical edge
  int edge = -1;                     ///< the lexical edge (rule == -1)
  std::size_t from = 0, to = 0;      ///< the words it spans
  double cost = 0;                   ///< the cost of the whole subtree
  std::vector<ParseTree> kids;       ///< children in order (terminals are leaves)
  std::vector<std::size_t> skipped;  ///< words skipped between its children
};

/// Thrown when the chart grows past its budget (a text too long or too ambiguous).
class ChartBudgetExceeded : public Error {
  using Error::Error;
};

/// What one parse cost: the derivations kept (what the budget counts).
struct ChartStats {
  std::size_t derivations = 0;  ///< derivations kept (what the budget counts)
  std::size_t finalised = 0;    ///< derivations finalised (the rest were outpriced later)
};

/// The derivations a parse may keep unless its caller says otherwise.
inline constexpr std::size_t default_chart_budget = 400000;

/// The cheapest parses of words [0, `words`) as `root`, at most `max_parses`, cheapest
/// first. `skip_cost[i]` is the cost of skipping word i. Throws `ChartBudgetExceeded` when
/// more than `budget` derivations would be kept; `stats`, when given, gets the count.
std::vector<ParseTree> parse_chart(const std::vector<ChartRule>& rules, int terminals, int root,
                                   const std::vector<LexEdge>& edges,
                                   const std::vector<double>& skip_cost, std::size_t max_parses,
                                   std::size_t budget = default_chart_budget,
                                   ChartStats* stats = nullptr);

/// Throws `Error` naming a rule that is empty or a cycle of unit rules.
void check_rules(const std::vector<ChartRule>& rules, int terminals);

// Implementation

namespace chart_detail {

struct Deriv {
  double cost = 0;
  std::int32_t rule = 0;
  std::int32_t dot = 0;
  std::uint32_t origin = 0, pos = 0;
  std::int32_t prev = -1;   ///< the derivation before the last step
  std::int32_t child = -1;  ///< the completed child of the last step
  std::int32_t edge = -1;   ///< the edge of the last step
  std::uint32_t slot = 0;   ///< its item at its position (set when it is kept)
  bool skip = false;
};

/// One item (rule, dot, origin) at one position: how many of its derivations were finalised,
/// and the costs of its cheapest kept ones (`max_parses` places from `offset` in
/// `Chart::best_`).
struct Slot {
  std::size_t finalised = 0;
  std::size_t offset = 0;
  std::size_t kept = 0;
};

/// An item at a position as one key: rule, dot, origin, position in 24, 8, 16 and 16 bits.
inline std::uint64_t key(std::int32_t rule, std::int32_t dot, std::uint32_t origin,
                         std::uint32_t pos) {
  return (static_cast<std::uint64_t>(rule) << 40) | (static_cast<std::uint64_t>(dot) << 32) |
         (static_cast<std::uint64_t>(origin) << 16) | static_cast<std::uint64_t>(pos);
}

/// The slots by key: open addressing, linear probing, a power of two places, at most half
/// full.
class SlotIndex {
 public:
  SlotIndex() : keys_(1024, empty), values_(1024) {}
  /// The slot of `k`, or `fresh` (then recorded as `k`'s) when `k` has none.
  std::uint32_t find_or_add(std::uint64_t k, std::uint32_t fresh, bool& added) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t i = place(k);
    while (keys_[i] != empty && keys_[i] != k) i = (i + 1) & (keys_.size() - 1);
    added = keys_[i] == empty;
    if (added) {
      keys_[i] = k;
      values_[i] = fresh;
      ++size_;
    }
    return values_[i];
  }

 private:
  static constexpr std::uint64_t empty = ~std::uint64_t{0};
  std::size_t place(std::uint64_t k) const {
    k ^= k >> 29;
    k *= 0xbf58476d1ce4e5b9ULL;
    k ^= k >> 32;
    return static_cast<std::size_t>(k) & (keys_.size() - 1);
  }
  void grow() {
    std::vector<std::uint64_t> keys(keys_.size() * 2, empty);
    std::vector<std::uint32_t> values(keys.size());
    keys_.swap(keys);
    values_.swap(values);
    for (std::size_t j = 0; j < keys.size(); ++j)
      if (keys[j] != empty) {
        std::size_t i = place(keys[j]);
        while (keys_[i] != empty) i = (i + 1) & (keys_.size() - 1);
        keys_[i] = keys[j];
        values_[i] = values[j];
      }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t size_ = 0;
};

/// One chart over one text.
class Chart {
 public:
  Chart(const std::vector<ChartRule>& rules, int terminals, int root,
        const std::vector<LexEdge>& edges, const std::vector<double>& skip_cost,
        std::size_t max_parses, std::size_t budget)
      : rules_(rules),
        edges_(edges),
        skip_(skip_cost),
        terminals_(terminals),
        root_(root),
        n_(skip_cost.size()),
        k_(max_parses),
        budget_(budget) {
    if (rules.size() >= (std::size_t{1} << 24) || n_ >= (std::size_t{1} << 16))
      throw Error("chart parser: at most 2^24 rules and 2^16 words (" +
                  std::to_string(rules.size()) + " rules, " + std::to_string(n_) + " words)");
    for (std::size_t r = 0; r < rules.size(); ++r) {
      if (rules[r].rhs.size() >= 256)
        throw Error("chart parser: rule " + std::to_string(r) + " has more than 255 symbols");
      const auto lhs = static_cast<std::size_t>(rules[r].lhs - terminals);
      if (rules_of_.size() <= lhs) rules_of_.resize(lhs + 1);
      rules_of_[lhs].push_back(static_cast<std::int32_t>(r));
    }
    // The edges by (position, terminal), in their order: edge_order_[edge_first_[k * T + t]
    // .. edge_first_[k * T + t + 1]) are the edges from k read as t.
    const auto terms = static_cast<std::size_t>(terminals);
    edge_first_.assign((n_ + 1) * terms + 1, 0);
    for (const LexEdge& e : edges) {
      TANDEM_ASSERT(e.from < e.to && e.to <= n_ && e.term >= 0 && e.term < terminals);
      ++edge_first_[e.from * terms + static_cast<std::size_t>(e.term) + 1];
    }
    for (std::size_t i = 1; i < edge_first_.size(); ++i) edge_first_[i] += edge_first_[i - 1];
    edge_order_.resize(edges.size());
    std::vector<std::size_t> fill(edge_first_.begin(), edge_first_.end() - 1);
    for (std::size_t e = 0; e < edges.size(); ++e)
      edge_order_[fill[edges[e].from * terms + static_cast<std::size_t>(edges[e].term)]++] = e;
  }

  /// The finalised root derivations over the whole text, cheapest first.
  std::vector<std::int32_t> run();

  const std::vector<Deriv>& derivations() const { return ds_; }
  std::size_t finalised() const { return finalised_; }

 private:
  void push(Deriv d);
  void predict(int sym, std::size_t k);

  const std::vector<ChartRule>& rules_;
  const std::vector<LexEdge>& edges_;
  const std::vector<double>& skip_;
  int terminals_, root_;
  std::size_t n_, k_, budget_;
  std::vector<std::vector<std::int32_t>> rules_of_;
  std::vector<std::size_t> edge_first_, edge_order_;
  std::vector<Deriv> ds_;
  std::size_t finalised_ = 0;
  std::vector<Slot> slots_;
  std::vector<double> best_;  // k_ costs per slot
  SlotIndex slot_of_;
  using Entry = std::pair<double, std::int32_t>;
  std::vector<std::priority_queue<Entry, std::vector<Entry>, std::greater<>>> agenda_;
  // Per position: waiting items per nonterminal, scanners, the nonterminals predicted.
  std::vector<std::unordered_map<int, std::vector<std::int32_t>>> waiting_;
  std::vector<std::vector<std::int32_t>> scanning_;
  std::vector<std::vector<bool>> predicted_;
};

// Keeps `d` unless its item at its position has `k_` kept derivations as cheap: a derivation
// made later at the same cost is finalised later, so it would be dropped then.
inline void Chart::push(Deriv d) {
  bool added = false;
  const std::uint32_t slot = slot_of_.find_or_add(key(d.rule, d.dot, d.origin, d.pos),
                                                  static_cast<std::uint32_t>(slots_.size()), added);
  if (added) {
    slots_.push_back({0, best_.size(), 0});
    best_.resize(best_.size() + k_);
  }
  Slot& s = slots_[slot];
  double* costs = best_.data() + s.offset;
  if (s.kept < k_) {
    costs[s.kept++] = d.cost;
  } else {
    double* worst = std::max_element(costs, costs + k_);
    if (d.cost >= *worst) return;
    *worst = d.cost;
  }
  if (ds_.size() >= budget_)
    throw ChartBudgetExceeded("the sentence is too long or too ambiguous for the grammar (over " +
                              std::to_string(budget_) +
                              " partial parses); say it in shorter sentences");
  d.slot = slot;
  ds_.push_back(d);
  agenda_[d.pos].emplace(d.cost, static_cast<std::int32_t>(ds_.size() - 1));
}

inline void Chart::predict(int sym, std::size_t k) {
  const auto nt = static_cast<std::size_t>(sym - terminals_);
  if (nt >= rules_of_.size() || predicted_[k][nt]) return;
  predicted_[k][nt] = true;
  for (std::int32_t r : rules_of_[nt]) {
    Deriv d;
    d.cost = rules_[static_cast<std::size_t>(r)].weight;
    d.rule = r;
    d.origin = d.pos = static_cast<std::uint32_t>(k);
    push(d);
  }
}

inline std::vector<std::int32_t> Chart::run() {
  ds_.reserve(1024);
  slots_.reserve(1024);
  best_.reserve(1024 * k_);
  agenda_.resize(n_ + 1);
  waiting_.resize(n_ + 1);
  scanning_.resize(n_ + 1);
  predicted_.assign(n_ + 1, std::vector<bool>(rules_of_.size(), false));
  const auto terms = static_cast<std::size_t>(terminals_);
  predict(root_, 0);
  std::vector<std::int32_t> roots;
  for (std::size_t k = 0; k <= n_; ++k) {
    while (!agenda_[k].empty()) {
      const std::int32_t id = agenda_[k].top().second;
      agenda_[k].pop();
      const Deriv d = ds_[static_cast<std::size_t>(id)];
      std::size_t& count = slots_[d.slot].finalised;
      if (count >= k_) continue;
      ++count;
      ++finalised_;
      const ChartRule& rule = rules_[static_cast<std::size_t>(d.rule)];
      const bool complete = static_cast<std::size_t>(d.dot) == rule.rhs.size();
      const bool is_root = rule.lhs == root_;
      if (complete) {
        if (is_root && d.origin == 0 && k == n_) roots.push_back(id);
        if (auto it = waiting_[d.origin].find(rule.lhs); it != waiting_[d.origin].end()) {
          const std::vector<std::int32_t>& ws = it->second;
          for (std::size_t i = 0; i < ws.size(); ++i) {
            Deriv next = ds_[static_cast<std::size_t>(ws[i])];
            next.cost += d.cost;
            ++next.dot;
            next.pos = static_cast<std::uint32_t>(k);
            next.prev = ws[i];
            next.child = id;
            next.edge = -1;
            next.skip = false;
            push(next);
          }
        }
      } else {
        const int sym = rule.rhs[static_cast<std::size_t>(d.dot)];
        if (sym >= terminals_) {
          waiting_[k][sym].push_back(id);
          predict(sym, k);
        } else {
          scanning_[k].push_back(id);
        }
      }
      if (k < n_ && ((d.dot > 0 && !complete) || is_root)) {
        Deriv next = d;
        next.cost += skip_[k];
        next.pos = static_cast<std::uint32_t>(k + 1);
        next.prev = id;
        next.child = next.edge = -1;
        next.skip = true;
        push(next);
      }
    }
    for (std::int32_t id : scanning_[k]) {
      const Deriv d = ds_[static_cast<std::size_t>(id)];
      const auto sym = static_cast<std::size_t>(
          rules_[static_cast<std::size_t>(d.rule)].rhs[static_cast<std::size_t>(d.dot)]);
      for (std::size_t j = edge_first_[k * terms + sym]; j < edge_first_[k * terms + sym + 1];
           ++j) {
        const std::size_t e = edge_order_[j];
        Deriv next = d;
        next.cost += edges_[e].cost;
        ++next.dot;
        next.pos = static_cast<std::uint32_t>(edges_[e].to);
        next.prev = id;
        next.child = -1;
        next.edge = static_cast<std::int32_t>(e);
        next.skip = false;
        push(next);
      }
    }
  }
  return roots;
}

inline void build(const std::vector<Deriv>& ds, std::int32_t id, const std::vector<LexEdge>& edges,
                  ParseTree& out) {
  const Deriv& top = ds[static_cast<std::size_t>(id)];
  out.rule = top.rule;
  out.cost = top.cost;
  out.to = top.pos;
  out.from = top.origin;
  for (std::int32_t d = id; d >= 0; d = ds[static_cast<std::size_t>(d)].prev) {
    const Deriv& x = ds[static_cast<std::size_t>(d)];
    if (x.skip) {
      out.skipped.push_back(x.pos - 1);
    } else if (x.child >= 0) {
      out.kids.emplace_back();
      build(ds, x.child, edges, out.kids.back());
    } else if (x.edge >= 0) {
      ParseTree leaf;
      leaf.edge = x.edge;
      leaf.from = edges[static_cast<std::size_t>(x.edge)].from;
      leaf.to = edges[static_cast<std::size_t>(x.edge)].to;
      leaf.cost = edges[static_cast<std::size_t>(x.edge)].cost;
      out.kids.push_back(std::move(leaf));
    }
  }
  std::reverse(out.kids.begin(), out.kids.end());
  std::reverse(out.skipped.begin(), out.skipped.end());
}

}  // namespace chart_detail

inline std::vector<ParseTree> parse_chart(const std::vector<ChartRule>& rules, int terminals,
                                          int root, const std::vector<LexEdge>& edges,
                                          const std::vector<double>& skip_cost,
                                          std::size_t max_parses, std::size_t budget,
                                          ChartStats* stats) {
  if (stats != nullptr) *stats = {};
  if (max_parses == 0) return {};
  chart_detail::Chart chart(rules, terminals, root, edges, skip_cost, max_parses, budget);
  const std::vector<std::int32_t> roots = chart.run();
  if (stats != nullptr) {
    stats->derivations = chart.derivations().size();
    stats->finalised = chart.finalised();
  }
  std::vector<ParseTree> out;
  for (std::int32_t id : roots) {
    if (out.size() == max_parses) break;
    out.emplace_back();
    chart_detail::build(chart.derivations(), id, edges, out.back());
  }
  return out;
}

inline void check_rules(const std::vector<ChartRule>& rules, int terminals) {
  // Unit rules A -> B as a graph; a cycle would let an item derive itself at no length.
  std::unordered_map<int, std::vector<int>> unit;
  for (std::size_t r = 0; r < rules.size(); ++r) {
    if (rules[r].rhs.empty()) throw Error("chart grammar: rule " + std::to_string(r) + " is empty");
    if (rules[r].weight < 0)
      throw Error("chart grammar: rule " + std::to_string(r) + " has a negative weight");
    if (rules[r].rhs.size() == 1 && rules[r].rhs[0] >= terminals)
      unit[rules[r].lhs].push_back(rules[r].rhs[0]);
  }
  for (const auto& [start, _] : unit) {
    std::vector<int> todo{start}, seen;
    while (!todo.empty()) {
      const int s = todo.back();
      todo.pop_back();
      auto it = unit.find(s);
      if (it == unit.end()) continue;
      for (int t : it->second) {
        if (t == start)
          throw Error("chart grammar: a cycle of unit rules through symbol " +
                      std::to_string(start));
        if (std::find(seen.begin(), seen.end(), t) == seen.end()) {
          seen.push_back(t);
          todo.push_back(t);
        }
      }
    }
  }
}

}  // namespace tandem::nl::grammar
