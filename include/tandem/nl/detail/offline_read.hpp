// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline command grammar's reading of one statement: the first construction
/// that reads it (the table of `offline_command.hpp`), and the items a reading adds.

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/detail/offline_construction.hpp>
#include <tandem/nl/detail/offline_read_reaction.hpp>
#include <tandem/nl/detail/offline_read_visit.hpp>
#include <tandem/nl/detail/offline_statement.hpp>
#include <tandem/nl/detail/offline_text.hpp>

namespace tandem::nl::detail {

/// The reading of one statement: the first construction that reads it (the table of
/// `offline_command.hpp`).
inline std::vector<Construction> read_statement(const std::vector<Item>& items) {
  const Statement stmt(items);
  if (stmt.props.empty()) return {};
  if (auto c = read_count(stmt)) return *c;
  if (auto c = read_negative_condition(stmt)) return {*c};
  // "once you reach a, stay there until b": the stay, not a reaction.
  if (stmt.has(Sym::stay) && (stmt.has(Sym::until) || stmt.has(Sym::before)))
    if (auto c = read_wait(stmt)) return {*c};
  if (auto c = read_reaction(stmt)) return {*c};
  if (auto c = read_wait(stmt)) return {*c};
  if (auto c = read_avoid_until(stmt)) return *c;
  if (auto c = read_avoid(stmt)) return *c;
  if (stmt.has(Sym::repeat) || stmt.has(Sym::always)) {
    Construction c;
    c.kind = Construction::Kind::patrol;
    c.chain = {stmt.props};
    return {c};
  }
  if (auto c = read_sequence(stmt)) return {*c};
  Construction c;
  c.kind = Construction::Kind::visit;
  c.chain = {stmt.props};
  c.disjunctive = stmt.has(Sym::or_) && !stmt.has(Sym::and_);
  return {c};
}

/// A place the text leaves implicit ("stay there", "..., but not more than 3 times"), read
/// as if named at `column`.
inline Item place_item(const std::string& name, std::size_t column) {
  Item it;
  it.sym = Sym::prop;
  it.prop = name;
  it.text = name;
  it.column = column;
  return it;
}

/// Whether a proposition follows position `k` of a statement.
inline bool stmt_has_prop_after(const std::vector<Item>& stmt, std::size_t k) {
  return std::any_of(stmt.begin() + static_cast<std::ptrdiff_t>(k + 1), stmt.end(),
                     [](const Item& i) { return i.sym == Sym::prop; });
}

}  // namespace tandem::nl::detail
