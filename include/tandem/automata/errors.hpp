// SPDX-License-Identifier: MIT
#pragma once
/// \file The errors of the automata stage, and their messages, each written once in the
/// named factories of `detail::automata_errors` below.
///
/// - `BudgetError`: a budget of a construction ran out (which one: `resource()`);
///   `StateBudgetError` and `PropositionBudgetError` are two of them.
/// - `LetterWidthError`: a proposition past the 64th where a 64-bit `Letter` or `Cube` is
///   asked for (the automaton itself has no such limit: use the wide forms).
/// - `NotCosafeError`: a formula given with co-safe semantics is not syntactically co-safe.
/// - `AutomatonError`: an automaton given to a constructor is malformed.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include <tandem/config.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>

namespace tandem::automata {

/// What a construction can run out of.
enum class Resource {
  states,        ///< states explored (before minimization)
  nodes,         ///< decision-diagram nodes held at once
  memory,        ///< bytes of the construction's tables (or an allocation that failed)
  time,          ///< wall-clock seconds
  propositions,  ///< atomic propositions of the formula
};

/// `max_states`, ...: the member of `DfaOptions` (options.hpp) that sets the limit.
constexpr std::string_view option_name(Resource r) {
  switch (r) {
    case Resource::states:
      return "max_states";
    case Resource::nodes:
      return "max_nodes";
    case Resource::memory:
      return "max_memory";
    case Resource::time:
      return "max_seconds";
    default:
      return "max_propositions";
  }
}

/// A budget of a construction ran out. `what()` is the reason and the option of DfaOptions
/// that raises the budget; a tool with options of its own prints `reason()` and names its
/// own option instead.
class BudgetError : public Error {
 public:
  /// `raisable`: a higher limit would help (not so when an allocation failed below it).
  BudgetError(Resource r, double limit, const std::string& reason, bool raisable = true)
      : Error(raisable ? reason + "; raise DfaOptions::" + std::string(option_name(r)) : reason),
        resource_(r),
        limit_(limit),
        reason_(reason),
        raisable_(raisable) {}
  /// Which budget.
  Resource resource() const { return resource_; }
  /// Its limit (states, nodes, bytes, seconds or propositions).
  double limit() const { return limit_; }
  /// What ran out, without the option that raises it.
  const std::string& reason() const { return reason_; }
  /// Would a higher limit help? (Not when an allocation failed below the limit.)
  bool raisable() const { return raisable_; }

 private:
  Resource resource_;
  double limit_;
  std::string reason_;
  bool raisable_;
};

/// The construction explored more states than `max_states`.
class StateBudgetError : public BudgetError {
 public:
  StateBudgetError(std::size_t budget, std::size_t formula_size, const std::string& reason)
      : BudgetError(Resource::states, static_cast<double>(budget), reason),
        budget_(budget),
        formula_size_(formula_size) {}
  std::size_t budget() const { return budget_; }
  /// The size of the formula being built (0: a product of automata).
  std::size_t formula_size() const { return formula_size_; }

 private:
  std::size_t budget_;
  std::size_t formula_size_;
};

/// The formula has more atomic propositions than `max_propositions`.
class PropositionBudgetError : public BudgetError {
 public:
  PropositionBudgetError(std::size_t count, std::size_t limit, const std::string& reason)
      : BudgetError(Resource::propositions, static_cast<double>(limit), reason), count_(count) {}
  std::size_t count() const { return count_; }

 private:
  std::size_t count_;
};

/// A proposition past the 64th where a 64-bit Letter or Cube is needed.
class LetterWidthError : public Error {
 public:
  LetterWidthError(std::size_t proposition, const std::string& message)
      : Error(message), proposition_(proposition) {}
  /// The proposition's index (64 or more).
  std::size_t proposition() const { return proposition_; }

 private:
  std::size_t proposition_;
};

/// A formula given with Semantics::cosafe is not syntactically co-safe.
class NotCosafeError : public Error {
 public:
  NotCosafeError(std::string op, ltl::Formula where, const std::string& message)
      : Error(message), op_(std::move(op)), where_(std::move(where)) {}
  /// The operator that takes the formula out of the class, and the subformula it heads.
  const std::string& op() const { return op_; }
  ltl::Formula where() const { return where_; }

 private:
  std::string op_;
  ltl::Formula where_;
};

/// An automaton given to a constructor is malformed (no such initial state, overlapping
/// edges).
class AutomatonError : public Error {
 public:
  using Error::Error;
};

/// The names these errors had before (kept so that code using them keeps compiling).
using StateBudgetExceeded [[deprecated("use tandem::automata::StateBudgetError")]] =
    StateBudgetError;
using TooManyPropositions [[deprecated("use tandem::automata::PropositionBudgetError")]] =
    PropositionBudgetError;
using NotCosafe [[deprecated("use tandem::automata::NotCosafeError")]] = NotCosafeError;

namespace detail::automata_errors {

/// The pieces joined (built by appending: g++ 12 at -O3 warns on `"literal" + string`).
inline std::string cat(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (std::string_view p : pieces) out.append(p);
  return out;
}
inline std::string mib(std::size_t bytes) {
  return std::to_string((bytes + (std::size_t{1} << 19U)) >> 20U) + " MiB";
}
inline std::string seconds(double s) {
  std::string r = std::to_string(s);
  while (r.size() > 1 && r.back() == '0') r.pop_back();
  if (!r.empty() && r.back() == '.') r.pop_back();
  return r;
}

// The budgets.

inline StateBudgetError states(std::size_t limit, std::size_t formula_size) {
  return StateBudgetError(
      limit, formula_size,
      cat({"the state budget ran out: the automaton needs more than ", std::to_string(limit),
           " states (counted before minimization)",
           formula_size > 0 ? cat({" for a formula of size ", std::to_string(formula_size)})
                            : std::string()}));
}
inline BudgetError nodes(std::size_t limit, std::size_t states) {
  return BudgetError(
      Resource::nodes, static_cast<double>(limit),
      cat({"the node budget ran out: the construction holds more than ", std::to_string(limit),
           " decision-diagram nodes, after ", std::to_string(states), " states"}));
}
/// A single diagram past what its 32-bit node numbers can hold.
inline BudgetError node_numbers(std::size_t limit) {
  return BudgetError(Resource::nodes, static_cast<double>(limit),
                     "the node budget ran out: a decision diagram of the construction has more "
                     "nodes than its 32-bit node numbers can hold",
                     /*raisable=*/false);
}
inline BudgetError memory(std::size_t limit, std::size_t bytes, std::size_t states) {
  return BudgetError(
      Resource::memory, static_cast<double>(limit),
      cat({"the memory budget ran out: the construction's tables need more than ", mib(limit), " (",
           mib(bytes), " in use), after ", std::to_string(states), " states"}));
}
inline BudgetError allocation_failed(std::size_t limit, std::size_t bytes, std::size_t states) {
  return BudgetError(Resource::memory, static_cast<double>(limit),
                     cat({"the construction ran out of memory (an allocation failed; ", mib(bytes),
                          " of tables at the last check, after ", std::to_string(states),
                          " states; a lower memory budget stops earlier, with this message)"}),
                     /*raisable=*/false);
}
inline BudgetError time(double limit, std::size_t states) {
  return BudgetError(Resource::time, limit,
                     cat({"the time budget ran out: the construction took more than ",
                          seconds(limit), " s, after ", std::to_string(states), " states"}));
}
inline PropositionBudgetError propositions(std::size_t count, std::size_t limit) {
  return PropositionBudgetError(
      count, limit,
      cat({"the formula has ", std::to_string(count),
           " atomic propositions, more than the budget of ", std::to_string(limit)}));
}

// Letters and cubes of 64 bits.

/// Dfa::letter of a proposition past the 64th.
inline LetterWidthError letter_width(std::string_view name, std::size_t index, std::size_t count) {
  return LetterWidthError(index,
                          cat({"the proposition '", name, "' is number ", std::to_string(index + 1),
                               " of the automaton's ", std::to_string(count),
                               "; a Letter holds the first 64 (use wide_letter)"}));
}
/// Guard::cubes(), example() or support() of a guard past the 64th proposition.
inline LetterWidthError guard_width(std::string_view what, std::size_t index) {
  const std::string_view read_with =
      "wide_cubes(), wide_example() or wide_support()";  // the calls that read past 64
  return LetterWidthError(
      index,
      cat({"Guard::", what, ": the guard mentions proposition ", std::to_string(index + 1),
           ", past the 64th, which a Cube or a Letter cannot hold; read it with ", read_with}));
}

// Malformed automata and formulas.

inline AutomatonError initial_not_a_state(std::string_view kind, std::size_t initial,
                                          std::size_t states) {
  return AutomatonError(cat({kind, ": the initial state ", std::to_string(initial),
                             " is not one of its ", std::to_string(states), " states"}));
}
inline AutomatonError edges_overlap(std::string_view kind, std::size_t state) {
  return AutomatonError(cat({kind, ": the edges leaving state ", std::to_string(state),
                             " overlap (the automaton would not be deterministic)"}));
}
inline NotCosafeError not_cosafe(const std::string& op, ltl::Formula where) {
  const std::string_view the_class =
      "co-safe formulas use F, U, M, X and boolean operators, with G, R, W only under an odd "
      "number of negations";
  return NotCosafeError(op, where,
                        cat({"the formula is not syntactically co-safe: the operator ", op, " in '",
                             ltl::to_string(where), "' is outside the class (", the_class, ")"}));
}

}  // namespace detail::automata_errors

}  // namespace tandem::automata
