// SPDX-License-Identifier: MIT
#pragma once
/// \file Human preferences: a conjunction of literals over tasks. `a`: a robot must do `a`
/// (the human must not); `!a`: robots must not do `a` (the human does it).
///
/// A preference holds until it is fulfilled: once its task has been made true by an agent of
/// the required kind, it is masked (the paper: "we mask the human preferences if they are
/// true"). While it is unfulfilled, an assignment that violates it is impossible.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/plan/plan.hpp>

namespace tandem::plan {

/// A preference that is malformed, names an unknown task, or contradicts the task.
class PreferenceError : public PlanError {
 public:
  using PlanError::PlanError;
};

/// Who must make a task true.
enum class Doer { robot, human };

class Preferences {
 public:
  Preferences() = default;

  /// Reads `a & !b & ...` (`true` is no preference). Throws PreferenceError when the formula is
  /// not a conjunction of literals or names a task both ways (`a & !a` is `false`).
  static Preferences from_formula(ltl::Formula f);

  /// Adds the literals of another preference formula (a new preference mid-execution); a
  /// literal about an already constrained task replaces the old one.
  void add(ltl::Formula f);
  void require(std::string task, Doer who) { by_task_[std::move(task)] = who; }

  /// Is an agent of that kind allowed to make `task` true now?
  bool allows(std::string_view task, bool human) const {
    auto it = by_task_.find(task);
    if (it == by_task_.end()) return true;
    return (it->second == Doer::human) == human;
  }
  /// An agent of that kind made `task` true: a preference it obeyed is fulfilled (masked).
  void fulfil(std::string_view task, bool human) {
    auto it = by_task_.find(task);
    if (it != by_task_.end() && (it->second == Doer::human) == human) by_task_.erase(it);
  }
  const std::map<std::string, Doer, std::less<>>& active() const { return by_task_; }
  bool empty() const { return by_task_.empty(); }

 private:
  std::map<std::string, Doer, std::less<>> by_task_;
};

// Implementation

inline Preferences Preferences::from_formula(ltl::Formula f) {
  Preferences p;
  p.add(f);
  return p;
}

inline void Preferences::add(ltl::Formula f) {
  using ltl::Op;
  if (f.is_tt()) return;
  if (f.is_ff())
    throw PreferenceError(
        "preference: the preference is unsatisfiable (it asks for a task both ways)");
  std::vector<ltl::Formula> literals;
  if (f.op() == Op::conjunction) {
    for (ltl::Formula k : f.children()) literals.push_back(k);
  } else {
    literals.push_back(f);
  }
  std::map<std::string, Doer, std::less<>> next;
  for (ltl::Formula lit : literals) {
    if (!lit.is_literal())
      throw PreferenceError(
          "preference: expected a conjunction of tasks and negated tasks (like 'a & !b'); "
          "a part is not a literal");
    const bool negated = lit.op() == Op::negation;
    const std::string name(negated ? lit[0].ap_name() : lit.ap_name());
    next[name] = negated ? Doer::human : Doer::robot;
  }
  for (auto& [k, v] : next) by_task_[k] = v;
}

}  // namespace tandem::plan
