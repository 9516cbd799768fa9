// SPDX-License-Identifier: MIT
#pragma once
/// \file Printing formulas: Spot syntax (round-trips through `parse`), Unicode, LaTeX, prefix.
///
/// **Spot syntax** (the default) is what `tandem::ltl::parse` reads back to the very same
/// node: `parse(to_string(f)) == f`. It uses the parser's precedence table (lowest first):
///
/// | level | operators                         | associativity |
/// |-------|-----------------------------------|---------------|
/// | 1     | `->` `<->`                        | right         |
/// | 2     | `\|`                              | left (n-ary)  |
/// | 3     | `xor`                             | left          |
/// | 4     | `&`                               | left (n-ary)  |
/// | 5     | `U` `R` `W` `M`                   | right         |
/// | 6+    | `F` `G`, then `X` `X[!]`, then `!`| prefix        |
///
/// Parentheses are the fewest that table needs, with one addition for readers used to
/// other tools (spin, NuSMV and LTLf2DFA disagree on the associativity of `U` and `->`): an
/// operand of `U R W M -> <->` that sits at the same level is always parenthesised, so
/// `a U (b U c)` and `a -> (b -> c)`, never `a U b U c`; and an operand `U R W M` of a
/// boolean connective is parenthesised as Spot prints it: `(!b U a) & F b`. Operands of `&` and `|` come in
/// their stored (canonical) order. Constants print as `1` and `0`, weak next as `X`,
/// strong next as `X[!]`. A proposition is printed bare when it lexes back as itself
/// (`[a-zA-Z_.][a-zA-Z0-9_.]*`, not a keyword), else in double quotes with `\"` and `\\`
/// escapes. Quoted are: names with other characters (`"desk a"`), the keywords `true`
/// `false` `xor` (any case) and `U R W M V X F G N`, and every name that starts with `F`,
/// `G` or `X`, because Spot's lexer glues `Fbook` into `F(book)` (so the proposition
/// `Fridge` prints as `"Fridge"`; `F0` would not need it, but is quoted too). `N` is an
/// operator only as a whole word, so `North` stays bare.
///
/// **Unicode** (`¬ ∧ ∨ ⊕ → ↔ ○ ◇ □`, `X[!]` for strong next, `true`/`false`) uses the same
/// table and quoting, and also parses back to the same node.
///
/// **LaTeX** (math mode): `\lnot \land \lor \oplus \rightarrow \leftrightarrow`,
/// `\mathbf{X}`, `\mathbf{X}[!]`, `\mathbf{F}`, `\mathbf{G}`, `\mathbin{\mathbf{U}}` ...,
/// `\top`/`\bot`, propositions in `\mathit{...}` with TeX's special characters escaped.
/// For reading only.
///
/// **Prefix** is LBT notation as in the Lang2LTL data: one space between tokens,
/// `! & | ^ i e X F G U R W M`, `t`/`f` for the constants, n-ary `&`/`|` as nested binary
/// operators (`& a & b c`). LBT has no strong next: `X[!] f` prints as `N f`, Tandem's
/// extension that `parse_prefix` reads, so prefix output round-trips to the same node.
/// Propositions that are not plain identifiers, or that are an operator
/// letter or a constant (`t`, `i`, `true`), are double-quoted.
///
/// Printing uses an explicit stack (no recursion: 100,000 nested `X` print fine) and costs
/// time linear in the length of the output. Shared subformulas are printed once per
/// occurrence, so the output is as long as the formula's syntax tree.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/detail/lexical.hpp>
#include <tandem/ltl/formula.hpp>

namespace tandem::ltl {

/// The output syntaxes of `to_string`.
enum class Syntax { spot, unicode, latex, prefix };

/// `f` in the chosen syntax (see the file comment).
std::string to_string(Formula f, Syntax syntax = Syntax::spot);

/// Does the proposition `name` need double quotes to lex back as itself in Spot syntax?
bool needs_quotes(std::string_view name) noexcept;

/// Writes `f` in Spot syntax.
template <class Traits>
std::basic_ostream<char, Traits>& operator<<(std::basic_ostream<char, Traits>& os, Formula f) {
  const std::string s = to_string(f);
  return os.write(s.data(), static_cast<std::streamsize>(s.size()));
}

// Implementation

namespace detail {

/// Binding level of a node's operator in infix syntax (higher binds tighter).
inline int print_level(Op op) noexcept {
  switch (op) {
    case Op::implication:
    case Op::equivalence:
      return 1;
    case Op::disjunction:
      return 2;
    case Op::exclusive_or:
      return 3;
    case Op::conjunction:
      return 4;
    case Op::until:
    case Op::release:
    case Op::weak_until:
    case Op::strong_release:
      return 5;
    default:
      return 6;  // unary operators, propositions and constants: never need parentheses
  }
}

/// The spellings of one infix syntax, indexed by Op.
struct InfixSpelling {
  std::string_view token[op_count];
  /// Put between a unary operator and an operand that is not parenthesised.
  std::string_view unary_gap[op_count];
};

inline const InfixSpelling& infix_spelling(Syntax syntax) noexcept {
  // Order of Op: ff tt ap ! X X[!] F G xor -> <-> U R W M & |
  static const InfixSpelling spot{
      {"0", "1", "", "!", "X", "X[!]", "F", "G", " xor ", " -> ", " <-> ", " U ", " R ", " W ",
       " M ", " & ", " | "},
      {"", "", "", "", " ", " ", " ", " ", "", "", "", "", "", "", "", "", ""}};
  static const InfixSpelling unicode{
      {"false", "true", "", "¬", "○", "X[!]", "◇", "□", " ⊕ ", " → ", " ↔ ", " U ", " R ", " W ",
       " M ", " ∧ ", " ∨ "},
      {"", "", "", "", "", " ", "", "", "", "", "", "", "", "", "", "", ""}};
  static const InfixSpelling latex{
      {"\\bot", "\\top", "", "\\lnot", "\\mathbf{X}", "\\mathbf{X}[!]", "\\mathbf{F}",
       "\\mathbf{G}", " \\oplus ", " \\rightarrow ", " \\leftrightarrow ",
       " \\mathbin{\\mathbf{U}} ", " \\mathbin{\\mathbf{R}} ", " \\mathbin{\\mathbf{W}} ",
       " \\mathbin{\\mathbf{M}} ", " \\land ", " \\lor "},
      {"", "", "", " ", " ", " ", " ", " ", "", "", "", "", "", "", "", "", ""}};
  switch (syntax) {
    case Syntax::unicode:
      return unicode;
    case Syntax::latex:
      return latex;
    default:
      return spot;
  }
}

inline void append_quoted(std::string& out, std::string_view name) {
  out += '"';
  for (char c : name) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
}

/// Is `name` one of the LBT prefix syntax's operator or constant tokens?
inline bool is_prefix_keyword(std::string_view name) noexcept {
  if (name.size() == 1) return std::string_view("tfieXNFGURWMV").find(name[0]) != name.npos;
  return iequals(name, "true") || iequals(name, "false");
}

inline void append_ap(std::string& out, std::string_view name, Syntax syntax) {
  switch (syntax) {
    case Syntax::spot:
    case Syntax::unicode:
      if (needs_quotes(name)) {
        append_quoted(out, name);
      } else {
        out += name;
      }
      return;
    case Syntax::prefix: {
      bool plain = is_ident_start(name[0]) && !is_prefix_keyword(name);
      for (char c : name) plain = plain && is_ident_char(c);
      if (plain) {
        out += name;
      } else {
        append_quoted(out, name);
      }
      return;
    }
    case Syntax::latex:
      out += "\\mathit{";
      for (char c : name) {
        switch (c) {
          case '_':
          case '{':
          case '}':
          case '$':
          case '&':
          case '#':
          case '%':
            out += '\\';
            out += c;
            break;
          case '\\':
            out += "\\backslash{}";
            break;
          case '^':
            out += "\\hat{}";
            break;
          case '~':
            out += "\\sim{}";
            break;
          case ' ':
            out += "\\ ";
            break;
          default:
            out += c;
        }
      }
      out += '}';
      return;
  }
}

/// One entry of the printer's explicit stack: a node to print, or a fixed text.
struct PrintItem {
  const Node* node;       ///< null for a text item
  std::string_view text;  ///< the text (static storage)
};

inline void print_prefix(std::string& out, Formula root) {
  static constexpr std::string_view token[op_count] = {"f", "t", "",  "!", "X", "N", "F", "G", "^",
                                                       "i", "e", "U", "R", "W", "M", "&", "|"};
  struct Item {
    const Node* node;     ///< null: print `text`
    std::uint32_t first;  ///< for an n-ary node: print operands first..arity-1
    std::string_view text;
  };
  std::vector<Item> stack{{root.node(), 0, {}}};
  bool first_token = true;
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (!first_token) out += ' ';
    first_token = false;
    const Node* n = it.node;
    if (n == nullptr) {
      out += it.text;
      continue;
    }
    if (n->op == Op::ap) {
      append_ap(out, n->name, Syntax::prefix);
      continue;
    }
    out += token[static_cast<std::size_t>(n->op)];
    if (is_nary(n->op)) {
      // `& k_first rest`: the rest is again an n-ary item unless one operand is left.
      if (it.first + 2 < n->arity) {
        stack.push_back({n, it.first + 1, {}});
      } else {
        stack.push_back({n->kids[it.first + 1], 0, {}});
      }
      stack.push_back({n->kids[it.first], 0, {}});
      continue;
    }
    for (std::uint32_t i = n->arity; i-- > 0;) stack.push_back({n->kids[i], 0, {}});
  }
}

inline void print_infix(std::string& out, Formula root, Syntax syntax) {
  const InfixSpelling& sp = infix_spelling(syntax);
  std::vector<PrintItem> stack{{root.node(), {}}};
  // Pushes the operand `k`, in parentheses when `paren`.
  auto push_child = [&stack](const Node* k, bool paren) {
    if (paren) stack.push_back({nullptr, ")"});
    stack.push_back({k, {}});
    if (paren) stack.push_back({nullptr, "("});
  };
  while (!stack.empty()) {
    const PrintItem it = stack.back();
    stack.pop_back();
    const Node* n = it.node;
    if (n == nullptr) {
      out += it.text;
      continue;
    }
    const auto op_index = static_cast<std::size_t>(n->op);
    if (n->op == Op::ap) {
      append_ap(out, n->name, syntax);
      continue;
    }
    if (n->arity <= 1) {
      out += sp.token[op_index];
      if (n->arity == 0) continue;
      const Node* k = n->kids[0];
      const bool paren = k->arity >= 2;
      push_child(k, paren);
      if (!paren) stack.push_back({nullptr, sp.unary_gap[op_index]});
      continue;
    }
    // Binary and n-ary: the operands, separated by the operator.
    const int level = print_level(n->op);
    const bool right_assoc = level == 1 || level == 5;
    for (std::uint32_t i = n->arity; i-- > 0;) {
      const int kl = print_level(n->kids[i]->op);
      // A binary temporal operand of a boolean connective is parenthesised for readers, as
      // Spot prints: `(a U b) & c`, not `a U b & c` (the same formula).
      bool paren = kl < level || (kl == 5 && level < 5);
      if (kl == level) {
        // Same level: xor is left-associative (its right operand needs parentheses); the
        // right-associative levels are always parenthesised (see the file comment).
        paren = right_assoc || i > 0;
      }
      push_child(n->kids[i], paren);
      if (i > 0) stack.push_back({nullptr, sp.token[op_index]});
    }
  }
}

}  // namespace detail

inline bool needs_quotes(std::string_view name) noexcept {
  if (name.empty() || !detail::is_ident_start(name[0])) return true;
  for (char c : name)
    if (!detail::is_ident_char(c)) return true;
  const char c0 = name[0];
  if (c0 == 'F' || c0 == 'G' || c0 == 'X') return true;  // F, Fbook = F(book), also X2
  if (name.size() == 1)
    return c0 == 'U' || c0 == 'R' || c0 == 'W' || c0 == 'M' || c0 == 'V' || c0 == 'N';
  return detail::iequals(name, "true") || detail::iequals(name, "false") ||
         detail::iequals(name, "xor");
}

inline std::string to_string(Formula f, Syntax syntax) {
  std::string out;
  out.reserve(std::size_t{4} * std::min<std::size_t>(f.tree_size(), std::size_t{1} << 20U));
  if (syntax == Syntax::prefix) {
    detail::print_prefix(out, f);
  } else {
    detail::print_infix(out, f, syntax);
  }
  return out;
}

}  // namespace tandem::ltl
