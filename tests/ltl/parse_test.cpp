// SPDX-License-Identifier: MIT
// Tests of the infix (Spot) and LBT prefix parsers: spellings, precedence, errors with
// pinned columns, vocabulary, deep nesting, the Lang2LTL dataset and seeded round trips.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>

#include "fuzz/spot_printer.hpp"
#include "support/random_formula.hpp"
#include "support/skip.hpp"

namespace parse_test {

using tandem::ltl::Formula;
using tandem::ltl::Op;
using tandem::ltl::parse;
using tandem::ltl::parse_prefix;
using tandem::ltl::ParseError;
using tandem::ltl::ParseOptions;
using tandem::ltl::try_parse;
using tandem::ltl::try_parse_prefix;

namespace {

Formula ap(const char* n) { return Formula::ap(n); }
const Formula a = Formula::ap("a");
const Formula b = Formula::ap("b");
const Formula c = Formula::ap("c");
const Formula d = Formula::ap("d");

/// The parse error for `text` (fails the test if it parses).
ParseError error_of(std::string_view text, const ParseOptions& options = {}) {
  auto r = try_parse(text, options);
  INFO("input: " << text);
  REQUIRE_FALSE(r);
  REQUIRE(r.error.has_value());
  return *r.error;
}

ParseError prefix_error_of(std::string_view text, const ParseOptions& options = {}) {
  auto r = try_parse_prefix(text, options);
  INFO("input: " << text);
  REQUIRE_FALSE(r);
  REQUIRE(r.error.has_value());
  return *r.error;
}

}  // namespace

TEST_CASE("Parse: every spelling of every operator", "[ltl][parse]") {
  using namespace tandem::ltl;
  struct Row {
    const char* text;
    Formula expected;
  };
  const std::vector<Row> rows = {
      {"true", Formula::tt()},
      {"TRUE", Formula::tt()},
      {"True", Formula::tt()},
      {"1", Formula::tt()},
      {"false", Formula::ff()},
      {"FALSE", Formula::ff()},
      {"fAlSe", Formula::ff()},
      {"0", Formula::ff()},
      {"!a", !a},
      {"~a", !a},
      {"\u00ac a", !a},
      {"a & b", a & b},
      {"a && b", a & b},
      {"a /\\ b", a & b},
      {"a \u2227 b", a & b},
      {"a \u2229 b", a & b},
      {"a | b", a | b},
      {"a || b", a | b},
      {"a \\/ b", a | b},
      {"a \u2228 b", a | b},
      {"a \u222a b", a | b},
      {"a + b", a | b},
      {"a ^ b", exclusive_or(a, b)},
      {"a xor b", exclusive_or(a, b)},
      {"a \u2295 b", exclusive_or(a, b)},
      {"a -> b", implies(a, b)},
      {"a --> b", implies(a, b)},
      {"a => b", implies(a, b)},
      {"a \u2192 b", implies(a, b)},
      {"a \u27f6 b", implies(a, b)},
      {"a \u21d2 b", implies(a, b)},
      {"a \u27f9 b", implies(a, b)},
      {"a <-> b", equiv(a, b)},
      {"a <--> b", equiv(a, b)},
      {"a <=> b", equiv(a, b)},
      {"a \u2194 b", equiv(a, b)},
      {"a \u21d4 b", equiv(a, b)},
      {"X a", next(a)},
      {"\u25cb a", next(a)},
      {"\u25ef a", next(a)},
      {"() a", next(a)},
      {"X[!] a", strong_next(a)},
      {"\u24cd a", strong_next(a)},
      {"N a", strong_next(a)},
      {"N(a)", strong_next(a)},
      {"N!a", strong_next(!a)},
      {"F a", finally(a)},
      {"<> a", finally(a)},
      {"\u25c7 a", finally(a)},
      {"\u22c4 a", finally(a)},
      {"\u2662 a", finally(a)},
      {"G a", globally(a)},
      {"[] a", globally(a)},
      {"\u25a1 a", globally(a)},
      {"\u2b1c a", globally(a)},
      {"\u25fb a", globally(a)},
      {"a U b", until(a, b)},
      {"a W b", weak_until(a, b)},
      {"a R b", release(a, b)},
      {"a V b", release(a, b)},
      {"a M b", strong_release(a, b)},
      {"\"desk a\"", ap("desk a")},
      {"\"say \\\"hi\\\"\"", ap("say \"hi\"")},
      {"\"back\\\\slash\"", ap("back\\slash")},
      {"\"a\\nb\"", ap("a\\nb")},  // other backslashes are kept
      {"\"U\" U \"N\"", until(ap("U"), ap("N"))},
      {"desk_a.1 & _x & .y", ap("desk_a.1") & ap("_x") & ap(".y")},
      {"/* a comment /* nested */ */ a /**/", a},
      {"\t a\n&\r\nb ", a & b},
  };
  for (const Row& row : rows) {
    INFO("input: " << row.text);
    CHECK(parse(row.text) == row.expected);
  }
}

TEST_CASE("Parse: Spot's lexical rules (gluing, greedy identifiers, N)", "[ltl][parse]") {
  using namespace tandem::ltl;
  CHECK(parse("Fbook") == finally(ap("book")));
  CHECK(parse("Xdesk_a") == next(ap("desk_a")));
  CHECK(parse("Fridge") == finally(ap("ridge")));  // Spot's trap: quote such names
  CHECK(parse("GoTo") == globally(ap("oTo")));
  CHECK(parse("\"Fridge\"") == ap("Fridge"));
  CHECK(parse("GFa") == globally(finally(a)));
  CHECK(parse("XFGa") == next(finally(globally(a))));
  CHECK(parse("F0") == ap("F0"));
  CHECK(parse("X2b") == ap("X2b"));
  CHECK(parse("F_x") == finally(ap("_x")));
  CHECK(parse("aUb") == ap("aUb"));
  CHECK(parse("Ub") == ap("Ub"));
  CHECK(parse("Na") == ap("Na"));
  CHECK(parse("North") == ap("North"));
  CHECK(parse("Xtrue") == Formula::tt());  // X true folds to true
  CHECK(parse("X false") == next(Formula::ff()));
  CHECK(parse("X[]a") == next(globally(a)));  // `[` after X that is no bound: `[]`
  CHECK(parse("F!a") == finally(!a));
  CHECK(parse("truex") == ap("truex"));
  CHECK(parse("xor_gate") == ap("xor_gate"));
}

TEST_CASE("Parse: the precedence and associativity table, row by row", "[ltl][parse]") {
  using namespace tandem::ltl;
  struct Row {
    const char* text;
    Formula expected;
  };
  const std::vector<Row> rows = {
      // level 1: -> <-> right associative, lowest
      {"a -> b -> c", implies(a, implies(b, c))},
      {"a <-> b <-> c", equiv(a, equiv(b, c))},
      {"a -> b <-> c", implies(a, equiv(b, c))},
      {"a <-> b -> c", equiv(a, implies(b, c))},
      {"a | b -> c", implies(a | b, c)},
      {"a -> b | c", implies(a, b | c)},
      // level 2: |
      {"a & b | c", (a & b) | c},
      {"a | b & c", a | (b & c)},
      {"a ^ b | c", exclusive_or(a, b) | c},
      {"a | b ^ c", a | exclusive_or(b, c)},
      // level 3: xor, left associative, tighter than |
      {"a ^ b ^ c", exclusive_or(exclusive_or(a, b), c)},
      {"a & b ^ c", exclusive_or(a & b, c)},
      {"a ^ b & c", exclusive_or(a, b & c)},
      // level 4: &
      {"a U b & c", until(a, b) & c},
      {"a & b U c", a & until(b, c)},
      // level 5: U W R M right associative
      {"a U b U c", until(a, until(b, c))},
      {"a U b R c", until(a, release(b, c))},
      {"a R b U c", release(a, until(b, c))},
      {"a W b M c", weak_until(a, strong_release(b, c))},
      {"(a U b) U c", until(until(a, b), c)},
      // level 6: prefix operators bind tighter than every binary operator
      {"F a U b", until(finally(a), b)},
      {"!a U b", until(!a, b)},
      {"! a U b", until(!a, b)},
      {"X a U b", until(next(a), b)},
      {"G a & b", globally(a) & b},
      {"a U F b", until(a, finally(b))},
      {"F G X a", finally(globally(next(a)))},
      {"!F!a", !finally(!a)},
      {"X[!]!a U b", until(strong_next(!a), b)},
      {"F(a U b)", finally(until(a, b))},
      // mixed
      {"a -> b U c & d", implies(a, until(b, c) & d)},
      {"!a & b | c -> d", implies((!a & b) | c, d)},
  };
  for (const Row& row : rows) {
    INFO("input: " << row.text);
    CHECK(parse(row.text) == row.expected);
  }
}

TEST_CASE("Parse: bounded operators expand to nested next", "[ltl][parse]") {
  using namespace tandem::ltl;
  CHECK(parse("X[3] a") == next(next(next(a))));
  CHECK(parse("X[0] a") == a);
  CHECK(parse("X[2!] a") == strong_next(strong_next(a)));
  CHECK(parse("F[0..2] a") == (a | next(a | next(a))));
  CHECK(parse("F[1..2] a") == next(a | next(a)));
  CHECK(parse("F[1:2] a") == parse("F[1..2] a"));
  CHECK(parse("F[1,2] a") == parse("F[1..2] a"));
  CHECK(parse("G[2..3] a") == next(next(a & next(a))));
  CHECK(parse("G[1..1] a") == next(a));
  CHECK(parse("F[2..$] a") == next(next(finally(a))));
  CHECK(parse("G[1..inf] a") == next(globally(a)));
  CHECK(parse("F[0..1!] a") == (a | strong_next(a)));
  CHECK(parse("X[2]a U b") == until(next(next(a)), b));
  CHECK(error_of("F[3..1] a").column() == 7);
  CHECK(error_of("F[3] a").column() == 4);
  CHECK(error_of("X[2").column() == 4);
  CHECK(error_of("X[99999999999] a").message().find("nesting limit") != std::string::npos);
}

TEST_CASE("Parse: n-ary operators canonicalise through the factories", "[ltl][parse]") {
  using namespace tandem::ltl;
  const Formula f = parse("c & (b & a) & b");
  CHECK(f == (a & b & c));
  CHECK(f.op() == Op::conjunction);
  CHECK(f.arity() == 3);
  CHECK(parse("a | (b | (c | d))") == parse("((a | b) | c) | d"));
  CHECK(parse("a & !a") == Formula::ff());
  CHECK(parse("!!a") == a);
  // A long chain is one factory call, not a quadratic fold.
  std::string text = "p0";
  for (int i = 1; i < 20000; ++i) text.append(" & p").append(std::to_string(i));
  CHECK(parse(text).arity() == 20000);
}

TEST_CASE("Parse: errors carry pinned lines, columns, messages and carets", "[ltl][parse]") {
  struct Golden {
    const char* text;
    std::size_t line;
    std::size_t column;
    const char* what;
    const char* caret;
  };
  const std::vector<Golden> goldens = {
      // one past the end: the ')' is missing
      {"F(a & b", 1, 8, "1:8: unexpected end of input; expected ')' to close the '(' at 1:2",
       "       ^"},
      {"(a U\n  b", 2, 4, "2:4: unexpected end of input; expected ')' to close the '(' at 1:1",
       "   ^"},
      {"a b", 1, 3, "1:3: unexpected proposition `b`; expected a binary operator or end of input",
       "  ^"},
      // column 6, the second U: it is the token that cannot stand there (Spot's first
      // message, "unexpected until operator", points there too), not the first U at 4
      {"p1 U U p2", 1, 6, "1:6: unexpected operator `U`; expected a formula", "     ^"},
      {"", 1, 1, "1:1: empty input", "^"},
      {"  \n /* only a comment */ ", 1, 1, "1:1: empty input", "^"},
      {"\"unterminated", 1, 1, "1:1: unclosed string: this '\"' has no closing '\"'", "^"},
      {"a # b", 1, 3, "1:3: unexpected character `#`; expected a binary operator or end of input",
       "  ^"},
      {"a &", 1, 4, "1:4: unexpected end of input; expected a formula", "   ^"},
      {"a &   ", 1, 7, "1:7: unexpected end of input; expected a formula", "      ^"},
      {"a & )", 1, 5, "1:5: unexpected ')'; expected a formula", "    ^"},
      {"(a))", 1, 4, "1:4: unexpected ')'; expected a binary operator or end of input", "   ^"},
      {"F", 1, 2, "1:2: unexpected end of input; expected a formula", " ^"},
      {"()", 1, 3, "1:3: unexpected end of input; expected a formula", "  ^"},
      {"a U", 1, 4, "1:4: unexpected end of input; expected a formula", "   ^"},
      // columns count code points: ¬ and ∧ are one column each
      {"\u00aca \u2227 \u2227 b", 1, 6, "1:6: unexpected operator `\u2227`; expected a formula",
       "     ^"},
      {"a \u2227 b c", 1, 7,
       "1:7: unexpected proposition `c`; expected a binary operator or end of input", "      ^"},
      {"a & \"\"", 1, 5, "1:5: empty proposition name \"\"", "    ^"},
      {"a /* never closed", 1, 3, "1:3: unclosed comment: this '/*' has no closing '*/'", "  ^"},
      {"a & b\n& (c |\n\td", 3, 3,
       "3:3: unexpected end of input; expected ')' to close the '(' at 2:3", "\t ^"},
      {"a -> xor", 1, 6, "1:6: unexpected operator `xor`; expected a formula", "     ^"},
      {"a & 12", 1, 5, "1:5: unexpected `12`; expected a formula", "    ^"},
      {"a = 0", 1, 3, "1:3: unexpected character `=`; expected a binary operator or end of input",
       "  ^"},
      {"a \u2603 b", 1, 3,
       "1:3: unexpected character `\u2603`; expected a binary operator or end of input", "  ^"},
  };
  for (const Golden& g : goldens) {
    INFO("input: " << g.text);
    const ParseError e = error_of(g.text);
    CHECK(e.line() == g.line);
    CHECK(e.column() == g.column);
    CHECK(std::string(e.what()) == g.what);
    CHECK(e.caret_line() == g.caret);
    CHECK(e.pretty() == std::string(g.what) + "\n" + e.source_line() + "\n" + g.caret);
    CHECK_THROWS_AS(parse(g.text), ParseError);
  }
  const ParseError e = error_of("F(a & b");
  CHECK(e.expected() == "')'");
  CHECK(e.source_line() == "F(a & b");
  CHECK(e.message() == "unexpected end of input; expected ')' to close the '(' at 1:2");
  CHECK(error_of("a b").expected() == "a binary operator or end of input");
  CHECK(error_of("a U U").expected() == "a formula");
  CHECK(error_of("(a U\r\n  b").source_line() == "  b");
  // A ParseError is a tandem::Error.
  CHECK_THROWS_AS(parse("a &"), tandem::Error);
}

TEST_CASE("Parse: a vocabulary refuses unknown propositions at their column", "[ltl][parse]") {
  ParseOptions options;
  options.vocabulary = std::vector<std::string>{"kitchen", "desk_a", "door"};
  CHECK(parse("F kitchen & G !door", options) ==
        (tandem::ltl::finally(ap("kitchen")) & tandem::ltl::globally(!ap("door"))));
  const ParseError e = error_of("F kitchen & G !dor", options);
  CHECK(e.column() == 16);
  CHECK(e.expected() == "a proposition of the vocabulary");
  CHECK(std::string(e.what()) ==
        "1:16: unknown proposition `dor`; did you mean `door`? Known propositions: kitchen, "
        "desk_a, door");
  // No suggestion when nothing is near; quoted names are checked too.
  const ParseError q = error_of("kitchen U \"living room\"", options);
  CHECK(q.column() == 11);
  CHECK(q.message().find("did you mean") == std::string::npos);
  // Constants need no vocabulary.
  CHECK(parse("true & kitchen", options) == ap("kitchen"));
  options.vocabulary = std::vector<std::string>{};
  CHECK(error_of("a", options).message() == "unknown proposition `a` (the vocabulary is empty)");
  // The prefix parser applies the same check.
  options.vocabulary = std::vector<std::string>{"a", "b"};
  CHECK(parse_prefix("U a b", options) == tandem::ltl::until(a, b));
  CHECK(prefix_error_of("U a c", options).column() == 5);
}

TEST_CASE("Parse: deep nesting gives an error or a result, never a stack overflow",
          "[ltl][parse]") {
  const std::size_t n = 100000;
  {
    const ParseError e = error_of(std::string(n, '('));
    CHECK(e.column() == 1001);  // the 1001st '(' is one level too many
    CHECK(e.message().find("nested too deeply") != std::string::npos);
  }
  {
    std::string s(n, '(');
    s += "a";
    s.append(n, ')');
    CHECK(error_of(s).column() == 1001);
  }
  {
    std::string s(999, '(');
    s += "a";
    s.append(999, ')');
    CHECK(parse(s) == a);  // within the limit
  }
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  {
    // Whatever max_depth says, parentheses stop at max_paren_nesting (an optimised build
    // needs about 1 KB of stack per level; -O0 and ASan builds need more, so this runs only
    // in optimised builds).
    ParseOptions deep;
    deep.max_depth = 10 * n;
    const std::size_t cap = tandem::ltl::detail::grammar::max_paren_nesting;
    std::string s(n, '(');
    CHECK(error_of(s, deep).column() == cap + 1);
    std::string t(cap, '(');
    t += "a";
    t.append(cap, ')');
    CHECK(parse(t, deep) == a);
  }
#endif
  {
    std::string s(n, '!');
    CHECK(parse(s + "a") == a);  // an even number of negations cancels
    CHECK(parse("!" + s + "a") == !a);
  }
  {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += "X ";
    const ParseError e = error_of(s + "a");
    CHECK(e.message().find("nested too deeply") != std::string::npos);
    ParseOptions deep;
    deep.max_depth = n + 1;
    const Formula f = parse(s + "a", deep);  // the prefix chain is a loop: no recursion
    CHECK(f.depth() == n + 1);
  }
  {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s.append("p").append(std::to_string(i % 7)).append(" U ");
    CHECK(error_of(s + "q").message().find("nested too deeply") != std::string::npos);
  }
  {
    ParseOptions shallow;
    shallow.max_depth = 4;
    CHECK(parse("F G !a", shallow) == tandem::ltl::finally(tandem::ltl::globally(!a)));
    CHECK(error_of("X F G !a", shallow).column() == 1);
    CHECK(parse("((((a))))", shallow) == a);
    CHECK(error_of("(((((a)))))", shallow).column() == 5);
    // n-ary folds count too: & and | alternating through three parentheses build depth 5
    // (the depth check once looked at the moved-from result and let this through).
    CHECK(parse("a & (b | (c & d))", shallow).depth() == 4);
    CHECK(error_of("a & (b | (c & (d | e)))", shallow).message().find("nested too deeply") !=
          std::string::npos);
  }
  {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += "! ";
    CHECK(parse_prefix(s + "a") == a);
    std::string t;
    for (std::size_t i = 0; i < n; ++i) t += "X ";
    CHECK(prefix_error_of(t + "a").message().find("nested too deeply") != std::string::npos);
    std::string u;
    for (std::size_t i = 0; i < n; ++i) u.append("& a").append(std::to_string(i)).append(" ");
    CHECK(parse_prefix(u + "b").arity() == n + 1);  // flattened: depth 2
  }
}

TEST_CASE("Parse: LBT prefix notation", "[ltl][parse][prefix]") {
  using namespace tandem::ltl;
  CHECK(parse_prefix("& F a F b") == (finally(a) & finally(b)));
  CHECK(parse_prefix("F & a F b") == finally(a & finally(b)));
  CHECK(parse_prefix("i a b") == implies(a, b));
  CHECK(parse_prefix("e a b") == equiv(a, b));
  CHECK(parse_prefix("^ a b") == exclusive_or(a, b));
  CHECK(parse_prefix("| ! a X b") == (!a | next(b)));
  CHECK(parse_prefix("U a M b c") == until(a, strong_release(b, c)));
  CHECK(parse_prefix("R a b") == release(a, b));
  CHECK(parse_prefix("V a b") == release(a, b));
  CHECK(parse_prefix("W a G b") == weak_until(a, globally(b)));
  CHECK(parse_prefix("& t f") == Formula::ff());
  CHECK(parse_prefix("| true a") == Formula::tt());
  CHECK(parse_prefix("& \"desk a\" \"i\"") == (ap("desk a") & ap("i")));
  CHECK(parse_prefix("  &\n a\tb  ") == (a & b));

  ParseError e = prefix_error_of("& F a");
  CHECK(std::string(e.what()) ==
        "1:6: unexpected end of input; expected 1 more operand of `&` at 1:1");
  e = prefix_error_of("& a b c");
  CHECK(e.column() == 7);
  CHECK(e.message() == "unexpected token `c` after a complete formula; expected end of input");
  e = prefix_error_of("");
  CHECK(std::string(e.what()) == "1:1: empty input");
  e = prefix_error_of("& a #b");
  CHECK(e.column() == 5);
  CHECK(e.expected() == "an LBT operator or a proposition");
  e = prefix_error_of("& a \"b");
  CHECK(e.column() == 5);
  CHECK(e.message().find("unclosed string") == 0);
  e = prefix_error_of("U U");
  CHECK(e.message() == "unexpected end of input; expected 2 more operands of `U` at 1:3");
  CHECK(prefix_error_of("\u00ac a").column() == 1);
}

namespace {

/// The fields of one CSV line (RFC 4180 quoting).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back().push_back('"');
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        out.back().push_back(ch);
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      out.emplace_back();
    } else if (ch != '\r') {
      out.back().push_back(ch);
    }
  }
  return out;
}

/// An independent oracle: LBT prefix rewritten to fully parenthesised infix text.
std::string prefix_to_infix(const std::string& prefix) {
  std::vector<std::string> tokens;
  std::string t;
  for (char ch : prefix + " ") {
    if (ch == ' ') {
      if (!t.empty()) tokens.push_back(t);
      t.clear();
    } else {
      t.push_back(ch);
    }
  }
  std::size_t i = 0;
  std::function<std::string()> rec = [&]() -> std::string {
    const std::string tok = tokens.at(i++);
    if (tok == "!" || tok == "X" || tok == "F" || tok == "G") return tok + "(" + rec() + ")";
    const std::string infix = tok == "&"                                             ? "&"
                              : tok == "|"                                           ? "|"
                              : tok == "i"                                           ? "->"
                              : tok == "e"                                           ? "<->"
                              : tok == "U" || tok == "M" || tok == "R" || tok == "W" ? tok
                                                                                     : "";
    if (infix.empty()) return tok;
    std::string l = rec();
    std::string r = rec();
    return "(" + l + ") " + infix + " (" + r + ")";
  };
  std::string out = rec();
  REQUIRE(i == tokens.size());
  return out;
}

}  // namespace

TEST_CASE("Parse: every ltl_prefix of the Lang2LTL dataset parses", "[ltl][parse][prefix]") {
  const std::string path = std::string(TANDEM_SHARED_DATA) + "/lang2ltl/lang2ltl_lifted.csv";
  std::ifstream in(path);
  if (!in) TANDEM_SKIP(path + " is absent");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_fields(line);
  std::size_t column = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "ltl_prefix") column = i;
  }
  REQUIRE(column < header.size());
  std::size_t rows = 0;
  std::size_t failures = 0;
  ParseOptions vocabulary;
  vocabulary.vocabulary = std::vector<std::string>{"a", "b", "c", "d", "h"};
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = csv_fields(line);
    REQUIRE(column < fields.size());
    const std::string& prefix = fields[column];
    ++rows;
    auto r = try_parse_prefix(prefix, vocabulary);
    if (!r) {
      ++failures;
      UNSCOPED_INFO("row " << rows << ": " << prefix << ": " << r.error->what());
      continue;
    }
    // Cross-check against the infix parser on an independent rewriting.
    if (rows % 50 == 0) {
      INFO("row " << rows << ": " << prefix);
      CHECK(parse(prefix_to_infix(prefix)) == *r.formula);
    }
  }
  CHECK(rows == 49655);
  CHECK(failures == 0);
}

TEST_CASE("Parse: seeded random formulas print and parse back to the same node",
          "[ltl][parse][property]") {
  tandem::testing::RandomFormulas gen(
      20261213, std::vector<std::string>{"p0", "desk_a", "Fridge", "x y", "N", "q\"1", "U", "true_",
                                         "X2", "back\\slash"});
  tandem::testing::SpotPrinter plain;
  tandem::testing::SpotPrinter noisy(7);
  for (int i = 0; i < 3000; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 30));
    const std::string p = plain(f);
    INFO("plain: " << p);
    REQUIRE(parse(p) == f);
    const std::string n = noisy(f);
    INFO("noisy: " << n);
    REQUIRE(parse(n) == f);
    const std::string s = tandem::ltl::to_string(f);
    INFO("to_string: " << s);
    REQUIRE(parse(s) == f);
  }
}

TEST_CASE("Parse: concurrent parses agree", "[ltl][parse]") {
  std::vector<std::string> texts;
  tandem::testing::RandomFormulas gen(99, std::vector<std::string>{"p0", "p1", "p2", "p3"});
  tandem::testing::SpotPrinter print;
  std::vector<Formula> expected;
  for (int i = 0; i < 400; ++i) {
    expected.push_back(gen(12));
    texts.push_back(print(expected.back()));
  }
  std::atomic<int> mismatches{0};
  auto work = [&]() {
    for (std::size_t i = 0; i < texts.size(); ++i) {
      if (parse(texts[i]) != expected[i]) ++mismatches;
      if (try_parse(texts[i] + " &")) ++mismatches;
    }
  };
  std::thread t1(work);
  std::thread t2(work);
  t1.join();
  t2.join();
  CHECK(mismatches == 0);
}

TEST_CASE("Parse: concurrent parses build, share and free the same nodes", "[ltl][parse]") {
  // Nobody holds these formulas: threads parsing the same texts find, free and rebuild the
  // same nodes at once (each thread with its own cache of propositions). Each result must
  // have the structural hash and size of a single-threaded parse.
  std::vector<std::string> texts;
  std::vector<std::uint64_t> hashes;
  std::vector<std::uint32_t> sizes;
  {
    tandem::testing::RandomFormulas gen(7, std::vector<std::string>{"q0", "q1", "q2", "q3", "q4"});
    tandem::testing::SpotPrinter print;
    for (int i = 0; i < 300; ++i) {
      const Formula f = gen(15);
      texts.push_back(print(f));
      hashes.push_back(f.structural_hash());
      sizes.push_back(f.tree_size());
    }
  }
  const std::size_t before = tandem::ltl::interned_node_count();
  std::atomic<int> mismatches{0};
  auto work = [&](std::size_t shift) {
    for (std::size_t k = 0; k < 3 * texts.size(); ++k) {
      const std::size_t i = (k * 7 + shift) % texts.size();
      const Formula f = parse(texts[i]);
      if (f.structural_hash() != hashes[i] || f.tree_size() != sizes[i]) ++mismatches;
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t) threads.emplace_back(work, t * 31);
  for (std::thread& t : threads) t.join();
  CHECK(mismatches == 0);
  // Nothing is left: the threads' caches of propositions went with the threads.
  CHECK(tandem::ltl::interned_node_count() == before);
}

TEST_CASE("Parse: a byte-order mark at the start is skipped, elsewhere it is an error",
          "[ltl][parse]") {
  const std::string bom = "\xEF\xBB\xBF";
  CHECK(parse(bom + "F a & b") == parse("F a & b"));
  CHECK(parse(bom + "  /* c */ a") == a);
  CHECK(parse_prefix(bom + "& F a b") == parse("F a & b"));
  // Columns and the source line are those of the text without it.
  const ParseError e = error_of(bom + "a &");
  CHECK(std::string(e.what()) == "1:4: unexpected end of input; expected a formula");
  CHECK(e.source_line() == "a &");
  CHECK(e.caret_line() == "   ^");
  CHECK(std::string(error_of(bom).what()) == "1:1: empty input");
  CHECK(std::string(error_of(bom + "\n(a").what()) ==
        "2:3: unexpected end of input; expected ')' to close the '(' at 2:1");
  CHECK(std::string(prefix_error_of(bom + "& a").what()) ==
        "1:4: unexpected end of input; expected 1 more operand of `&` at 1:1");
  // Anywhere else, it is named (it is invisible on a terminal).
  const ParseError mid = error_of("a & " + bom + "b");
  CHECK(mid.column() == 5);
  CHECK(mid.message() ==
        "unexpected byte-order mark U+FEFF (only the start of the input may have one); "
        "expected a formula");
  CHECK_FALSE(try_parse(bom + bom + "a"));
}

}  // namespace parse_test
