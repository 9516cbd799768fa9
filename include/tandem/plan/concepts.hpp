// SPDX-License-Identifier: MIT
#pragma once
/// \file The planner's policies: the `World` concept (agents, places, targets, travel, regions)
/// and the `Cost` concept (the score of one joint step), with their small parts.
///
/// World
/// -----
/// A World tells the planner who the agents are, where each proposition can be made true and
/// by whom, what travelling costs, and which propositions hold at a place (so that forbidden
/// regions can be honoured). In the table `w` is a `const W&`, `i` an agent index
/// (`std::size_t`, `0 <= i < w.agent_count()`), `p` a proposition name (`std::string_view`),
/// `x`, `y` values of `W::Place`.
///
/// | expression               | requirement                        | meaning                       |
/// |--------------------------|------------------------------------|-------------------------------|
/// | `typename W::Place`      | `std::regular`                     | a place an agent can stand at |
/// | `w.agent_count()`        | convertible to `std::size_t`       | robots and (optionally) the   |
/// |                          |                                    | human                         |
/// | `w.agent_name(i)`        | convertible to `std::string`       | for plans and messages        |
/// | `w.is_human(i)`          | convertible to `bool`              | the human does the tasks      |
/// |                          |                                    | robots must not do            |
/// | `w.start(i)`             | convertible to `W::Place`          | where agent `i` is at time 0  |
/// | `w.propositions()`       | input range of names (convertible  | the world's vocabulary        |
/// |                          | to `std::string_view`)             |                               |
/// | `w.targets(p)`           | input range of `Target<W::Place>`- | where `p` can be made true,   |
/// |                          | like values (`.place`, `.duration`)| and the work it takes there   |
/// |                          |                                    | (0: a visit)                  |
/// | `w.can_do(i, p)`         | convertible to `bool`              | agent `i` is able to make `p` |
/// |                          |                                    | true                          |
/// | `w.travel_cost(i, x, y)` | convertible to `double`            | time for agent `i` from `x`   |
/// |                          |                                    | to `y`; `+inf` if unreachable |
/// | `w.regions_at(x)`        | input range of names               | the propositions true while a |
/// |                          |                                    | robot (not the human) stands  |
/// |                          |                                    | at `x`                        |
///
/// Optional (used when present, detected with `detail::HasAvoidingTravelCost`):
///
/// | expression                      | requirement             | meaning                        |
/// |---------------------------------|-------------------------|--------------------------------|
/// | `w.travel_cost(i, x, y, avoid)` | convertible to `double` | as above, on a path that enters|
/// |                                 |                         | no place whose `regions_at`    |
/// |                                 |                         | meets `avoid` (sorted names)   |
///
/// Times and travel costs share one unit: one step of the trace (CLI.md). Travel costs are
/// non-negative; `travel_cost(i, x, x)` is 0.
///
/// Cost
/// ----
/// A Cost scores one joint step of a plan (lower is better): `c(step)` where `step` is a
/// `const StepView<W>&` (see `tandem/plan/plan.hpp`: the world, the time of the previous event,
/// the event time of this step, and the agents' assignments with their ready, arrival and
/// finish times and travel costs). Any callable with that signature returning something
/// convertible to `double` models Cost, so a user's lambda works as is; the ready-made terms
/// of `tandem/plan/cost_terms.hpp` compose by weights:
/// `auto cost = 1.0 * makespan() + 0.3 * travel() + 0.1 * remoteness(centre);`
///
/// | expression | requirement             | meaning                                           |
/// |------------|-------------------------|---------------------------------------------------|
/// | `c(step)`  | convertible to `double` | the score of the joint step; finite when feasible |
///
/// Class templates take unconstrained parameters and check these parts one by one in
/// `static_assert`s so that a failure names the concept and the missing member.

#include <concepts>
#include <cstddef>
#include <ranges>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::plan {

/// A place where a proposition can be made true and the work it takes there.
template <class Place>
struct Target {
  Place place{};
  double duration = 0.0;  ///< time spent at `place` before the proposition holds (0: a visit)
  friend bool operator==(const Target&, const Target&) = default;
};

template <class W>
struct StepView;  // defined in tandem/plan/plan.hpp

namespace detail {

template <class R>
concept RangeOfNames = std::ranges::input_range<R> &&
    std::convertible_to<std::ranges::range_reference_t<R>, std::string_view>;

template <class R, class Place>
concept RangeOfTargets = std::ranges::input_range<R> &&
    requires(std::ranges::range_reference_t<R> t) {
  { t.place } -> std::convertible_to<Place>;
  { t.duration } -> std::convertible_to<double>;
};

// One requirement each (CONVENTIONS §3.3).
template <class W>
concept HasPlace = requires {
  typename W::Place;
}
&&std::regular<typename W::Place>;

template <class W>
concept HasAgentCount = requires(const W& w) {
  { w.agent_count() } -> std::convertible_to<std::size_t>;
};

template <class W>
concept HasAgentName = requires(const W& w, std::size_t i) {
  { w.agent_name(i) } -> std::convertible_to<std::string>;
};

template <class W>
concept HasIsHuman = requires(const W& w, std::size_t i) {
  { w.is_human(i) } -> std::convertible_to<bool>;
};

template <class W>
concept HasStart = HasPlace<W> && requires(const W& w, std::size_t i) {
  { w.start(i) } -> std::convertible_to<typename W::Place>;
};

template <class W>
concept HasPropositions = requires(const W& w) {
  { w.propositions() } -> RangeOfNames;
};

template <class W>
concept HasTargets = HasPlace<W> && requires(const W& w, std::string_view p) {
  { w.targets(p) } -> RangeOfTargets<typename W::Place>;
};

template <class W>
concept HasCanDo = requires(const W& w, std::size_t i, std::string_view p) {
  { w.can_do(i, p) } -> std::convertible_to<bool>;
};

template <class W>
concept HasTravelCost = HasPlace<W> &&
    requires(const W& w, std::size_t i, const typename W::Place& x) {
  { w.travel_cost(i, x, x) } -> std::convertible_to<double>;
};

template <class W>
concept HasRegionsAt = HasPlace<W> && requires(const W& w, const typename W::Place& x) {
  { w.regions_at(x) } -> RangeOfNames;
};

/// Optional: travel that keeps out of the regions named in `avoid`.
template <class W>
concept HasAvoidingTravelCost = HasPlace<W> &&
    requires(const W& w, std::size_t i, const typename W::Place& x,
             const std::vector<std::string>& avoid) {
  { w.travel_cost(i, x, x, avoid) } -> std::convertible_to<double>;
};

template <class C, class W>
concept ScoresStep = requires(const C& c, const StepView<W>& s) {
  { c(s) } -> std::convertible_to<double>;
};

}  // namespace detail

/// The planner's model of the world: see the table in this header.
template <class W>
concept World = detail::HasPlace<W> && detail::HasAgentCount<W> && detail::HasAgentName<W> &&
    detail::HasIsHuman<W> && detail::HasStart<W> && detail::HasPropositions<W> &&
    detail::HasTargets<W> && detail::HasCanDo<W> && detail::HasTravelCost<W> &&
    detail::HasRegionsAt<W>;

/// A score of one joint step over world `W`: see the table in this header.
template <class C, class W>
concept Cost = detail::ScoresStep<C, W>;

}  // namespace tandem::plan

/// The first members of a class template over a World: one readable message per part.
#define TANDEM_PLAN_CHECK_WORLD(WHO, W)                                                            \
  static_assert(::tandem::plan::detail::HasPlace<W>,                                               \
                WHO ": World must provide a regular type W::Place; see tandem/plan/concepts.hpp"); \
  static_assert(::tandem::plan::detail::HasAgentCount<W>,                                          \
                WHO ": World must provide agent_count(); see tandem/plan/concepts.hpp");           \
  static_assert(::tandem::plan::detail::HasAgentName<W>,                                           \
                WHO ": World must provide agent_name(i); see tandem/plan/concepts.hpp");           \
  static_assert(::tandem::plan::detail::HasIsHuman<W>,                                             \
                WHO ": World must provide is_human(i); see tandem/plan/concepts.hpp");             \
  static_assert(::tandem::plan::detail::HasStart<W>,                                               \
                WHO ": World must provide start(i) -> Place; see tandem/plan/concepts.hpp");       \
  static_assert(::tandem::plan::detail::HasPropositions<W>,                                        \
                WHO ": World must provide propositions(); see tandem/plan/concepts.hpp");          \
  static_assert(::tandem::plan::detail::HasTargets<W>, WHO                                         \
                ": World must provide targets(proposition) -> range of Target<Place>; "            \
                "see tandem/plan/concepts.hpp");                                                   \
  static_assert(::tandem::plan::detail::HasCanDo<W>,                                               \
                WHO ": World must provide can_do(i, proposition); see tandem/plan/concepts.hpp");  \
  static_assert(::tandem::plan::detail::HasTravelCost<W>, WHO                                      \
                ": World must provide travel_cost(i, from, to) -> double; "                        \
                "see tandem/plan/concepts.hpp");                                                   \
  static_assert(::tandem::plan::detail::HasRegionsAt<W>,                                           \
                WHO ": World must provide regions_at(place); see tandem/plan/concepts.hpp")
