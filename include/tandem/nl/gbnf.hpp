// SPDX-License-Identifier: MIT
#pragma once
/// \file GBNF grammars (llama.cpp's grammar format) of the formula syntax, with the
/// world's vocabulary as the propositions, for servers that constrain decoding
/// (llama.cpp's `grammar` field; vLLM's structured outputs take the same text).
///
/// Every string the command grammar derives is a formula that `ltl::parse` reads, and it
/// uses only the vocabulary: binary operators are written with one space on each side,
/// prefix operators `F G X X[!]` with one space after, and each proposition as
/// `ltl::to_string` prints it (quoted when it would not lex back as itself). The levels
/// follow the parser's precedence table (`->`/`<->` lowest, then `|`, `&`, `U W R`, then the
/// prefix operators). An empty vocabulary allows any double-quoted name.

#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>

namespace tandem::nl {

struct GbnfOptions {
  bool next = true;         ///< allow `X` (weak next)
  bool strong_next = true;  ///< allow `X[!]`
  bool release = true;      ///< allow `R` and `W`
  bool constants = true;    ///< allow `true` and `false`
};

/// A GBNF literal (`"..."`) for `text`, with `"`, `\` and control characters escaped.
std::string gbnf_literal(std::string_view text);

/// The grammar of a command's formula over `vocabulary` (root rule `root`).
std::string formula_grammar(const std::vector<std::string>& vocabulary,
                            const GbnfOptions& options = {});

/// The grammar of a preference: a conjunction of task literals (`vacuum & !mop`).
std::string preference_grammar(const std::vector<std::string>& tasks);

// Implementation

namespace detail::gbnf {

inline std::string prop_rule(const std::vector<std::string>& vocabulary) {
  if (vocabulary.empty()) return "prop ::= \"\\\"\" [a-zA-Z0-9_ ]+ \"\\\"\"\n";
  std::string r = "prop ::= ";
  for (std::size_t i = 0; i < vocabulary.size(); ++i) {
    if (i != 0) r += " | ";
    r += gbnf_literal(ltl::to_string(ltl::Formula::ap(vocabulary[i])));
  }
  return r + "\n";
}

}  // namespace detail::gbnf

inline std::string gbnf_literal(std::string_view text) {
  static constexpr char hex[] = "0123456789ABCDEF";
  std::string out = "\"";
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\r') {
      out += "\\r";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7F) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xF];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

inline std::string formula_grammar(const std::vector<std::string>& vocabulary,
                                   const GbnfOptions& options) {
  std::string g = "# LTL formulas in Spot syntax (tandem::nl::formula_grammar)\n";
  g += "root ::= formula\n";
  g += "formula ::= disj ((\" -> \" | \" <-> \") formula)?\n";
  g += "disj ::= conj (\" | \" conj)*\n";
  g += "conj ::= binary (\" & \" binary)*\n";
  g += options.release ? "binary ::= unary ((\" U \" | \" W \" | \" R \") binary)?\n"
                       : "binary ::= unary (\" U \" binary)?\n";
  std::string prefix = "\"F \" | \"G \"";
  if (options.next) prefix += " | \"X \"";
  if (options.strong_next) prefix += " | \"X[!] \"";
  g += "unary ::= \"!\" unary | (" + prefix + ") unary | atom\n";
  g += options.constants ? "atom ::= prop | \"true\" | \"false\" | \"(\" formula \")\"\n"
                         : "atom ::= prop | \"(\" formula \")\"\n";
  g += detail::gbnf::prop_rule(vocabulary);
  return g;
}

inline std::string preference_grammar(const std::vector<std::string>& tasks) {
  std::string g = "# task preferences (tandem::nl::preference_grammar)\n";
  g += "root ::= literal (\" & \" literal)*\n";
  g += "literal ::= \"!\"? prop\n";
  g += detail::gbnf::prop_rule(tasks);
  return g;
}

}  // namespace tandem::nl
