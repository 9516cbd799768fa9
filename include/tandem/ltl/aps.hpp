// SPDX-License-Identifier: MIT
#pragma once
/// \file The atomic propositions of a formula, in order of first appearance.

#include <string>
#include <unordered_set>
#include <vector>

#include <tandem/ltl/formula.hpp>

namespace tandem::ltl {

/// The propositions of `f` as formulas, in order of first appearance in a left-to-right
/// reading of the stored tree (operands of `&`/`|` in their canonical order), without
/// duplicates. Each shared node is visited once, so the cost is linear in the DAG's size.
std::vector<Formula> atomic_proposition_formulas(Formula f);

/// The names of `atomic_proposition_formulas(f)`: `F(b & F a) | G c` gives `b a c`.
std::vector<std::string> atomic_propositions(Formula f);

// Implementation

inline std::vector<Formula> atomic_proposition_formulas(Formula f) {
  std::vector<Formula> result;
  std::unordered_set<const detail::Node*> seen;
  f.traverse([&](Formula g) {
    // A node seen before contributed all its propositions already.
    if (!seen.insert(g.node()).second) return true;
    if (g.is_ap()) result.push_back(g);
    return false;
  });
  return result;
}

inline std::vector<std::string> atomic_propositions(Formula f) {
  std::vector<std::string> names;
  for (Formula p : atomic_proposition_formulas(f)) names.emplace_back(p.ap_name());
  return names;
}

}  // namespace tandem::ltl
