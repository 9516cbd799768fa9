// SPDX-License-Identifier: MIT
#pragma once
/// \file A small Spot-syntax printer for the parser's own tests, fuzzer and benchmark.
///
/// Independent of `ltl/print.hpp` on purpose (an oracle should not share code with what it
/// checks): it prints with the fewest parentheses that Spot's precedence table allows, so
/// that reading the text back exercises precedence and associativity, and it can pick a
/// random spelling of every operator and random blanks (`Spelling::random`).

#include <cstdint>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/formula.hpp>

namespace tandem::testing {

class SpotPrinter {
 public:
  /// Plain Spot spellings (`&`, `|`, `->`, `X[!]`, ...), glued prefix operators (`Fp0`).
  SpotPrinter() = default;
  /// Random spellings and blanks, drawn from `seed`.
  explicit SpotPrinter(std::uint64_t seed) : random_(true), rng_(seed) {}

  std::string operator()(ltl::Formula f) {
    std::string out;
    print(f, 0, out);
    return out;
  }

  /// A proposition name as the infix parser reads it (quoted when it must be).
  static std::string name(std::string_view n) {
    bool plain = !n.empty() && is_start(n[0]);
    for (char c : n) plain = plain && (is_start(c) || (c >= '0' && c <= '9'));
    if (plain) {
      const bool glued = (n[0] == 'F' || n[0] == 'G' || n[0] == 'X') && n.size() > 1 &&
                         !(n[1] >= '0' && n[1] <= '9');
      const bool reserved = n == "U" || n == "W" || n == "R" || n == "V" || n == "M" || n == "N" ||
                            n == "X" || n == "F" || n == "G" || n == "xor" || lower(n) == "true" ||
                            lower(n) == "false";
      if (!glued && !reserved) return std::string(n);
    }
    std::string q = "\"";
    for (char c : n) {
      if (c == '"' || c == '\\') q.push_back('\\');
      q.push_back(c);
    }
    q.push_back('"');
    return q;
  }

 private:
  static bool is_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.';
  }
  static std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r) {
      if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return r;
  }

  // Precedence levels: 1 -> <->, 2 |, 3 ^, 4 &, 5 U W R M, 6 prefix, 7 atoms.
  static int level(ltl::Op op) {
    switch (op) {
      case ltl::Op::implication:
      case ltl::Op::equivalence:
        return 1;
      case ltl::Op::disjunction:
        return 2;
      case ltl::Op::exclusive_or:
        return 3;
      case ltl::Op::conjunction:
        return 4;
      case ltl::Op::until:
      case ltl::Op::release:
      case ltl::Op::weak_until:
      case ltl::Op::strong_release:
        return 5;
      case ltl::Op::negation:
      case ltl::Op::next:
      case ltl::Op::strong_next:
      case ltl::Op::finally:
      case ltl::Op::globally:
        return 6;
      default:
        return 7;
    }
  }

  std::string_view pick(std::initializer_list<std::string_view> options) {
    if (!random_) return *options.begin();
    std::uniform_int_distribution<std::size_t> d(0, options.size() - 1);
    return options.begin()[d(rng_)];
  }
  bool coin() { return random_ && std::uniform_int_distribution<int>(0, 2)(rng_) == 0; }
  void blank(std::string& out) {
    if (!random_) return;
    switch (std::uniform_int_distribution<int>(0, 9)(rng_)) {
      case 0:
        out += "  ";
        break;
      case 1:
        out += '\t';
        break;
      case 2:
        out += "\n";
        break;
      case 3:
        out += " /* c */ ";
        break;
      default:
        break;
    }
  }

  std::string_view spelling(ltl::Op op) {
    using ltl::Op;
    switch (op) {
      case Op::negation:
        return pick({"!", "~", "\u00ac"});
      case Op::next:
        return pick({"X", "\u25cb", "\u25ef"});
      case Op::strong_next:
        return pick({"X[!]", "N ", "\u24cd"});
      case Op::finally:
        return pick({"F", "<>", "\u25c7"});
      case Op::globally:
        return pick({"G", "[]", "\u25a1"});
      case Op::exclusive_or:
        return pick({" ^ ", " xor ", " \u2295 "});
      case Op::implication:
        return pick({" -> ", " --> ", " => ", " \u2192 ", " \u21d2 "});
      case Op::equivalence:
        return pick({" <-> ", " <--> ", " <=> ", " \u2194 ", " \u21d4 "});
      case Op::until:
        return " U ";
      case Op::release:
        return pick({" R ", " V "});
      case Op::weak_until:
        return " W ";
      case Op::strong_release:
        return " M ";
      case Op::conjunction:
        return pick({" & ", " && ", " /\\ ", " \u2227 ", "&"});
      case Op::disjunction:
        return pick({" | ", " || ", " \\/ ", " \u2228 ", "|"});
      default:
        return "?";
    }
  }

  /// Prints `f` where the context needs at least precedence `need`.
  void print(ltl::Formula f, int need, std::string& out) {
    const int mine = level(f.op());
    const bool parens = mine < need || (mine < 7 && coin() && random_);
    if (parens) out += '(';
    blank(out);
    switch (f.op()) {
      case ltl::Op::tt:
        out += pick({"true", "1", "TRUE"});
        break;
      case ltl::Op::ff:
        out += pick({"false", "0", "False"});
        break;
      case ltl::Op::ap:
        out += name(f.ap_name());
        break;
      case ltl::Op::negation:
      case ltl::Op::next:
      case ltl::Op::strong_next:
      case ltl::Op::finally:
      case ltl::Op::globally: {
        const std::string_view s = spelling(f.op());
        out += s;
        // A letter operator before a digit would glue into a proposition (`F0`).
        const ltl::Formula k = f[0];
        // Nor may it glue into the constant: F then `alse` reads `False` (found by the fuzzer).
        const bool letter = s.back() == 'X' || s.back() == 'F' || s.back() == 'G';
        const bool makes_constant =
            k.is_ap() && lower(std::string(1, s.back()) + std::string(k.ap_name())) == "false";
        if (s.back() != ' ' && letter && (k.is_constant() || makes_constant)) out += ' ';
        print(k, 6, out);
        break;
      }
      case ltl::Op::conjunction:
      case ltl::Op::disjunction:
        for (std::size_t i = 0; i < f.arity(); ++i) {
          if (i > 0) out += spelling(f.op());
          print(f[i], mine + 1, out);
        }
        break;
      case ltl::Op::exclusive_or:  // left associative
        print(f[0], mine, out);
        out += spelling(f.op());
        print(f[1], mine + 1, out);
        break;
      default:  // right associative: -> <-> U W R M
        print(f[0], mine + 1, out);
        out += spelling(f.op());
        print(f[1], mine, out);
        break;
    }
    blank(out);
    if (parens) out += ')';
  }

  bool random_ = false;
  std::mt19937_64 rng_{0};
};

}  // namespace tandem::testing
