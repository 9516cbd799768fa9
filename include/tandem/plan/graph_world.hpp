// SPDX-License-Identifier: MIT
#pragma once
/// \file `GraphWorld`: a World over a road map (a Boost.Graph, Dijkstra distances), with
/// named places, agents, targets and regions, for users who already have a map.
///
/// Places are the graph's vertices (`std::size_t`). Roads are undirected and have a
/// non-negative length; an agent's travel cost is the shortest road length divided by its
/// speed. Distances are computed by Dijkstra from the destination and cached (one distance
/// table per destination and set of avoided regions), so a `GraphWorld` is not safe to
/// query from several threads at once. With `avoid`, paths enter no place of an avoided
/// region (their two ends excepted).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include <tandem/plan/concepts.hpp>
#include <tandem/plan/plan.hpp>

namespace tandem::plan {

class GraphWorld {
 public:
  using Place = std::size_t;
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_weight_t, double>>;

  GraphWorld() = default;

  /// A new place (vertex); `name` may be empty, a non-empty name must be new.
  Place add_place(std::string name = {});
  /// An undirected road of length `length` >= 0 between two existing places.
  void add_road(Place a, Place b, double length = 1.0);
  /// The place called `name`.
  std::optional<Place> place(std::string_view name) const;
  const std::string& place_name(Place p) const { return names_.at(p); }
  std::size_t place_count() const { return boost::num_vertices(graph_); }

  /// A new agent at `start`; `speed` > 0 divides its travel costs.
  std::size_t add_agent(std::string name, Place start, bool human = false, double speed = 1.0);
  /// Restricts what an agent is able to do (by default: everything).
  void set_abilities(std::size_t agent, std::vector<std::string> propositions);
  /// `proposition` can be made true at `place` by `duration` of work (0: a visit).
  void add_target(std::string proposition, Place place, double duration = 0.0);
  /// `proposition` is true while an agent stands at any of `places`.
  void add_region(const std::string& proposition, const std::vector<Place>& places);

  // The World concept.
  std::size_t agent_count() const { return agents_.size(); }
  const std::string& agent_name(std::size_t i) const { return agents_.at(i).name; }
  bool is_human(std::size_t i) const { return agents_.at(i).human; }
  Place start(std::size_t i) const { return agents_.at(i).start; }
  std::vector<std::string> propositions() const;
  const std::vector<Target<Place>>& targets(std::string_view proposition) const;
  bool can_do(std::size_t i, std::string_view proposition) const;
  double travel_cost(std::size_t i, Place from, Place to) const {
    return travel_cost(i, from, to, no_avoid());
  }
  double travel_cost(std::size_t i, Place from, Place to,
                     const std::vector<std::string>& avoid) const;
  std::vector<std::string> regions_at(Place p) const;

  /// Shortest road length (no speed), avoiding the given regions.
  double distance(Place from, Place to, const std::vector<std::string>& avoid = {}) const;
  const Graph& graph() const { return graph_; }

  /// A `width` x `height` 4-connected grid with unit roads; `blocked(x, y)` cells get no roads.
  /// Place of cell (x, y) is `y * width + x`.
  template <class Blocked>
  static GraphWorld grid(std::size_t width, std::size_t height, Blocked blocked);

 private:
  struct Agent {
    std::string name;
    Place start = 0;
    bool human = false;
    double speed = 1.0;
    std::optional<std::set<std::string, std::less<>>> abilities;
  };
  static const std::vector<std::string>& no_avoid() {
    static const std::vector<std::string> none;
    return none;
  }
  void check_place(Place p, const char* what) const {
    if (p >= place_count())
      throw PlanError(std::string("GraphWorld: ") + what + ": no place " + std::to_string(p));
  }
  const std::vector<double>& table(Place to, const std::vector<std::string>& avoid) const;
  void note_length(double length) {
    if (!any_road_)
      uniform_length_ = length;
    else if (uniform_length_ && *uniform_length_ != length)
      uniform_length_.reset();
    any_road_ = true;
  }
  void dijkstra(Place to, const std::vector<char>& banned, std::vector<double>& dist) const;

  Graph graph_;
  std::vector<std::string> names_;
  std::map<std::string, Place, std::less<>> by_name_;
  std::vector<Agent> agents_;
  std::map<std::string, std::vector<Target<Place>>, std::less<>> targets_;
  std::map<std::string, std::set<Place>, std::less<>> regions_;
  std::vector<std::vector<std::string>> regions_of_;  // per place, sorted
  mutable std::map<std::pair<Place, std::vector<std::string>>, std::vector<double>> cache_;
  std::optional<double> uniform_length_;  // set while every road has this length
  bool any_road_ = false;
  mutable std::vector<std::size_t> csr_offsets_, csr_targets_;
  mutable std::vector<double> csr_lengths_;
};

// Implementation

inline GraphWorld::Place GraphWorld::add_place(std::string name) {
  if (!name.empty() && by_name_.count(name) != 0)
    throw PlanError("GraphWorld: a place called '" + name + "' exists already");
  const Place p = boost::add_vertex(graph_);
  if (!name.empty()) by_name_.emplace(name, p);
  names_.push_back(std::move(name));
  regions_of_.emplace_back();
  cache_.clear();
  return p;
}

inline void GraphWorld::add_road(Place a, Place b, double length) {
  check_place(a, "add_road");
  check_place(b, "add_road");
  if (!(length >= 0.0) || !std::isfinite(length))
    throw PlanError("GraphWorld: add_road: a road needs a finite length >= 0");
  boost::add_edge(a, b, length, graph_);
  note_length(length);
  cache_.clear();
  csr_offsets_.clear();
}

inline std::optional<GraphWorld::Place> GraphWorld::place(std::string_view name) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

inline std::size_t GraphWorld::add_agent(std::string name, Place start, bool human, double speed) {
  check_place(start, "add_agent");
  if (!(speed > 0.0) || !std::isfinite(speed))
    throw PlanError("GraphWorld: add_agent: agent '" + name + "' needs a finite speed > 0");
  agents_.push_back({std::move(name), start, human, speed, std::nullopt});
  return agents_.size() - 1;
}

inline void GraphWorld::set_abilities(std::size_t agent, std::vector<std::string> propositions) {
  if (agent >= agents_.size())
    throw PlanError("GraphWorld: set_abilities: no agent " + std::to_string(agent));
  agents_[agent].abilities.emplace(propositions.begin(), propositions.end());
}

inline void GraphWorld::add_target(std::string proposition, Place place, double duration) {
  check_place(place, "add_target");
  if (proposition.empty()) throw PlanError("GraphWorld: add_target: empty proposition name");
  if (!(duration >= 0.0) || !std::isfinite(duration))
    throw PlanError("GraphWorld: add_target: '" + proposition + "' needs a finite duration >= 0");
  targets_[std::move(proposition)].push_back({place, duration});
}

inline void GraphWorld::add_region(const std::string& proposition,
                                   const std::vector<Place>& places) {
  if (proposition.empty()) throw PlanError("GraphWorld: add_region: empty proposition name");
  for (Place p : places) check_place(p, "add_region");
  auto& set = regions_[proposition];
  for (Place p : places) {
    if (!set.insert(p).second) continue;
    auto& names = regions_of_[p];
    names.insert(std::lower_bound(names.begin(), names.end(), proposition), proposition);
  }
  cache_.clear();
}

inline std::vector<std::string> GraphWorld::propositions() const {
  std::set<std::string> all;
  for (const auto& [k, v] : targets_) all.insert(k);
  for (const auto& [k, v] : regions_) all.insert(k);
  return {all.begin(), all.end()};
}

inline const std::vector<Target<GraphWorld::Place>>& GraphWorld::targets(
    std::string_view proposition) const {
  static const std::vector<Target<Place>> none;
  auto it = targets_.find(proposition);
  return it == targets_.end() ? none : it->second;
}

inline bool GraphWorld::can_do(std::size_t i, std::string_view proposition) const {
  const Agent& a = agents_.at(i);
  return !a.abilities || a.abilities->count(proposition) != 0;
}

inline std::vector<std::string> GraphWorld::regions_at(Place p) const {
  check_place(p, "regions_at");
  return regions_of_[p];
}

inline const std::vector<double>& GraphWorld::table(Place to,
                                                    const std::vector<std::string>& avoid) const {
  auto key = std::make_pair(to, avoid);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  const std::size_t n = place_count();
  std::vector<char> banned(n, 0);
  for (const auto& name : avoid) {
    auto r = regions_.find(name);
    if (r == regions_.end()) continue;
    for (Place p : r->second) banned[p] = 1;
  }
  banned[to] = 0;
  // Dijkstra on a compressed copy of the roads (built once per change of the map).
  if (csr_offsets_.size() != n + 1) {
    csr_offsets_.assign(n + 1, 0);
    for (Place v = 0; v < n; ++v)
      csr_offsets_[v + 1] = csr_offsets_[v] + boost::out_degree(v, graph_);
    csr_targets_.resize(csr_offsets_[n]);
    csr_lengths_.resize(csr_offsets_[n]);
    for (Place v = 0; v < n; ++v) {
      std::size_t k = csr_offsets_[v];
      for (auto [e, end] = boost::out_edges(v, graph_); e != end; ++e, ++k) {
        csr_targets_[k] = boost::target(*e, graph_);
        csr_lengths_[k] = boost::get(boost::edge_weight, graph_, *e);
      }
    }
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  if (uniform_length_ && *uniform_length_ > 0.0) {
    // Every road has the same length (a grid): breadth-first search gives the same distances.
    const double len = *uniform_length_;
    std::vector<Place> queue{to};
    dist[to] = 0.0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Place v = queue[head];
      for (std::size_t k = csr_offsets_[v]; k < csr_offsets_[v + 1]; ++k) {
        const Place u = csr_targets_[k];
        if (banned[u] || std::isfinite(dist[u])) continue;
        dist[u] = dist[v] + len;
        queue.push_back(u);
      }
    }
  } else {
    dijkstra(to, banned, dist);
  }
  // A banned place is still a possible start: one road out of it.
  for (Place v = 0; v < n; ++v) {
    if (!banned[v]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (auto [e, end] = boost::out_edges(v, graph_); e != end; ++e) {
      const Place u = boost::target(*e, graph_);
      if (!banned[u]) best = std::min(best, boost::get(boost::edge_weight, graph_, *e) + dist[u]);
    }
    dist[v] = best;
  }
  return cache_.emplace(std::move(key), std::move(dist)).first->second;
}

inline double GraphWorld::distance(Place from, Place to,
                                   const std::vector<std::string>& avoid) const {
  check_place(from, "distance");
  check_place(to, "distance");
  if (from == to) return 0.0;
  return table(to, avoid)[from];
}

inline double GraphWorld::travel_cost(std::size_t i, Place from, Place to,
                                      const std::vector<std::string>& avoid) const {
  return distance(from, to, avoid) / agents_.at(i).speed;
}

inline void GraphWorld::dijkstra(Place to, const std::vector<char>& banned,
                                 std::vector<double>& dist) const {
  using Item = std::pair<double, Place>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[to] = 0.0;
  heap.push({0.0, to});
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v]) continue;
    for (std::size_t k = csr_offsets_[v]; k < csr_offsets_[v + 1]; ++k) {
      const Place u = csr_targets_[k];
      if (banned[u]) continue;
      const double nd = d + csr_lengths_[k];
      if (nd < dist[u]) {
        dist[u] = nd;
        heap.push({nd, u});
      }
    }
  }
}

template <class Blocked>
GraphWorld GraphWorld::grid(std::size_t width, std::size_t height, Blocked blocked) {
  GraphWorld w;
  for (std::size_t i = 0; i < width * height; ++i) w.add_place();
  for (std::size_t y = 0; y < height; ++y)
    for (std::size_t x = 0; x < width; ++x) {
      if (blocked(x, y)) continue;
      const Place p = y * width + x;
      if (x + 1 < width && !blocked(x + 1, y)) w.add_road(p, p + 1, 1.0);
      if (y + 1 < height && !blocked(x, y + 1)) w.add_road(p, p + width, 1.0);
    }
  return w;
}

static_assert(World<GraphWorld>, "GraphWorld must model tandem::plan::World");

}  // namespace tandem::plan
