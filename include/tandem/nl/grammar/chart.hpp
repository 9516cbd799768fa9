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
/// Prediction is static: before position k is read, every rule is predicted there, in the
/// order of the table, whose left side may be waited for at k (a symbol after the first of
/// some rule; the root at 0; the first symbol of a root's rule, whose items skip words
/// before it; the first symbols of the rules of those) and whose first symbol can begin
/// with an edge at k (or with skipped words: the root). The items are those of predicting
/// on demand, and some that nothing waits for; what is made no longer depends on the order
/// in which other derivations were finalised, which is what makes the limit below exact.
///
/// Cost: the lexical edges are indexed by (position, terminal), so an item waiting for a
/// terminal meets only the edges that fit it; a derivation is kept only while it can still
/// be one of its item's `max_parses` cheapest at its position (one that cannot would be
/// dropped when finalised, so dropping it when made changes no parse); and a derivation is
/// dropped when no parse through it can cost at most a limit: its cost, plus the least cost
/// of what lies before its item, plus the least cost of covering the words after its position
/// (each word read by an edge or skipped), plus the least rule weight of the symbols its rule
/// still needs, is more. What lies before an item is known exactly once the position it
/// begins at is closed (its agenda empty, every item that waits there known): the least, over
/// the items waiting there for its symbol, of what lies before them, their cost and the least
/// weight of the rest of their rule (`Chart::close`); until then it is the least cost of
/// covering the words before it.
/// A derivation waiting for a nonterminal keeps what that check needs of its next step, so
/// that a completion's many steps that fail it are dropped without reading the derivations.
/// The limit starts a little above the least cost of any parse and is raised (at last to
/// none) until `max_parses` parses cost at most it; every parse within the limit is then
/// found exactly as without one (a dropped derivation is dearer than every kept one of its
/// item, and nothing a kept one does depends on a dropped one). The budget counts the
/// derivations kept in one round. Each thread keeps the memory of its last parse and the
/// tables of its last grammar for its next parse (what is past about 16 MiB goes back), so
/// `parse_chart` may run in several threads at once.
///
/// The rules and the tables the chart builds of them are in chart_rules.hpp; its memory (the
/// derivations, the items' index, the agenda, the workspace) in chart_memory.hpp.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <tandem/config.hpp>
#include <tandem/nl/grammar/chart_memory.hpp>
#include <tandem/nl/grammar/chart_rules.hpp>

namespace tandem::nl::grammar {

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
  std::size_t derivations = 0;  ///< derivations kept, in the round that kept most (the budget's)
  std::size_t finalised = 0;    ///< derivations finalised (the rest were outpriced later)
  std::size_t pruned = 0;       ///< derivations the last round's limit dropped
  std::size_t rounds = 0;       ///< charts run (a parse takes several, see `parse_chart`)
};

/// The derivations a round of a parse may keep unless its caller says otherwise: a little
/// more than the longest navigation development paraphrase needs (189,452; the longest
/// household development command needs 14,809).
inline constexpr std::size_t default_chart_budget = 250000;

/// The cheapest parses of words [0, `words`) as `root`, at most `max_parses`, cheapest
/// first. `skip_cost[i]` is the cost of skipping word i. Throws `ChartBudgetExceeded` when
/// more than `budget` derivations would be kept; `stats`, when given, gets the count.
std::vector<ParseTree> parse_chart(const std::vector<ChartRule>& rules, int terminals, int root,
                                   const std::vector<LexEdge>& edges,
                                   const std::vector<double>& skip_cost, std::size_t max_parses,
                                   std::size_t budget = default_chart_budget,
                                   ChartStats* stats = nullptr);

// Implementation

namespace chart_detail {

/// One chart over one text, under a limit on the cost of the parses it may find.
class Chart {
 public:
  Chart(const Tables& tables, const std::vector<LexEdge>& edges,
        const std::vector<double>& skip_cost, std::size_t budget, Workspace& workspace)
      : tables_(tables),
        rules_(tables.rules),
        edges_(edges),
        skip_(skip_cost),
        terminals_(tables.terminals),
        root_(tables.root),
        n_(skip_cost.size()),
        budget_(budget),
        ds_(workspace.ds),
        slots_(workspace.slots),
        best_(workspace.best),
        slot_of_(workspace.slot_of),
        agenda_(workspace.agenda),
        scanning_(workspace.scanning),
        before_(workspace.before),
        after_(workspace.after),
        gap_(workspace.gap),
        left_(workspace.left),
        nts_(workspace.nonterminals()),
        workspace_(workspace) {
    if (n_ >= (std::size_t{1} << 16))
      throw Error("chart parser: at most 2^16 words (" + std::to_string(n_) + " words)");
    // The edges by (position, terminal), in their order: edge_order_[edge_first_[k * T + t]
    // .. edge_first_[k * T + t + 1]) are the edges from k read as t.
    const auto terms = static_cast<std::size_t>(terminals_);
    edge_first_.assign((n_ + 1) * terms + 1, 0);
    for (const LexEdge& e : edges) {
      TANDEM_ASSERT(e.from < e.to && e.to <= n_ && e.term >= 0 && e.term < terminals_);
      ++edge_first_[e.from * terms + static_cast<std::size_t>(e.term) + 1];
    }
    for (std::size_t i = 1; i < edge_first_.size(); ++i) edge_first_[i] += edge_first_[i - 1];
    edge_order_.resize(edges.size());
    std::vector<std::size_t> fill(edge_first_.begin(), edge_first_.end() - 1);
    for (std::size_t e = 0; e < edges.size(); ++e)
      edge_order_[fill[edges[e].from * terms + static_cast<std::size_t>(edges[e].term)]++] = e;
  }

  /// The least cost of any parse (the words covered as cheaply as they can be, and the root's
  /// least rule weight); fills the per-position bounds the limit is checked with.
  double least_parse() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    before_.assign(n_ + 1, inf);
    after_.assign(n_ + 1, inf);
    before_[0] = 0;
    const auto terms = static_cast<std::size_t>(terminals_);
    for (std::size_t k = 0; k < n_; ++k) {
      before_[k + 1] = std::min(before_[k + 1], before_[k] + skip_[k]);
      for (std::size_t j = edge_first_[k * terms]; j < edge_first_[(k + 1) * terms]; ++j) {
        const LexEdge& e = edges_[edge_order_[j]];
        before_[e.to] = std::min(before_[e.to], before_[k] + e.cost);
      }
    }
    after_[n_] = 0;
    for (std::size_t k = n_; k-- > 0;) {
      after_[k] = skip_[k] + after_[k + 1];
      for (std::size_t j = edge_first_[k * terms]; j < edge_first_[(k + 1) * terms]; ++j) {
        const LexEdge& e = edges_[edge_order_[j]];
        after_[k] = std::min(after_[k], e.cost + after_[e.to]);
      }
    }
    // The words from k to where the symbol can begin are skipped (a rule's next child
    // begins where an edge it can begin with does, or anywhere for the root and its like).
    // Stored by position, then symbol: the symbols a completion's waiters need at one
    // position lie together.
    const std::size_t symbols = tables_.symbols;
    gap_.assign(symbols * (n_ + 1), inf);
    for (std::int32_t x : tables_.begin_anywhere)
      for (std::size_t k = 0; k <= n_; ++k)
        gap_[k * symbols + static_cast<std::size_t>(x)] = after_[k];
    for (std::size_t k = 0; k < n_; ++k)
      for (std::size_t t = 0; t < terms; ++t)
        if (edge_first_[k * terms + t] != edge_first_[k * terms + t + 1])
          for (std::int32_t x : tables_.begun_by[t])
            gap_[k * symbols + static_cast<std::size_t>(x)] = after_[k];
    for (std::size_t k = n_; k-- > 0;)
      for (std::size_t x = 0; x < symbols; ++x) {
        double& g = gap_[k * symbols + x];
        g = std::min(g, skip_[k] + gap_[(k + 1) * symbols + x]);
      }
    return after_[0] + tables_.root_least;
  }

  /// The finalised root derivations over the whole text, cheapest first, of the parses that
  /// may cost at most `limit` (and a hair more), keeping the `max_parses` cheapest
  /// derivations of each item; `least_parse` must have been called. `record`: the steps are
  /// kept for `guide_from`; `guided`: the outside costs of the last `guide_from` bound the
  /// derivations (an item it does not have has none within its limit, which is at least
  /// `limit`).
  std::vector<std::int32_t> run(double limit, std::size_t max_parses, bool record = false,
                                bool guided = false);

  /// The outside cost of every item of the last run (which recorded its steps and kept one
  /// derivation an item), for the guided runs after it.
  void guide_from(const std::vector<std::int32_t>& roots);

  const std::vector<Deriv>& derivations() const { return ds_; }
  std::size_t finalised() const { return finalised_; }
  std::size_t pruned() const { return pruned_; }

 private:
  void push(Deriv d);
  void predict(std::size_t k);
  void close(std::size_t k);
  /// The least cost of what lies outside an item of `rule` from `origin` before it and of
  /// the rule weights its ancestors still need: exact once `origin` is closed, the least cost
  /// of covering the words before it until then.
  double left(std::int32_t rule, std::uint32_t origin) const {
    if (origin >= closed_) return before_[origin];
    return left_[origin * nts_ +
                 static_cast<std::size_t>(rules_[static_cast<std::size_t>(rule)].lhs - terminals_)];
  }

  const Tables& tables_;
  const std::vector<ChartRule>& rules_;
  const std::vector<LexEdge>& edges_;
  const std::vector<double>& skip_;
  int terminals_, root_;
  std::size_t n_, k_ = 1, budget_;
  double limit_ = 0;
  bool record_ = false, guided_ = false;
  std::vector<std::size_t> edge_first_, edge_order_;
  std::size_t finalised_ = 0, pruned_ = 0;
  std::vector<Deriv>& ds_;
  std::vector<Slot>& slots_;
  std::vector<double>& best_;
  SlotIndex& slot_of_;
  std::vector<Agenda>& agenda_;
  std::vector<std::vector<std::int32_t>>& scanning_;
  std::vector<double>& before_;
  std::vector<double>& after_;
  std::vector<double>& gap_;
  std::vector<double>& left_;
  std::size_t nts_, closed_ = 0;
  Workspace& workspace_;
};

// Drops `d` when no parse through it can cost at most the limit, or when its item at its
// position has `k_` kept derivations as cheap (a derivation made later at the same cost is
// finalised later, so it would be dropped then); keeps it otherwise.
inline void Chart::push(Deriv d) {
  const std::uint64_t k = key(d.rule, d.dot, d.origin, d.pos);
  double bound = 0;
  if (guided_) {
    const std::uint32_t g = workspace_.guide_of.find(k);
    bound = g == SlotIndex::none ? limit_ + 1 : d.cost + workspace_.guide[g];
  } else {
    const std::vector<int>& rhs = rules_[static_cast<std::size_t>(d.rule)].rhs;
    const auto dot = static_cast<std::size_t>(d.dot);
    const double tail = dot == rhs.size() ? after_[d.pos]
                                          : gap_[static_cast<std::size_t>(d.pos) * tables_.symbols +
                                                 static_cast<std::size_t>(rhs[dot])];
    bound = left(d.rule, d.origin) + d.cost + tables_.rest_of(d.rule, d.dot) + tail;
  }
  if (bound > limit_) {
    ++pruned_;
    return;
  }
  bool added = false;
  const std::uint32_t slot =
      slot_of_.find_or_add(k, static_cast<std::uint32_t>(slots_.size()), added);
  if (added) {
    slots_.push_back({});
    best_.resize(best_.size() + k_);
  }
  if (record_ && d.prev >= 0) {
    const Deriv& prev = ds_[static_cast<std::size_t>(d.prev)];
    Step step{slot, prev.slot, SlotIndex::none, d.cost, prev.cost, 0};
    if (d.child >= 0) {
      step.child = ds_[static_cast<std::size_t>(d.child)].slot;
      step.child_cost = ds_[static_cast<std::size_t>(d.child)].cost;
    }
    workspace_.steps.push_back(step);
  }
  Slot& s = slots_[slot];
  double* costs = best_.data() + static_cast<std::size_t>(slot) * k_;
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
  agenda_[d.pos].push({d.cost, static_cast<std::int32_t>(ds_.size() - 1)});
}

// Predicts at `k`, in the order of the table, the rules that may be waited for there and can
// begin there.
inline void Chart::predict(std::size_t k) {
  const auto terms = static_cast<std::size_t>(terminals_);
  const std::vector<char>& wanted = k == 0 ? tables_.wanted_first : tables_.wanted_later;
  auto& mark = workspace_.mark;
  auto& cand = workspace_.candidates;
  cand.clear();
  const auto stamp = static_cast<std::uint32_t>(k + 1);
  auto consider = [&](std::int32_t r) {
    auto& m = mark[static_cast<std::size_t>(r)];
    if (m == stamp) return;
    m = stamp;
    if (wanted[static_cast<std::size_t>(rules_[static_cast<std::size_t>(r)].lhs - terminals_)] != 0)
      cand.push_back(r);
  };
  for (std::int32_t r : tables_.start_anywhere) consider(r);
  if (k < n_)
    for (std::size_t t = 0; t < terms; ++t)
      if (edge_first_[k * terms + t] != edge_first_[k * terms + t + 1])
        for (std::int32_t r : tables_.starts_with[t]) consider(r);
  std::sort(cand.begin(), cand.end());
  for (std::int32_t r : cand) {
    Deriv d;
    d.cost = rules_[static_cast<std::size_t>(r)].weight;
    d.rule = r;
    d.origin = d.pos = static_cast<std::uint32_t>(k);
    push(d);
  }
}

// Closes position `k` (its agenda is empty: every item that waits there is known): the left
// cost of each nonterminal from `k` is the least, over the items waiting for it there, of
// their left cost, their cost and the least weight of the rest of their rule. An item that
// begins at `k` itself waits with a left cost from `k` too (a left corner), so the costs are
// relaxed until they settle (they are never negative). The items from `k` made later (by
// scanning at `k`, by completions past it) are bounded by these costs; so are their steps
// checked from their waiters.
inline void Chart::close(std::size_t k) {
  double* out = left_.data() + k * nts_;
  auto& corners = workspace_.corners;
  corners.clear();
  const std::int32_t* lists = workspace_.waiting.data() + k * nts_;
  for (std::size_t x = 0; x < nts_; ++x) {
    if (lists[x] < 0) continue;
    for (Waiter& w : workspace_.waiters[static_cast<std::size_t>(lists[x])]) {
      const Deriv& d = ds_[static_cast<std::size_t>(w.id)];
      if (d.origin == k) {
        corners.push_back(
            {&w, x,
             static_cast<std::size_t>(rules_[static_cast<std::size_t>(d.rule)].lhs - terminals_)});
        continue;
      }
      out[x] = std::min(out[x], w.before + w.cost + w.rest);
    }
  }
  for (bool changed = !corners.empty(); changed;) {
    changed = false;
    for (const Corner& c : corners) {
      const double via = out[c.lhs] + c.waiter->cost + c.waiter->rest;
      if (via < out[c.wanted]) {
        out[c.wanted] = via;
        changed = true;
      }
    }
  }
  for (const Corner& c : corners) c.waiter->before = out[c.lhs];
  closed_ = k + 1;
}

inline void Chart::guide_from(const std::vector<std::int32_t>& roots) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double>& out = workspace_.guide;
  out.assign(slots_.size(), inf);
  for (std::int32_t id : roots) out[ds_[static_cast<std::size_t>(id)].slot] = 0;
  // The steps make a graph without cycles; relax it, latest step first, until it settles.
  const std::vector<Step>& steps = workspace_.steps;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = steps.size(); i-- > 0;) {
      const Step& x = steps[i];
      if (out[x.head] == inf) continue;
      const double through = out[x.head] + x.cost;
      if (through - x.prev_cost < out[x.prev]) {
        out[x.prev] = through - x.prev_cost;
        changed = true;
      }
      if (x.child != SlotIndex::none && through - x.child_cost < out[x.child]) {
        out[x.child] = through - x.child_cost;
        changed = true;
      }
    }
  }
  // The items of this round become the guide's; the next round starts a new index.
  std::swap(workspace_.guide_of, slot_of_);
}

inline std::vector<std::int32_t> Chart::run(double limit, std::size_t max_parses, bool record,
                                            bool guided) {
  k_ = max_parses;
  record_ = record;
  guided_ = guided;
  workspace_.reset(n_ + 1);
  limit_ = limit + 1e-9 * (1 + limit);
  finalised_ = pruned_ = 0;
  closed_ = 0;
  if (!guided) {
    left_.assign((n_ + 1) * nts_, std::numeric_limits<double>::infinity());
    left_[static_cast<std::size_t>(root_ - terminals_)] = 0;  // the root from 0 has no outside
  }
  const auto terms = static_cast<std::size_t>(terminals_);
  std::vector<std::int32_t> roots;
  for (std::size_t k = 0; k <= n_; ++k) {
    predict(k);
    while (!agenda_[k].empty()) {
      const std::int32_t id = agenda_[k].pop().id;
      const Deriv d = ds_[static_cast<std::size_t>(id)];
      std::uint32_t& count = slots_[d.slot].finalised;
      if (count >= k_) continue;
      ++count;
      ++finalised_;
      const ChartRule& rule = rules_[static_cast<std::size_t>(d.rule)];
      const bool complete = static_cast<std::size_t>(d.dot) == rule.rhs.size();
      const bool is_root = rule.lhs == root_;
      if (complete) {
        if (is_root && d.origin == 0 && k == n_) roots.push_back(id);
        if (const std::vector<Waiter>* waiters =
                workspace_.waiters_at(d.origin, static_cast<std::size_t>(rule.lhs - terminals_))) {
          // The bound `push` checks first, from the waiter alone (most steps fail it); a
          // guided bound is never below it.
          const double* tail_of = gap_.data() + k * tables_.symbols;
          for (const Waiter& w : *waiters) {
            const double cost = w.cost + d.cost;
            const double tail = w.next < 0 ? after_[k] : tail_of[static_cast<std::size_t>(w.next)];
            if (w.before + cost + w.rest + tail > limit_) {
              ++pruned_;
              continue;
            }
            Deriv next = ds_[static_cast<std::size_t>(w.id)];
            next.cost = cost;
            ++next.dot;
            next.pos = static_cast<std::uint32_t>(k);
            next.prev = w.id;
            next.child = id;
            next.edge = -1;
            push(next);
          }
        }
      } else {
        const int sym = rule.rhs[static_cast<std::size_t>(d.dot)];
        if (sym >= terminals_) {
          const auto after = static_cast<std::size_t>(d.dot) + 1;
          workspace_.waiters_for(k, static_cast<std::size_t>(sym - terminals_))
              .push_back({left(d.rule, d.origin), d.cost, tables_.rest_of(d.rule, d.dot + 1),
                          after < rule.rhs.size() ? rule.rhs[after] : -1, id});
        } else
          scanning_[k].push_back(id);
      }
      if (k < n_ && ((d.dot > 0 && !complete) || is_root)) {
        Deriv next = d;
        next.cost += skip_[k];
        next.pos = static_cast<std::uint32_t>(k + 1);
        next.prev = id;
        next.child = -1;
        next.edge = skip_step;
        push(next);
      }
    }
    if (!guided_) close(k);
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
    if (x.edge == skip_step) {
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

/// The limits the rounds try: above the least cost of any parse for the cheapest parse, then
/// above the cheapest parse's cost for `max_parses` of them; the last of each is none. The
/// least cost counts no rule weight but the root's, so the cheapest parse lies about 0.3 a
/// word above it (up to 31 on the development sentences): the slacks double up to 80 before
/// the round with no limit, which keeps every derivation and cost a long sentence most of its
/// time (the development sets' derivations: navigation 10.7 to 7.2 million, household
/// commands and preferences 1.76 to 1.52 million; the same parses, a round is exact for any
/// limit).
inline constexpr double cheapest_slack[] = {4.0, 10.0, 20.0, 40.0, 80.0};
inline constexpr double parses_slack[] = {0.6, 2.5, 8.0};

}  // namespace chart_detail

inline std::vector<ParseTree> parse_chart(const std::vector<ChartRule>& rules, int terminals,
                                          int root, const std::vector<LexEdge>& edges,
                                          const std::vector<double>& skip_cost,
                                          std::size_t max_parses, std::size_t budget,
                                          ChartStats* stats) {
  using chart_detail::cheapest_slack;
  using chart_detail::parses_slack;
  if (stats != nullptr) *stats = {};
  if (max_parses == 0) return {};
  thread_local chart_detail::Workspace workspace;
  if (!workspace.tables.same(rules, terminals, root)) {
    workspace.tables = {};
    workspace.tables.build(rules, terminals, root);
  }
  constexpr double none = std::numeric_limits<double>::infinity();
  chart_detail::Chart chart(workspace.tables, edges, skip_cost, budget, workspace);
  const double least = chart.least_parse();
  std::size_t rounds = 0, most = 0;
  auto counted = [&](std::vector<std::int32_t> roots) {
    ++rounds;
    most = std::max(most, chart.derivations().size());
    return roots;
  };
  auto cost = [&chart](std::int32_t id) {
    return chart.derivations()[static_cast<std::size_t>(id)].cost;
  };
  // The cheapest parse's cost, one derivation an item, under rising limits; the steps of the
  // round that finds it give every item its outside cost up to that round's limit.
  double cheapest = none, guided_to = -none;
  for (std::size_t round = 0; least < none; ++round) {
    const double limit = round < std::size(cheapest_slack) ? least + cheapest_slack[round] : none;
    const std::vector<std::int32_t> roots = counted(chart.run(limit, 1, limit < none));
    if (!roots.empty()) {
      cheapest = cost(roots.front());
      if (limit < none) {
        chart.guide_from(roots);
        guided_to = limit;
      }
      break;
    }
    if (limit == none || chart.pruned() == 0) break;  // no parse at all
  }
  // The `max_parses` cheapest parses, under rising limits above the cheapest one's cost, each
  // bounded by the outside costs of a round with one derivation an item and a limit as high.
  for (std::size_t round = 0;; ++round) {
    const double limit =
        round < std::size(parses_slack) && cheapest < none ? cheapest + parses_slack[round] : none;
    if (limit < none && limit > guided_to) {
      chart.guide_from(counted(chart.run(limit, 1, true)));
      guided_to = limit;
    }
    const std::vector<std::int32_t> roots =
        counted(chart.run(limit, max_parses, false, limit < none));
    std::size_t within = 0;
    for (std::int32_t id : roots) within += cost(id) <= limit ? 1U : 0U;
    if (limit < none && chart.pruned() != 0 && within < max_parses) continue;
    if (stats != nullptr) {
      stats->derivations = most;
      stats->finalised = chart.finalised();
      stats->pruned = chart.pruned();
      stats->rounds = rounds;
    }
    std::vector<ParseTree> out;
    for (std::int32_t id : roots) {
      if (out.size() == max_parses) break;
      out.emplace_back();
      chart_detail::build(chart.derivations(), id, edges, out.back());
    }
    return out;
  }
}

}  // namespace tandem::nl::grammar
