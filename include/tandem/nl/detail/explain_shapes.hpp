// SPDX-License-Identifier: MIT
#pragma once
/// \file The formula shapes `nl::explain` recognises, each a matcher that returns the
/// propositions of its shape or nothing: an atom, a negated atom, a conjunction split by a
/// test, "at least n visits" (Lang2LTL's counting pattern), a sequence `F(a & F(b & F c))`,
/// a gate `!q U p` and the strict step `!p U (p U (!p U q))`.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <tandem/ltl/formula.hpp>

namespace tandem::nl::detail::explain {

using ltl::Formula;
using ltl::Op;

inline std::optional<std::string> atom(Formula f) {
  if (f.is_ap()) return std::string(f.ap_name());
  return std::nullopt;
}

inline std::optional<std::string> negated_atom(Formula f) {
  if (f.op() == Op::negation) return atom(f[0]);
  return std::nullopt;
}

/// The two children of a binary conjunction, the one `first` accepts first.
template <class Pred>
std::optional<std::pair<Formula, Formula>> split_conjunction(Formula f, Pred&& first) {
  if (f.op() != Op::conjunction || f.arity() != 2) return std::nullopt;
  if (first(f[0])) return std::pair{f[0], f[1]};
  if (first(f[1])) return std::pair{f[1], f[0]};
  return std::nullopt;
}

/// `F a` is (a, 1); `F(a & (a U (!a & V)))` with V (a, n) is (a, n + 1): "a visited at
/// least n times" as the Lang2LTL patterns write it.
inline std::optional<std::pair<std::string, int>> at_least(Formula f) {
  if (f.op() != Op::finally) return std::nullopt;
  if (auto a = atom(f[0])) return std::pair{*a, 1};
  auto ab = split_conjunction(f[0], [](Formula k) { return k.is_ap(); });
  if (!ab) return std::nullopt;
  const Formula a = ab->first;
  const Formula u = ab->second;
  if (u.op() != Op::until || u[0] != a) return std::nullopt;
  auto rest = split_conjunction(u[1], [&](Formula k) { return k == !a; });
  if (!rest) return std::nullopt;
  auto inner = at_least(rest->second);
  if (!inner || inner->first != a.ap_name()) return std::nullopt;
  return std::pair{inner->first, inner->second + 1};
}

/// `F(a & F(b & F c))` is [a, b, c] (at least two).
inline std::optional<std::vector<std::string>> sequence(Formula f) {
  if (f.op() != Op::finally) return std::nullopt;
  std::vector<std::string> out;
  Formula x = f[0];
  for (;;) {
    if (auto a = atom(x)) {
      out.push_back(*a);
      break;
    }
    auto step = split_conjunction(x, [](Formula k) { return k.is_ap(); });
    if (!step || step->second.op() != Op::finally) return std::nullopt;
    out.emplace_back(step->first.ap_name());
    x = step->second[0];
  }
  if (out.size() < 2) return std::nullopt;
  return out;
}

/// `!q U p` is (p, q): q not before p.
inline std::optional<std::pair<std::string, std::string>> gate(Formula f) {
  if (f.op() != Op::until) return std::nullopt;
  auto q = negated_atom(f[0]);
  auto p = atom(f[1]);
  if (!q || !p || *p == *q) return std::nullopt;
  return std::pair{*p, *q};
}

/// `!p U (p U (!p U q))` is (p, q): p is not visited again before q.
inline std::optional<std::pair<std::string, std::string>> strict(Formula f) {
  if (f.op() != Op::until) return std::nullopt;
  auto p = negated_atom(f[0]);
  const Formula u = f[1];
  if (!p || u.op() != Op::until || atom(u[0]) != p) return std::nullopt;
  const Formula v = u[1];
  if (v.op() != Op::until || negated_atom(v[0]) != p) return std::nullopt;
  auto q = atom(v[1]);
  if (!q || *q == *p) return std::nullopt;
  return std::pair{*p, *q};
}

}  // namespace tandem::nl::detail::explain
