// SPDX-License-Identifier: MIT
#pragma once
/// \file Cost terms for one joint step, composing by weights:
/// `auto cost = 1.0 * makespan() + 0.3 * travel() + 0.1 * remoteness(centre);`
///
/// The paper's three terms (§2.2): `busy_time()` (time left for the robots the step needs that
/// are still busy), `mean_travel()` (mean travel cost to the assigned targets) and
/// `remoteness(centre)` (mean travel from the targets back to the centre); besides them
/// `makespan()` (the step's event time), `travel()` (total travel of the step) and `term(f)`
/// (any callable on a `StepView`). A lambda models Cost without `term`; `term` only makes it
/// composable with `*` and `+`.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include <tandem/plan/concepts.hpp>
#include <tandem/plan/plan.hpp>

namespace tandem::plan {

/// The base of the composable terms (an empty tag).
struct CostTerm {};

template <class T>
concept ComposableCost = std::is_base_of_v<CostTerm, std::remove_cvref_t<T>>;

/// The step's event time: greedy on this alone takes the earliest next event.
struct Makespan : CostTerm {
  template <class W>
  double operator()(const StepView<W>& s) const {
    return s.time;
  }
};

/// Total travel cost of the step's agents.
struct Travel : CostTerm {
  template <class W>
  double operator()(const StepView<W>& s) const {
    double sum = 0.0;
    for (const auto& a : s.assignments) sum += a.travel;
    return sum;
  }
};

/// The paper's term (2): mean travel cost to the assigned targets.
struct MeanTravel : CostTerm {
  template <class W>
  double operator()(const StepView<W>& s) const {
    if (s.assignments.empty()) return 0.0;
    return Travel{}(s) / static_cast<double>(s.assignments.size());
  }
};

/// The paper's term (1): time left, at the previous event, for the agents the step needs
/// that are still busy.
struct BusyTime : CostTerm {
  template <class W>
  double operator()(const StepView<W>& s) const {
    double sum = 0.0;
    for (const auto& a : s.assignments) sum += std::max(0.0, a.depart - s.now);
    return sum;
  }
};

/// The paper's term (3): mean travel cost from the assigned targets to `centre`, so that
/// agents end near the centre and the next step starts cheaply.
template <class Place>
struct Remoteness : CostTerm {
  Place centre{};
  template <class W>
  double operator()(const StepView<W>& s) const {
    if (s.assignments.empty()) return 0.0;
    double sum = 0.0;
    for (const auto& a : s.assignments) {
      const double d = s.world.travel_cost(a.agent, a.place, centre);
      sum += std::isfinite(d) ? d : 0.0;
    }
    return sum / static_cast<double>(s.assignments.size());
  }
};

/// A user's callable made composable.
template <class F>
struct Term : CostTerm {
  F f;
  template <class W>
  double operator()(const StepView<W>& s) const {
    return static_cast<double>(f(s));
  }
};

template <class T>
struct Weighted : CostTerm {
  double weight = 1.0;
  T term;
  template <class W>
  double operator()(const StepView<W>& s) const {
    return weight * term(s);
  }
};

template <class A, class B>
struct Sum : CostTerm {
  A a;
  B b;
  template <class W>
  double operator()(const StepView<W>& s) const {
    return a(s) + b(s);
  }
};

inline Makespan makespan() { return {}; }
inline Travel travel() { return {}; }
inline MeanTravel mean_travel() { return {}; }
inline BusyTime busy_time() { return {}; }
template <class Place>
Remoteness<Place> remoteness(Place centre) {
  return Remoteness<Place>{{}, std::move(centre)};
}
template <class F>
Term<std::decay_t<F>> term(F&& f) {
  return Term<std::decay_t<F>>{{}, std::forward<F>(f)};
}

template <ComposableCost T>
Weighted<std::remove_cvref_t<T>> operator*(double weight, T&& t) {
  return Weighted<std::remove_cvref_t<T>>{{}, weight, std::forward<T>(t)};
}
template <ComposableCost A, ComposableCost B>
Sum<std::remove_cvref_t<A>, std::remove_cvref_t<B>> operator+(A&& a, B&& b) {
  return Sum<std::remove_cvref_t<A>, std::remove_cvref_t<B>>{
      {}, std::forward<A>(a), std::forward<B>(b)};
}

/// The paper's cost: busy time, mean travel and remoteness, equally weighted by default.
template <class Place>
auto paper_cost(Place centre, double busy = 1.0, double mean = 1.0, double remote = 1.0) {
  return busy * busy_time() + mean * mean_travel() + remote * remoteness(std::move(centre));
}

/// The default cost: the earliest next event, ties broken by less travel.
struct DefaultCost : CostTerm {
  template <class W>
  double operator()(const StepView<W>& s) const {
    return Makespan{}(s) + 0.001 * Travel{}(s);
  }
};
inline DefaultCost default_cost() { return {}; }

}  // namespace tandem::plan
