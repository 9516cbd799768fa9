// SPDX-License-Identifier: MIT
#pragma once
/// \file Seeded random formulas for property tests and benchmarks.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/formula.hpp>

namespace tandem::testing {

/// The names `prefix`0 .. `prefix`(n-1): "p0", "p1", ... for the evaluators and generators.
inline std::vector<std::string> numbered_names(std::string_view prefix, std::size_t n) {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(std::string(prefix).append(std::to_string(i)));
  return v;
}

/// Random formulas of a given tree size over propositions p0, p1, ... (or given names),
/// drawing every operator. The same seed gives the same formulas in every run.
class RandomFormulas {
 public:
  RandomFormulas(std::uint64_t seed, unsigned num_aps)
      : RandomFormulas(seed, numbered_names("p", num_aps)) {}
  RandomFormulas(std::uint64_t seed, const std::vector<std::string>& names) : rng_(seed) {
    for (const auto& n : names) aps_.push_back(ltl::Formula::ap(n));
  }

  /// Leave out operators (e.g. the binary temporal ones for a co-safe-only generator).
  void set_operators(std::vector<ltl::Op> unary, std::vector<ltl::Op> binary) {
    unary_ = std::move(unary);
    binary_ = std::move(binary);
  }

  /// A formula whose syntax tree, as generated, has `size` nodes (canonicalisation in the
  /// factories may shrink it).
  ltl::Formula operator()(unsigned size) {
    if (size <= 1) {
      const auto k = pick(aps_.size() + 2);
      if (k < aps_.size()) return aps_[k];
      // Constants are rare but present.
      return pick(4) == 0 ? ltl::Formula::constant(k == aps_.size()) : aps_[pick(aps_.size())];
    }
    if (size == 2 || pick(3) == 0)
      return ltl::Formula::unop(unary_[pick(unary_.size())], (*this)(size - 1));
    const unsigned left = 1 + static_cast<unsigned>(pick(size - 2));
    const ltl::Formula a = (*this)(left);
    const ltl::Formula b = (*this)(size - 1 - left);
    const ltl::Op op = binary_[pick(binary_.size())];
    if (ltl::is_nary(op)) return ltl::Formula::multop(op, {a, b});
    return ltl::Formula::binop(op, a, b);
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  std::mt19937_64 rng_;
  std::vector<ltl::Formula> aps_;
  std::vector<ltl::Op> unary_{ltl::Op::negation, ltl::Op::next, ltl::Op::strong_next,
                              ltl::Op::finally, ltl::Op::globally};
  std::vector<ltl::Op> binary_{
      ltl::Op::conjunction, ltl::Op::disjunction,  ltl::Op::implication,
      ltl::Op::equivalence, ltl::Op::exclusive_or, ltl::Op::until,
      ltl::Op::release,     ltl::Op::weak_until,   ltl::Op::strong_release};
};

}  // namespace tandem::testing
