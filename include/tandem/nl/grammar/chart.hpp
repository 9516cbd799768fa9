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
/// the derivations kept. Each thread keeps the memory of its last parse for its next one
/// (what is past about 16 MiB goes back), so `parse_chart` may run in several threads at once.

#include <algorithm>
#include <cstddef>
#include <cstdint>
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

/// The derivations a parse may keep unless its caller says otherwise: twice what the longest
/// household development command needs (288,580 since the grammar's rules of 2026-12-24).
inline constexpr std::size_t default_chart_budget = 600000;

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
/// full. `clear` is a new generation (the places stay), or a small table again after a large
/// one.
class SlotIndex {
 public:
  SlotIndex() : places_(1024) {}
  /// The slot of `k`, or `fresh` (then recorded as `k`'s) when `k` has none.
  std::uint32_t find_or_add(std::uint64_t k, std::uint32_t fresh, bool& added) {
    if (2 * (size_ + 1) > places_.size()) grow();
    std::size_t i = place(k);
    while (places_[i].generation == generation_ && places_[i].key != k)
      i = (i + 1) & (places_.size() - 1);
    added = places_[i].generation != generation_;
    if (added) {
      places_[i] = {k, fresh, generation_};
      ++size_;
    }
    return places_[i].value;
  }
  void clear() {
    size_ = 0;
    if (places_.size() > (std::size_t{1} << 16) || ++generation_ == 0) {
      places_.assign(1024, {});
      generation_ = 1;
    }
  }

 private:
  struct Place {
    std::uint64_t key = 0;
    std::uint32_t value = 0;
    std::uint32_t generation = 0;  ///< the place is used in this generation only
  };
  std::size_t place(std::uint64_t k) const {
    k ^= k >> 29;
    k *= 0xbf58476d1ce4e5b9ULL;
    k ^= k >> 32;
    return static_cast<std::size_t>(k) & (places_.size() - 1);
  }
  void grow() {
    std::vector<Place> old(places_.size() * 2);
    old.swap(places_);
    for (const Place& x : old)
      if (x.generation == generation_) {
        std::size_t i = place(x.key);
        while (places_[i].generation == generation_) i = (i + 1) & (places_.size() - 1);
        places_[i] = x;
      }
  }
  std::vector<Place> places_;
  std::uint32_t generation_ = 1;
  std::size_t size_ = 0;
};

/// An agenda entry: a derivation and its cost, ordered by cost, then by the order made.
struct Entry {
  double cost = 0;
  std::int32_t id = 0;
};

inline bool before(const Entry& a, const Entry& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.id < b.id);
}

/// A 4-ary min-heap on a vector (the order is total: ids differ).
inline void heap_push(std::vector<Entry>& h, Entry x) {
  std::size_t i = h.size();
  h.push_back(x);
  while (i > 0) {
    const std::size_t parent = (i - 1) / 4;
    if (!before(x, h[parent])) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = x;
}

inline Entry heap_pop(std::vector<Entry>& h) {
  const Entry top = h.front();
  const Entry x = h.back();
  h.pop_back();
  const std::size_t n = h.size();
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t first = 4 * i + 1;
    if (first >= n) break;
    std::size_t m = first;
    const std::size_t last = std::min(first + 4, n);
    for (std::size_t c = first + 1; c < last; ++c)
      if (before(h[c], h[m])) m = c;
    if (!before(h[m], x)) break;
    h[i] = h[m];
    i = m;
  }
  h[i] = x;
  return top;
}

/// The memory of a parse, kept by each thread for its next parse (up to a size).
struct Workspace {
  std::vector<Deriv> ds;
  std::vector<Slot> slots;
  std::vector<double> best;  // max_parses costs per slot
  SlotIndex slot_of;
  std::vector<std::vector<Entry>> agenda;
  // Per position: waiting items per nonterminal, scanners, the nonterminals predicted.
  std::vector<std::unordered_map<int, std::vector<std::int32_t>>> waiting;
  std::vector<std::vector<std::int32_t>> scanning;
  std::vector<std::vector<bool>> predicted;

  /// Empty for `positions` positions; memory past about 16 MiB goes back.
  void reset(std::size_t positions, std::size_t nonterminals) {
    constexpr std::size_t keep = std::size_t{1} << 18;  // derivations
    if (ds.capacity() > keep) {
      std::vector<Deriv>().swap(ds);
      std::vector<Slot>().swap(slots);
      std::vector<double>().swap(best);
      agenda.clear();
    }
    ds.clear();
    slots.clear();
    best.clear();
    slot_of.clear();
    if (agenda.size() < positions) agenda.resize(positions);
    if (waiting.size() < positions) waiting.resize(positions);
    if (scanning.size() < positions) scanning.resize(positions);
    if (predicted.size() < positions) predicted.resize(positions);
    for (std::size_t k = 0; k < positions; ++k) {
      agenda[k].clear();
      waiting[k].clear();
      scanning[k].clear();
      predicted[k].assign(nonterminals, false);
    }
  }
};

/// One chart over one text.
class Chart {
 public:
  Chart(const std::vector<ChartRule>& rules, int terminals, int root,
        const std::vector<LexEdge>& edges, const std::vector<double>& skip_cost,
        std::size_t max_parses, std::size_t budget, Workspace& workspace)
      : rules_(rules),
        edges_(edges),
        skip_(skip_cost),
        terminals_(terminals),
        root_(root),
        n_(skip_cost.size()),
        k_(max_parses),
        budget_(budget),
        ds_(workspace.ds),
        slots_(workspace.slots),
        best_(workspace.best),
        slot_of_(workspace.slot_of),
        agenda_(workspace.agenda),
        waiting_(workspace.waiting),
        scanning_(workspace.scanning),
        predicted_(workspace.predicted),
        workspace_(workspace) {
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
  std::size_t finalised_ = 0;
  std::vector<Deriv>& ds_;
  std::vector<Slot>& slots_;
  std::vector<double>& best_;
  SlotIndex& slot_of_;
  std::vector<std::vector<Entry>>& agenda_;
  std::vector<std::unordered_map<int, std::vector<std::int32_t>>>& waiting_;
  std::vector<std::vector<std::int32_t>>& scanning_;
  std::vector<std::vector<bool>>& predicted_;
  Workspace& workspace_;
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
  heap_push(agenda_[d.pos], {d.cost, static_cast<std::int32_t>(ds_.size() - 1)});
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
  workspace_.reset(n_ + 1, rules_of_.size());
  const auto terms = static_cast<std::size_t>(terminals_);
  predict(root_, 0);
  std::vector<std::int32_t> roots;
  for (std::size_t k = 0; k <= n_; ++k) {
    while (!agenda_[k].empty()) {
      const std::int32_t id = heap_pop(agenda_[k]).id;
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
  thread_local chart_detail::Workspace workspace;
  chart_detail::Chart chart(rules, terminals, root, edges, skip_cost, max_parses, budget,
                            workspace);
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
