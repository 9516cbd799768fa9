// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline command grammar's readers of counted visits, avoidance and sequences:
/// "visit a at least 3 times", "do not go to a until b", "never visit a", "a, then b".

#include <algorithm>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/detail/offline_construction.hpp>
#include <tandem/nl/detail/offline_statement.hpp>
#include <tandem/nl/detail/offline_statements.hpp>

namespace tandem::nl::detail {

inline std::optional<Construction> read_sequence(const Statement& stmt) {
  if (stmt.props.size() < 2) return std::nullopt;
  if (!stmt.any_of({Sym::then, Sym::after, Sym::before, Sym::in_order, Sym::first, Sym::until,
                    Sym::preceded}))
    return std::nullopt;
  // "before going to b, go to a": a leading "before" clause names the later places.
  {
    std::optional<std::size_t> lead;
    for (std::size_t k = 0; k < stmt.items.size() && !lead; ++k) {
      if (stmt.items[k].sym == Sym::before) lead = k;
      if (stmt.items[k].sym == Sym::prop) break;
    }
    if (lead) {
      std::size_t comma = *lead + 1;
      while (comma < stmt.items.size() && stmt.items[comma].sym != Sym::comma) ++comma;
      auto later = stmt.props_in(*lead + 1, comma);
      auto earlier = stmt.props_in(comma, stmt.items.size());
      std::erase_if(earlier, [&later](const std::string& p) {
        return std::find(later.begin(), later.end(), p) != later.end();
      });
      if (!later.empty() && !earlier.empty()) {
        Construction c;
        c.kind = Construction::Kind::sequence;
        c.chain = {earlier, later};
        c.ordered = true;
        return c;
      }
    }
  }
  // "go to b, making sure you have gone to a first": a place marked first that is not
  // named first comes before the others.
  for (std::size_t k = 1; k < stmt.items.size(); ++k) {
    if (stmt.items[k].sym != Sym::first || stmt.has(Sym::then) || stmt.has(Sym::before) ||
        stmt.has(Sym::after))
      continue;
    std::size_t j = k;
    while (j > 0 && is_light(stmt.items[j - 1].sym) && stmt.items[j - 1].sym != Sym::word) --j;
    if (j == 0 || stmt.items[j - 1].sym != Sym::prop || stmt.items[j - 1].prop == stmt.props[0])
      continue;
    Construction c;
    c.kind = Construction::Kind::sequence;
    std::vector<std::string> rest;
    for (const auto& p : stmt.props)
      if (p != stmt.items[j - 1].prop) rest.push_back(p);
    c.chain = {{stmt.items[j - 1].prop}, rest};
    c.ordered = true;
    return c;
  }
  // Segments between order words; each order word relates its neighbours.
  struct Segment {
    std::vector<std::string> props;
    Sym link = Sym::then;  // how this segment relates to the previous one
  };
  std::vector<Segment> segs(1);
  bool positive_before = false;
  for (std::size_t k = 0; k < stmt.items.size(); ++k) {
    const Sym s = stmt.items[k].sym;
    if (s == Sym::then && k > 0 && stmt.items[k - 1].sym == Sym::only) positive_before = true;
    // if (s == Sym::in_order) positive_before = true;
    if (s == Sym::then || s == Sym::after || s == Sym::before || s == Sym::until ||
        s == Sym::preceded) {
      if (!segs.back().props.empty()) segs.push_back({});
      segs.back().link = s == Sym::until ? Sym::before : s == Sym::preceded ? Sym::after : s;
      if (s == Sym::before) positive_before = true;
    } else if (s == Sym::prop) {
      auto& ps = segs.back().props;
      if (std::find(ps.begin(), ps.end(), stmt.items[k].prop) == ps.end())
        ps.push_back(stmt.items[k].prop);
    }
  }
  if (segs.back().props.empty()) segs.pop_back();
  // "visit a, b and c, then d", "go to a, then b, c and d": a list in a chain of "then"s is
  // visited in the order of mention (a set only next to "before"/"after": "a and b
  // before c"), unless the list is marked free ("a and b in any order, then c").
  {
    std::vector<Segment> split;
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const bool then_link =
          segs[i].link == Sym::then && (i + 1 >= segs.size() || segs[i + 1].link == Sym::then);
      const bool first_then = i == 0 && segs.size() > 1 && segs[1].link == Sym::then;
      if (segs[i].props.size() > 1 && (then_link || first_then) && !stmt.has(Sym::each) &&
          !stmt.free_order) {
        for (std::size_t j = 0; j < segs[i].props.size(); ++j)
          split.push_back({{segs[i].props[j]}, j == 0 ? segs[i].link : Sym::then});
      } else {
        split.push_back(segs[i]);
      }
    }
    segs = std::move(split);
  }
  std::vector<std::vector<std::string>> chain;
  // Build the time order: "then"/"before" append after the previous segment, "after"
  // puts the segment before it (when the "after" segment is not the first one).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (i > 0 && segs[i].link == Sym::after) {
      auto it = std::find(order.begin(), order.end(), i - 1);
      order.insert(it, i);
    } else {
      order.push_back(i);
    }
  }
  for (std::size_t i : order) chain.push_back(segs[i].props);
  if (chain.size() == 1) {
    // "a and b in this order", "a and b, after that": the order of mention.
    chain.clear();
    for (const auto& p : stmt.props) chain.push_back({p});
  }
  // A place mentioned twice keeps its first position.
  std::set<std::string> seen;
  std::vector<std::vector<std::string>> clean;
  for (auto& set : chain) {
    std::vector<std::string> s;
    for (auto& p : set)
      if (seen.insert(p).second) s.push_back(p);
    if (!s.empty()) clean.push_back(std::move(s));
  }
  if (clean.size() < 2) {
    // "visit both a and b, with a visited before b": the relation stated last wins.
    seen.clear();
    clean.clear();
    for (std::size_t i = chain.size(); i-- > 0;) {
      std::vector<std::string> s;
      for (auto& p : chain[i])
        if (seen.insert(p).second) s.push_back(p);
      if (!s.empty()) clean.insert(clean.begin(), std::move(s));
    }
  }
  if (clean.size() < 2) return std::nullopt;
  Construction c;
  c.kind = Construction::Kind::sequence;
  c.chain = std::move(clean);
  c.ordered = positive_before;
  return c;
}

inline std::optional<std::vector<Construction>> read_avoid_until(const Statement& stmt) {
  if (stmt.props.size() < 2) return std::nullopt;
  auto negp = stmt.find(Sym::neg);
  if (!negp) negp = stmt.find(Sym::never);
  if (!negp) negp = stmt.find(Sym::avoid);
  if (negp && stmt.negated_revisit(*negp)) return std::nullopt;  // "never return to a before b"
  auto only = stmt.find(Sym::only);
  auto after_pos = stmt.find(Sym::after);
  // "you can go to a only after b", "a may only be visited after b": a permission, no
  // obligation to visit.
  const bool permission = stmt.has_permission();
  // "once you have visited a, you can visit b", "after a you may go to b": a gate.
  auto gate = after_pos;
  if (!gate && (permission || only)) gate = stmt.find(Sym::once_conj);
  if ((only || permission) && gate && !negp) {
    // "visit b only after a", "only after a, visit b", "c only after b, b only after a".
    std::vector<Construction> out;
    std::vector<std::string> pending;
    for (std::size_t k = 0; k < stmt.items.size(); ++k) {
      const Sym s = stmt.items[k].sym;
      if (s == Sym::prop) {
        if (std::find(pending.begin(), pending.end(), stmt.items[k].prop) == pending.end())
          pending.push_back(stmt.items[k].prop);
      } else if (s == Sym::after || ((permission || only) && s == Sym::once_conj)) {
        auto release = stmt.prop_after(k + 1);
        if (!release) break;
        std::size_t r = k + 1;
        while (r < stmt.items.size() && stmt.items[r].sym != Sym::prop) ++r;
        std::erase(pending, *release);
        if (pending.empty()) {
          // "only after a, visit b": the places after the release, up to the next marker.
          for (std::size_t j = r + 1; j < stmt.items.size() && stmt.items[j].sym != Sym::after; ++j)
            if (stmt.items[j].sym == Sym::prop) pending.push_back(stmt.items[j].prop);
        }
        for (const auto& p : pending) {
          if (p == *release) continue;
          out.push_back(avoid_until_of(p, *release));
          if (permission) continue;
          out.push_back(construction_of(Construction::Kind::visit, {p}));
        }
        pending.clear();
        k = r;
      }
    }
    if (out.empty()) return std::nullopt;
    return out;
  }
  if (!negp) return std::nullopt;
  if (!stmt.has(Sym::until) && !stmt.has(Sym::before)) return std::nullopt;
  // Every "x until/before y" pair: "do not visit b before a or c before b".
  std::vector<Construction> out;
  std::vector<std::string> pending;
  bool any_marker = false;
  std::size_t last_release = 0;
  for (std::size_t k = 0; k < stmt.items.size(); ++k) {
    const Sym s = stmt.items[k].sym;
    if (s == Sym::prop) {
      if (std::find(pending.begin(), pending.end(), stmt.items[k].prop) == pending.end())
        pending.push_back(stmt.items[k].prop);
    } else if (s == Sym::until || s == Sym::before) {
      auto release = stmt.prop_after(k + 1);
      if (!release) break;
      any_marker = true;
      last_release = k;
      if (pending.empty() && k < *negp) {
        // "until you reach b, do not go to a"
        pending = stmt.props_in(*negp, stmt.items.size());
      }
      for (const auto& p : pending) {
        if (p == *release) continue;
        out.push_back(avoid_until_of(p, *release));
      }
      pending.clear();
      // Skip the release itself.
      while (k + 1 < stmt.items.size() && stmt.items[k + 1].sym != Sym::prop) ++k;
      ++k;
    }
  }
  if (!any_marker || out.empty()) return std::nullopt;
  // "do not go to b until a, then go to b", "..., eventually go to b": places named after
  // the last release are visited.
  // Only an obligation: a "then" or a verb of visiting after the release, no negation and
  // no permission ("then you may go to a" is no obligation).
  if (!pending.empty()) {
    bool visit_word = false, blocked = false;
    for (std::size_t j = last_release + 1; j < stmt.items.size(); ++j) {
      const Sym t = stmt.items[j].sym;
      const std::string& w = stmt.items[j].text;
      if (t == Sym::then || t == Sym::visit) visit_word = true;
      if (t == Sym::neg || t == Sym::never || t == Sym::avoid || w == "may" || w == "can" ||
          w == "could" || w == "might" || w == "allowed" || w == "permitted" || w == "fine" ||
          w == "free" || w == "allowed to" || w == "permitted to" || w == "able to" ||
          w == "you are allowed to" || w == "okay" || w == "ok")
        blocked = true;
    }
    if (visit_word && !blocked) {
      out.push_back(construction_of(Construction::Kind::visit, pending));
    }
  }
  return out;
}

inline std::optional<std::vector<Construction>> read_avoid(const Statement& stmt) {
  std::optional<std::size_t> negp;
  for (std::size_t k = 0; k < stmt.items.size(); ++k) {
    const Sym s = stmt.items[k].sym;
    if (s == Sym::neg || s == Sym::never || s == Sym::avoid) {
      negp = k;
      break;
    }
  }
  if (!negp) return std::nullopt;
  std::vector<std::string> before = stmt.props_in(0, *negp);
  std::vector<std::string> after = stmt.props_in(*negp, stmt.items.size());
  if (stmt.negated_revisit(*negp)) {
    // The places revisited: up to "before b" / "until b".
    std::size_t end = *negp + 1;
    while (end < stmt.items.size() && stmt.items[end].sym != Sym::before &&
           stmt.items[end].sym != Sym::until && stmt.items[end].sym != Sym::stop)
      ++end;
    after = stmt.props_in(*negp, end);
    // "..., without returning to any previous location": every place named before.
    if (after.empty()) after = before;
  }
  if (stmt.negated_revisit(*negp) && !after.empty()) {
    // "without revisiting a", "never return to a", "do not visit a again": a is one
    // visit (a strict tour when the places are ordered).
    std::vector<Construction> out;
    if (auto seq = read_sequence(stmt)) {
      out.push_back(*seq);
    } else if (!before.empty()) {
      out.push_back(construction_of(Construction::Kind::visit, before));
    }
    for (const auto& p : after) {
      Construction c;
      c.kind = Construction::Kind::count;
      c.chain = {{p}};
      c.max = 1;
      c.once_mark = true;
      out.push_back(c);
    }
    return out;
  }
  if (after.empty()) {
    // "a is to be avoided", "a: never".
    after = before;
    before.clear();
  }
  std::vector<Construction> out;
  out.push_back(construction_of(Construction::Kind::avoid, after));
  if (!before.empty()) {
    out.push_back(construction_of(Construction::Kind::visit, before));
  }
  return out;
}

inline std::optional<std::vector<Construction>> read_count(const Statement& stmt) {
  int min = -1;
  int max = -1;
  bool found = false;
  bool once = false;
  std::optional<std::size_t> marker;  // where the count is said
  for (std::size_t k = 0; k < stmt.items.size() && !found; ++k) {
    const Sym s = stmt.items[k].sym;
    auto number_after = [&](std::size_t from) -> std::optional<int> {
      for (std::size_t j = from; j < stmt.items.size() && j < from + 3; ++j)
        if (stmt.items[j].sym == Sym::number) return stmt.items[j].value;
      // "once at most", "3 times exactly".
      for (std::size_t j = from - 1; j-- > 0 && j + 4 >= from;)
        if (stmt.items[j].sym == Sym::number) return stmt.items[j].value;
      return std::nullopt;
    };
    // A negation in the same clause: "do not visit a more than once".
    bool negated = false;
    for (std::size_t j = k; j-- > 0;) {
      const Sym t = stmt.items[j].sym;
      if (t == Sym::neg || t == Sym::never) negated = true;
      if (negated || t == Sym::comma || t == Sym::and_ || t == Sym::then || t == Sym::but_ ||
          t == Sym::until || t == Sym::before || t == Sym::after)
        break;
    }
    if (s == Sym::at_least || s == Sym::at_most || s == Sym::exactly || s == Sym::more_than ||
        s == Sym::fewer_than) {
      auto n = number_after(k + 1);
      if (!n) continue;
      found = true;
      marker = k;
      if (s == Sym::at_least && stmt.items[k].text.find("more than") != std::string::npos) {
        (negated ? max : min) = negated ? *n - 1 : *n;  // "more than once": at least 2
        break;
      }
      if (s == Sym::at_least) min = *n;
      if (s == Sym::at_most) max = *n;
      if (s == Sym::exactly) min = max = *n;
      if (s == Sym::more_than) (negated ? max : min) = negated ? *n : *n + 1;
      if (s == Sym::fewer_than) (negated ? min : max) = negated ? *n : *n - 1;
      once = s == Sym::exactly && *n == 1;
    } else if (s == Sym::number) {
      // "3 or more", "twice or fewer", "only once", "once", "two times".
      std::size_t j = k + 1;
      while (j < stmt.items.size() && stmt.items[j].sym == Sym::times) ++j;
      const int n = stmt.items[k].value;
      if (j < stmt.items.size() &&
          (stmt.items[j].sym == Sym::at_most || stmt.items[j].sym == Sym::at_least ||
           stmt.items[j].sym == Sym::exactly)) {
        continue;  // "once at most": read at the marker
      } else if (j < stmt.items.size() && stmt.items[j].sym == Sym::or_more) {
        (negated ? max : min) = negated ? n - 1 : n;  // "do not go to a 4 or more times"
      } else if (j < stmt.items.size() && stmt.items[j].sym == Sym::or_fewer) {
        max = n;
      } else {
        const bool counted = number_word_value(stmt.items[k].text) < 0 ||
                             stmt.items[k].text == "twice" || stmt.items[k].text == "thrice" ||
                             (k + 1 < stmt.items.size() && stmt.items[k + 1].sym == Sym::times);
        if (!counted) continue;
        if (negated) {
          // "not twice": at most once more than ... read as fewer than n.
          max = n - 1;
        } else {
          min = max = n;
          once = n == 1;
        }
      }
      found = true;
    }
  }
  if (!found) return std::nullopt;
  // "at least twice but no more than three times": the other bound, said next (of the
  // same place).
  for (std::size_t k = marker ? *marker + 1 : stmt.items.size(); k < stmt.items.size(); ++k) {
    const Sym s = stmt.items[k].sym;
    if (s == Sym::prop) break;
    if ((s != Sym::at_most || max >= 0) && (s != Sym::at_least || min >= 0)) continue;
    for (std::size_t j = k + 1; j < stmt.items.size() && j < k + 3; ++j)
      if (stmt.items[j].sym == Sym::number) {
        (s == Sym::at_most ? max : min) = stmt.items[j].value;
        break;
      }
  }
  // "a can be visited three times but not more": a permission of up to three.
  if (min == max && min > 0 && stmt.has_permission() && !stmt.has(Sym::exactly)) min = -1;
  std::vector<Construction> out;
  const bool sequence_words =
      stmt.any_of({Sym::then, Sym::after, Sym::before, Sym::in_order, Sym::first, Sym::until});
  if (stmt.props.size() >= 2 &&
      (stmt.has(Sym::neg) || stmt.has(Sym::never) || stmt.has(Sym::avoid)) && sequence_words) {
    // "do not visit b until you have visited a exactly once": the constraint, and the
    // count on the place it follows.
    auto au = read_avoid_until(stmt);
    if (!au) return std::nullopt;
    std::optional<std::string> counted;
    for (std::size_t k = 0; k < stmt.items.size(); ++k)
      if (stmt.items[k].sym == Sym::prop)
        counted = stmt.items[k].prop;
      else if (stmt.is_count_marker(k))
        break;
    if (counted) {
      Construction c;
      c.kind = Construction::Kind::count;
      c.chain = {{*counted}};
      c.min = min;
      c.max = max;
      c.once_mark = once || (max == 1 && min <= 1);
      au->push_back(c);
    }
    return au;
  }
  if (stmt.props.size() >= 2 && sequence_words) {
    // "visit a only once, then b": the places of a strict tour.
    auto seq = read_sequence(stmt);
    if (seq) {
      Construction c = *seq;
      if (min <= 1 && max == 1) c.strict = c.ordered = true;
      return std::vector<Construction>{c};
    }
  }
  // "visit a once without visiting b": the count is of the places before the negation, the
  // places after it are avoided.
  std::vector<std::string> counted = stmt.props;
  std::optional<std::size_t> negation;
  for (std::size_t k = 0; k < stmt.items.size() && !negation; ++k)
    if (stmt.items[k].sym == Sym::neg || stmt.items[k].sym == Sym::never ||
        stmt.items[k].sym == Sym::avoid)
      negation = k;
  if (negation) {
    auto head = stmt.props_in(0, *negation);
    auto tail = stmt.props_in(*negation, stmt.items.size());
    std::erase_if(tail, [&head](const std::string& p) {
      return std::find(head.begin(), head.end(), p) != head.end();
    });
    bool count_in_head = false;
    for (std::size_t k = 0; k < *negation; ++k)
      count_in_head = count_in_head || stmt.is_count_marker(k);
    if (!head.empty() && !tail.empty() && count_in_head) {
      counted = head;
      out.push_back(construction_of(Construction::Kind::avoid, tail));
    }
  }
  for (const auto& p : counted) {
    Construction c;
    c.kind = Construction::Kind::count;
    c.chain = {{p}};
    c.min = min;
    c.max = max;
    c.once_mark = once || (max == 1 && min <= 1);
    out.push_back(c);
  }
  return out;
}

}  // namespace tandem::nl::detail
