// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline command grammar's readers of conditions, reactions and waits: "if you
/// have not been to a, do not go to b", "whenever a, go to b", "stay at a until b".

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <tandem/nl/detail/offline_construction.hpp>
#include <tandem/nl/detail/offline_statement.hpp>
#include <tandem/nl/detail/offline_statements.hpp>

namespace tandem::nl::detail {

/// "if you have not been to a yet, do not go to b": not b until a.
inline std::optional<Construction> read_negative_condition(const Statement& stmt) {
  if (stmt.props.size() != 2) return std::nullopt;
  std::size_t k = 0;
  while (k < stmt.items.size() && is_light(stmt.items[k].sym)) ++k;
  if (k >= stmt.items.size() ||
      (stmt.items[k].sym != Sym::if_ && stmt.items[k].text != "as long as"))
    return std::nullopt;
  std::size_t j = k + 1;
  bool negated = false;
  while (j < stmt.items.size() && stmt.items[j].sym != Sym::prop) {
    negated = negated || stmt.items[j].sym == Sym::neg || stmt.items[j].sym == Sym::never;
    ++j;
  }
  if (!negated || j >= stmt.items.size()) return std::nullopt;
  bool second_negation = false;
  for (std::size_t m = j + 1; m < stmt.items.size(); ++m)
    second_negation = second_negation || stmt.items[m].sym == Sym::neg ||
                      stmt.items[m].sym == Sym::never || stmt.items[m].sym == Sym::avoid;
  if (!second_negation) return std::nullopt;
  Construction c;
  c.kind = Construction::Kind::avoid_until;
  c.b = stmt.items[j].prop;
  c.a = stmt.props[0] == c.b ? stmt.props[1] : stmt.props[0];
  // "if you do not go to a, do not go to b next": b only right after a.
  for (const auto& it : stmt.items)
    if (it.sym == Sym::immediately || (it.sym == Sym::then && it.text == "next")) {
      c.kind = Construction::Kind::reaction;
      std::swap(c.a, c.b);
      c.response = Construction::Response::before_next;
      c.responses = {c.b};
      break;
    }
  return c;
}

inline std::optional<Construction> read_reaction(const Statement& stmt) {
  if (stmt.props.size() < 2) return std::nullopt;
  // "once you have visited a, you can visit b": a gate (read_avoid_until), no reaction.
  if ((stmt.has_permission() || stmt.has(Sym::only)) && !stmt.has(Sym::neg) &&
      !stmt.has(Sym::never) && !stmt.has(Sym::avoid) &&
      (stmt.has(Sym::once_conj) || stmt.has(Sym::after)) && !stmt.has(Sym::whenever) &&
      !stmt.has(Sym::immediately))
    return std::nullopt;
  // "after leaving a, do not go back to it before b": one visit, not a reaction.
  for (std::size_t k = 0; k < stmt.items.size(); ++k)
    if (stmt.items[k].sym == Sym::revisit && k > 0) {
      bool negated = false;
      for (std::size_t j = k; j-- > 0 && !negated;) {
        if (stmt.items[j].sym == Sym::comma || stmt.items[j].sym == Sym::stop) break;
        negated = stmt.items[j].sym == Sym::neg || stmt.items[j].sym == Sym::never;
      }
      const auto object = stmt.prop_after(k + 1);
      std::optional<std::size_t> object_at;
      for (std::size_t j = k + 1; j < stmt.items.size() && !object_at; ++j)
        if (stmt.items[j].sym == Sym::prop) object_at = j;
      const bool bare = !object || (object_at && *object_at > k + 2) || *object == stmt.props[0];
      if (negated && bare) return std::nullopt;
    }
  auto trig = stmt.find(Sym::whenever);
  if (!trig) trig = stmt.find(Sym::once_conj);
  if (!trig) trig = stmt.find(Sym::if_);
  const bool imm = stmt.has(Sym::immediately);
  const bool iff = stmt.has(Sym::iff);
  auto after_pos = stmt.find(Sym::after);
  auto before_pos = stmt.find(Sym::before);
  Construction c;
  c.kind = Construction::Kind::reaction;
  if (iff) trig = stmt.find(Sym::iff);
  if (!trig) {
    // "every visit to a", "each visit to a"
    for (std::size_t k = 0; k + 1 < stmt.items.size() && !trig; ++k)
      if (stmt.items[k].sym == Sym::each &&
          (stmt.items[k + 1].sym == Sym::visit || stmt.items[k + 1].sym == Sym::revisit ||
           stmt.items[k + 1].sym == Sym::times || stmt.items[k + 1].text == "occurrence" ||
           stmt.items[k + 1].text == "appearance" || stmt.items[k + 1].text == "sighting" ||
           stmt.items[k + 1].text == "observation" || stmt.items[k + 1].text == "encounter" ||
           stmt.items[k + 1].text == "detection" ||
           (stmt.items[k + 1].sym == Sym::prop &&
            (stmt.items[k].text == "every" || stmt.items[k].text == "each") &&
            stmt.props.size() >= 2 && stmt.items[k + 1].prop == stmt.props[0])))
        trig = k;
  }
  const bool negated = stmt.has(Sym::neg) || stmt.has(Sym::never) || stmt.has(Sym::avoid);
  auto only_right_after = [&c](const std::string& earlier, const std::string& later) {
    c.a = earlier;
    c.b = later;
    c.response = Construction::Response::before_next;
    c.responses = {c.b};
    return c;
  };
  // "each b comes right after an a", "every b is immediately preceded by a": every b comes
  // right after an a.
  if (trig && stmt.items[*trig].sym == Sym::each && imm) {
    std::optional<std::size_t> rel = stmt.find(Sym::after, *trig + 1);
    if (!rel) rel = stmt.find(Sym::preceded, *trig + 1);
    const auto later = stmt.prop_after(*trig + 1);
    const auto earlier = rel ? stmt.prop_after(*rel + 1) : std::nullopt;
    if (later && earlier && *later != *earlier) return only_right_after(*earlier, *later);
  }
  // "never be at b unless you just came from a": b only right after a.
  if (negated && stmt.props.size() == 2)
    if (auto u = stmt.find(Sym::until)) {
      const auto released = stmt.prop_after(*u + 1);
      const auto held = stmt.prop_before(*u);
      if (stmt.find(Sym::immediately, *u) && released && held && *released != *held)
        return only_right_after(*released, *held);
    }
  // "b never occurs other than right after a", "b is off limits except right after a".
  if (negated && imm && stmt.props.size() == 2)
    for (std::size_t k = 0; k + 1 < stmt.items.size(); ++k) {
      const std::string& w = stmt.items[k].text;
      const bool except = w == "except" || w == "except for" || w == "apart from" ||
                          w == "save for" || w == "other than";
      if (!except) continue;
      const auto after = stmt.find(Sym::after, k);
      const auto later = stmt.prop_before(k);
      const auto earlier = after ? stmt.prop_after(*after + 1) : std::nullopt;
      if (stmt.find(Sym::immediately, k) && later && earlier && *later != *earlier)
        return only_right_after(*earlier, *later);
      break;
    }
  // "you may only be at b if you were at a just before": b only right after a.
  if (trig && stmt.items[*trig].sym == Sym::if_ && imm && stmt.props.size() == 2) {
    const auto only = stmt.find(Sym::only);
    const auto later = stmt.prop_before(*trig);
    const auto earlier = stmt.prop_after(*trig + 1);
    if (only && *only < *trig && stmt.find(Sym::before, *trig) && later && earlier &&
        *later != *earlier)
      return only_right_after(*earlier, *later);
  }
  auto preceded = stmt.find(Sym::preceded);
  auto then_pos = stmt.find(Sym::then);
  // A trigger with no place after it ("b right after a, every time") is no trigger.
  if (trig && !stmt.prop_after(*trig + 1) && !iff) trig.reset();
  if (imm && preceded && then_pos && stmt.props.size() == 2) {
    // "(every) a is immediately followed by b, and (every) b is immediately preceded by a"
    c.a = stmt.props[0];
    c.b = stmt.props[1];
    c.response = Construction::Response::iff_next;
    c.responses = {c.b};
    return c;
  }
  // "visit b right after a, and only right after a", "b right after a, and only then":
  // every a is followed by b and every b follows an a.
  if (!trig && imm && stmt.has(Sym::only) && stmt.props.size() == 2 && !before_pos) {
    std::size_t afters = 0;
    for (const auto& it : stmt.items) afters += it.sym == Sym::after ? 1U : 0U;
    bool only_then = false;
    for (std::size_t k = 0; k + 1 < stmt.items.size(); ++k)
      only_then =
          only_then || (stmt.items[k].sym == Sym::only && stmt.items[k + 1].sym == Sym::then);
    if (after_pos && (afters >= 2 || only_then)) {
      auto earlier = stmt.prop_after(*after_pos + 1);
      std::optional<std::string> later = stmt.prop_before(*after_pos);
      if (earlier && later && *earlier != *later) {
        c.a = *earlier;
        c.b = *later;
        c.response = Construction::Response::iff_next;
        c.responses = {c.b};
        return c;
      }
    }
  }
  // "a must always be followed by b", "a implies b", "a is followed immediately by b".
  if (!trig && then_pos && !iff && !preceded) {
    const std::string& t = stmt.items[*then_pos].text;
    const bool follow = t.find("follow") != std::string::npos;
    const bool implies = t == "implies" || t == "imply" || t == "triggers" || t == "trigger" ||
                         t == "leads to" || t == "lead to" || t == "results in" || t == "causes" ||
                         t == "entails" || t == "means that" || t == "requires" ||
                         t == "calls for" || t == "is followed by" || t == "means" || t == "mean" ||
                         t == "obligates" || t == "necessitates" || t == "demands" ||
                         t == "forces" || t == "obliges" || t == "commits you to";
    // "a visit to a must be followed by a visit to b": a rule about every visit.
    bool modal_before = false;
    for (std::size_t k = 0; k < *then_pos; ++k)
      modal_before = modal_before || stmt.items[k].sym == Sym::modal;
    modal_before = modal_before || t.rfind("must ", 0) == 0 || t.rfind("should ", 0) == 0 ||
                   t.rfind("has to ", 0) == 0 || t.rfind("have to ", 0) == 0;
    const bool every = stmt.has(Sym::always) || stmt.has(Sym::each) || stmt.has(Sym::whenever) ||
                       (follow && modal_before);
    if (implies || (follow && (every || imm))) {
      std::optional<std::string> first = stmt.prop_before(*then_pos);
      if (first) {
        c.a = *first;
        for (const auto& p : stmt.props_in(*then_pos, stmt.items.size()))
          if (p != c.a) c.responses.push_back(p);
        if (!c.responses.empty()) {
          c.b = c.responses.front();
          c.response = imm ? Construction::Response::next : Construction::Response::eventually;
          // "visiting a means you can never visit b after that"
          for (std::size_t k = *then_pos; k < stmt.items.size(); ++k)
            if (stmt.items[k].sym == Sym::neg || stmt.items[k].sym == Sym::never ||
                stmt.items[k].sym == Sym::avoid)
              c.response = Construction::Response::avoid_after;
          return c;
        }
      }
    }
  }
  // "you have to visit b after a, every time", "always visit b sometime after a": a rule
  // about every visit to a (the time word names no place).
  if (!trig && !imm && after_pos && stmt.props.size() == 2 && !stmt.has(Sym::only) && !before_pos &&
      !stmt.has(Sym::neg) && !stmt.has(Sym::never) && !stmt.has(Sym::avoid) &&
      (stmt.has(Sym::always) || stmt.has(Sym::whenever) || stmt.has(Sym::each))) {
    auto earlier = stmt.prop_after(*after_pos + 1);
    std::optional<std::string> later = stmt.prop_before(*after_pos);
    if (earlier && later && *earlier != *later) {
      c.a = *earlier;
      c.b = *later;
      c.response = Construction::Response::eventually;
      c.responses = {c.b};
      return c;
    }
  }
  // "b only happens right after a": every b comes right after an a.
  if (!trig && imm && after_pos && stmt.has(Sym::only) && !before_pos) {
    auto earlier = stmt.prop_after(*after_pos + 1);
    std::optional<std::string> later = stmt.prop_before(*after_pos);
    if (earlier && later && *earlier != *later) {
      c.a = *earlier;
      c.b = *later;
      c.response = Construction::Response::before_next;
      c.responses = {c.b};
      return c;
    }
  }
  if (!trig && imm && preceded && then_pos && stmt.props.size() == 2) {
    // "a is immediately followed by b, and b is immediately preceded by a"
    c.a = stmt.props[0];
    c.b = stmt.props[1];
    c.response = Construction::Response::iff_next;
    c.responses = {c.b};
    return c;
  }
  if (!trig && imm && preceded) {
    // "b is immediately preceded by a": every b comes right after an a.
    auto earlier = stmt.prop_after(*preceded + 1);
    std::optional<std::string> later = stmt.prop_before(*preceded);
    if (!earlier || !later || *earlier == *later) return std::nullopt;
    c.a = *earlier;
    c.b = *later;
    c.response = Construction::Response::before_next;
    c.responses = {c.b};
    return c;
  }
  if (!trig && imm && then_pos && (stmt.has(Sym::always) || stmt.has(Sym::each))) {
    // "a is always immediately followed by b"
    c.a = stmt.props[0];
    for (const auto& p : stmt.props)
      if (p != c.a) c.responses.push_back(p);
    c.b = c.responses.front();
    c.response = Construction::Response::next;
    return c;
  }
  if (!trig && imm && after_pos && !before_pos) trig = after_pos;
  if (!trig && after_pos && !stmt.has(Sym::only) &&
      (stmt.has(Sym::neg) || stmt.has(Sym::never) || stmt.has(Sym::avoid)))
    trig = after_pos;  // "after a, never b"
  if (!trig && imm && before_pos) {
    // "a right before b": every b comes right after an a; "a right before b and b right
    // after a": a exactly when b comes next.
    auto later = stmt.prop_after(*before_pos + 1);
    if (!later) return std::nullopt;
    c.b = *later;
    for (const auto& p : stmt.props)
      if (p != *later) {
        c.a = p;
        break;
      }
    if (c.a.empty()) return std::nullopt;
    c.response = after_pos ? Construction::Response::iff_next : Construction::Response::before_next;
    c.responses = {c.b};
    return c;
  }
  if (!trig) return std::nullopt;
  auto t = stmt.prop_after(*trig + 1);
  if (!t) return std::nullopt;
  c.a = *t;
  for (const auto& p : stmt.props)
    if (p != c.a) c.responses.push_back(p);
  if (c.responses.empty()) return std::nullopt;
  c.b = c.responses.front();
  if (iff) {
    // "b exactly when a": the trigger of the statement is the other place; "you go to b
    // next if and only if you are at a" is the next step.
    bool next_word = imm;
    for (const auto& it : stmt.items)
      next_word =
          next_word || (it.sym == Sym::then && (it.text == "next" || it.text == "the next"));
    if (next_word && !imm) {
      c.response = Construction::Response::iff_next;
      c.responses = {c.b};
      // The place of the next step is the one nearest the word "next".
      std::size_t np = 0;
      for (std::size_t k = 0; k < stmt.items.size(); ++k)
        if (stmt.items[k].sym == Sym::then &&
            (stmt.items[k].text == "next" || stmt.items[k].text == "the next"))
          np = k;
      std::size_t best = stmt.items.size();
      std::string near;
      for (std::size_t k = 0; k < stmt.items.size(); ++k)
        if (stmt.items[k].sym == Sym::prop) {
          const std::size_t d = k > np ? k - np : np - k;
          if (d < best) {
            best = d;
            near = stmt.items[k].prop;
          }
        }
      if (stmt.props.size() == 2 && !near.empty()) {
        c.b = near;
        c.a = near == stmt.props[0] ? stmt.props[1] : stmt.props[0];
        c.responses = {c.b};
        return c;
      }
    }
    c.response = imm ? Construction::Response::iff_next : Construction::Response::iff_eventually;
    std::swap(c.a, c.b);
    if (imm && stmt.props.size() == 2) {
      // The place nearest the word of immediacy is the one of the next step.
      const std::size_t ip = *stmt.find(Sym::immediately);
      std::size_t best = stmt.items.size();
      std::string near;
      for (std::size_t k = 0; k < stmt.items.size(); ++k)
        if (stmt.items[k].sym == Sym::prop) {
          const std::size_t d = k > ip ? k - ip : ip - k;
          if (d < best) {
            best = d;
            near = stmt.items[k].prop;
          }
        }
      c.b = near;
      c.a = near == stmt.props[0] ? stmt.props[1] : stmt.props[0];
    }
    c.responses = {c.b};
    return c;
  }
  // "whenever you visit a, go to b next": "next" in a reaction is the next step.
  if (!imm)
    for (const auto& it : stmt.items)
      if (it.sym == Sym::then && (it.text == "next" || it.text == "the next"))
        c.response = Construction::Response::next;
  // "whenever a, go to b right after, and at no other time", "..., and only then": b
  // exactly right after a.
  bool otherwise = false, only_then = false;
  for (std::size_t k = 0; k < stmt.items.size(); ++k) {
    const Sym s = stmt.items[k].sym;
    if (s == Sym::only && k + 1 < stmt.items.size() && stmt.items[k + 1].sym == Sym::then)
      only_then = true;
    if (s != Sym::neg && s != Sym::never) continue;
    for (std::size_t j = k + 1; j < stmt.items.size() && j <= k + 3; ++j) {
      const std::string& w = stmt.items[j].text;
      otherwise = otherwise || w == "otherwise" || w == "else" ||
                  w.find("other time") != std::string::npos ||
                  ((w == "other" || w == "any other") && j + 1 < stmt.items.size() &&
                   (stmt.items[j + 1].sym == Sym::times || stmt.items[j + 1].text == "moment" ||
                    stmt.items[j + 1].text == "step" || stmt.items[j + 1].text == "point"));
    }
  }
  const bool next_step = imm || c.response == Construction::Response::next;
  if ((otherwise || only_then) && next_step && c.responses.size() == 1)
    c.response = Construction::Response::iff_next;
  else if (negated)
    c.response = Construction::Response::avoid_after;
  else if (imm)
    c.response = Construction::Response::next;
  return c;
}

inline std::optional<Construction> read_wait(const Statement& stmt) {
  if (stmt.props.size() < 2) return std::nullopt;
  auto stay = stmt.find(Sym::stay);
  const bool negated_leave = stmt.has(Sym::leave) && (stmt.has(Sym::neg) || stmt.has(Sym::never));
  if (!stay && negated_leave) stay = stmt.find(Sym::leave);
  const bool negated = stmt.has(Sym::neg) || stmt.has(Sym::never) || stmt.has(Sym::avoid);
  if (!stay && !negated) {
    // "a until b", "a must hold until b", "keep visiting a until b": a place that holds
    // until another (no negation: that is avoidance).
    auto u = stmt.find(Sym::until);
    if (u && *u > 0 && !stmt.has(Sym::before) && !stmt.has(Sym::after)) {
      std::optional<std::string> held = stmt.prop_before(*u);
      auto b = stmt.prop_after(*u + 1);
      if (held && b && *held != *b) {
        Construction c;
        c.kind = Construction::Kind::wait;
        c.a = *held;
        c.b = *b;
        return c;
      }
    }
  }
  if (!stay) return std::nullopt;
  auto until = stmt.find(Sym::until);
  if (!until) until = stmt.find(Sym::before);
  if (!until && stmt.items[*stay].text.rfind("wait", 0) == 0)
    for (std::size_t k = *stay + 1; k < stmt.items.size() && !until; ++k)
      if (stmt.items[k].text == "for" && stmt.prop_before(k) && stmt.prop_after(k + 1))
        until = k;  // "wait at a for b"
  if (!until) return std::nullopt;
  auto a = stmt.prop_after(*stay + 1);
  auto b = stmt.prop_after(*until + 1);
  if (a && b && *a == *b && *stay > 0) {
    // "go to a and stay there until b": the place before "stay".
    if (auto before = stmt.prop_before(*stay)) a = before;
  }
  if (!a || !b || *a == *b) {
    // "until b, stay at a".
    if (b && *until < *stay) a = stmt.prop_after(*stay + 1);
    if (!a || !b || *a == *b) return std::nullopt;
  }
  Construction c;
  c.kind = Construction::Kind::wait;
  c.a = *a;
  c.b = *b;
  return c;
}

}  // namespace tandem::nl::detail
