// SPDX-License-Identifier: MIT
#pragma once
/// \file Minimal models of the policy concepts (as Boost.Graph's archetypes): each provides
/// exactly what its concept asks and nothing more, so a component that compiles against them
/// asks for nothing beyond the concept.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/plan/concepts.hpp>

namespace tandem::testing {

/// A World with one agent on a line of places 0..9; "p" can be made true at place 3.
class WorldArchetype {
 public:
  /// Regular and nothing else: no order, no hash.
  struct Place {
    int at = 0;
    friend bool operator==(const Place&, const Place&) = default;
  };
  std::size_t agent_count() const { return 1; }
  std::string agent_name(std::size_t) const { return "robot"; }
  bool is_human(std::size_t) const { return false; }
  Place start(std::size_t) const { return {}; }
  std::vector<std::string> propositions() const { return {"p"}; }
  std::vector<plan::Target<Place>> targets(std::string_view p) const {
    if (p == "p") return {{Place{3}, 0.0}};
    return {};
  }
  bool can_do(std::size_t, std::string_view) const { return true; }
  double travel_cost(std::size_t, const Place& x, const Place& y) const {
    return static_cast<double>(x.at > y.at ? x.at - y.at : y.at - x.at);
  }
  std::vector<std::string> regions_at(const Place&) const { return {}; }
};

/// A Cost: a plain callable on the step view.
struct CostArchetype {
  template <class W>
  double operator()(const plan::StepView<W>& s) const {
    return s.time;
  }
};

/// A World missing one member each, to check that the concept rejects them.
struct WorldWithoutTargets {
  using Place = int;
  std::size_t agent_count() const { return 1; }
  std::string agent_name(std::size_t) const { return "r"; }
  bool is_human(std::size_t) const { return false; }
  int start(std::size_t) const { return 0; }
  std::vector<std::string> propositions() const { return {}; }
  bool can_do(std::size_t, std::string_view) const { return true; }
  double travel_cost(std::size_t, int, int) const { return 0.0; }
  std::vector<std::string> regions_at(int) const { return {}; }
};

}  // namespace tandem::testing
