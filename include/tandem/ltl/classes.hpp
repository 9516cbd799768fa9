// SPDX-License-Identifier: MIT
#pragma once
/// \file Syntactic classes of formulas: propositional, co-safe (guarantee), safety.
///
/// The classes are computed once per node when it is built (see `Formula`), so these
/// queries are O(1). The definitions, as in Spot (Manna and Pnueli's syntactic classes):
///  - propositional: no temporal operator;
///  - syntactic co-safety (guarantee): in negation normal form, only `X X[!] F U M` and
///    `& |` over propositional formulas; a `!` turns a safety formula into a co-safe one,
///    `f -> g` is co-safe when `f` is safety and `g` co-safe; `xor` and `<->` only over
///    propositional operands;
///  - syntactic safety: the dual (`X X[!] G R W`, `& |`).
///
/// A co-safe formula (read on infinite words) has a DFA of its good prefixes, which is
/// what `automata::to_dfa(f, Semantics::cosafe)` builds.

#include <string>

#include <tandem/ltl/formula.hpp>

namespace tandem::ltl {

/// No temporal operator anywhere.
inline bool is_propositional(Formula f) noexcept { return f.is_boolean(); }
/// Syntactic co-safety (guarantee) formula.
inline bool is_syntactic_cosafe(Formula f) noexcept { return f.is_syntactic_cosafe(); }
/// Syntactic safety formula.
inline bool is_syntactic_safety(Formula f) noexcept { return f.is_syntactic_safety(); }

/// A short description for people: `propositional`, `co-safe and safety`, `co-safe`,
/// `safety`, or `neither co-safe nor safety (syntactically)`.
inline std::string describe_class(Formula f) {
  if (is_propositional(f)) return "propositional";
  const bool cosafe = is_syntactic_cosafe(f);
  const bool safety = is_syntactic_safety(f);
  if (cosafe && safety) return "co-safe and safety";
  if (cosafe) return "co-safe";
  if (safety) return "safety";
  return "neither co-safe nor safety (syntactically)";
}

}  // namespace tandem::ltl
