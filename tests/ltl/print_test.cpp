// SPDX-License-Identifier: MIT
/// \file Printers: golden strings in every syntax, quoting, deep formulas, and round trips
/// through the parsers.

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>

#include "support/bounded_equivalence.hpp"
#include "support/random_formula.hpp"
#include "support/skip.hpp"

namespace print_test {

namespace {

using tandem::ltl::Formula;
using tandem::ltl::Syntax;
using tandem::ltl::to_string;
namespace L = tandem::ltl;
namespace T = tandem::testing;

Formula ap(const char* name) { return Formula::ap(name); }

}  // namespace

TEST_CASE("Print: Spot syntax of every operator", "[ltl][print]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  const Formula c = ap("c");
  CHECK(to_string(Formula::tt()) == "1");
  CHECK(to_string(Formula::ff()) == "0");
  CHECK(to_string(a) == "a");
  CHECK(to_string(!a) == "!a");
  CHECK(to_string(L::next(a)) == "X a");
  CHECK(to_string(L::strong_next(a)) == "X[!] a");
  CHECK(to_string(L::finally(a)) == "F a");
  CHECK(to_string(L::globally(!a)) == "G !a");
  CHECK(to_string(!L::finally(a)) == "!F a");
  CHECK(to_string(L::next(L::next(a))) == "X X a");
  CHECK(to_string(a & b) == "a & b");
  CHECK(to_string(b | a) == "a | b");
  CHECK(to_string(L::implies(a, b)) == "a -> b");
  CHECK(to_string(L::equiv(a, b)) == "a <-> b");
  CHECK(to_string(L::exclusive_or(a, b)) == "a xor b");
  CHECK(to_string(L::until(a, b)) == "a U b");
  CHECK(to_string(L::release(a, b)) == "a R b");
  CHECK(to_string(L::weak_until(a, b)) == "a W b");
  CHECK(to_string(L::strong_release(a, b)) == "a M b");
  CHECK(to_string(L::finally(a & L::finally(b))) == "F(a & F b)");
  CHECK(to_string(!(a & b)) == "!(a & b)");
  CHECK(to_string(L::strong_next(L::until(a, b))) == "X[!](a U b)");
  CHECK(to_string(a & b & c) == "a & b & c");
}

TEST_CASE("Print: parentheses follow Spot's precedence table", "[ltl][print]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  const Formula c = ap("c");
  // & binds tighter than |, U tighter than &, unary tighter than U.
  CHECK(to_string(c | (a & b)) == "c | a & b");
  CHECK(to_string((c | b) & a) == "a & (b | c)");
  CHECK(to_string(L::until(a, b) & c) == "c & (a U b)");
  CHECK(to_string(L::until(a & b, c)) == "(a & b) U c");
  CHECK(to_string(L::until(L::finally(a), b)) == "F a U b");
  CHECK(to_string(L::finally(L::until(a, b))) == "F(a U b)");
  CHECK(to_string(L::until(!a, b)) == "!a U b");
  // Right-associative levels: same-level operands are always parenthesised.
  CHECK(to_string(L::until(a, L::until(b, c))) == "a U (b U c)");
  CHECK(to_string(L::until(L::until(a, b), c)) == "(a U b) U c");
  CHECK(to_string(L::until(a, L::release(b, c))) == "a U (b R c)");
  CHECK(to_string(L::implies(a, L::implies(b, c))) == "a -> (b -> c)");
  CHECK(to_string(L::implies(L::implies(a, b), c)) == "(a -> b) -> c");
  CHECK(to_string(L::implies(a | b, c)) == "a | b -> c");
  CHECK(to_string(L::equiv(a, L::implies(b, c))) == "a <-> (b -> c)");
  // xor: below &, above |, left-associative.
  CHECK(to_string(L::exclusive_or(a & b, c)) == "c xor a & b");
  CHECK(to_string(L::exclusive_or(a | b, c)) == "c xor (a | b)");
  CHECK(to_string(c | L::exclusive_or(a, b)) == "c | a xor b");
  CHECK(to_string(c & L::exclusive_or(a, b)) == "c & (a xor b)");
  const Formula ab = L::exclusive_or(a, b);
  const Formula x3 = L::exclusive_or(ab, c);
  const std::string s3 = to_string(x3);
  CHECK((s3 == "c xor (a xor b)" || s3 == "(a xor b) xor c" || s3 == "a xor b xor c"));
  if (x3[0] == ab) CHECK(s3 == "a xor b xor c");
  if (x3[1] == ab) CHECK(s3 == "c xor (a xor b)");
}

TEST_CASE("Print: propositions that would not lex back are quoted", "[ltl][print]") {
  CHECK(L::needs_quotes("desk a"));
  CHECK(L::needs_quotes("Fridge"));   // Spot reads Fridge as F(ridge)
  CHECK(L::needs_quotes("GoTo"));     // G(oTo)
  CHECK(L::needs_quotes("Xdesk_a"));  // X(desk_a)
  CHECK(L::needs_quotes("F"));
  CHECK(L::needs_quotes("U"));
  CHECK(L::needs_quotes("M"));
  CHECK(L::needs_quotes("V"));
  CHECK(L::needs_quotes("N"));
  CHECK_FALSE(L::needs_quotes("North"));  // N is an operator only as a whole word
  CHECK(L::needs_quotes("true"));
  CHECK(L::needs_quotes("FALSE"));
  CHECK(L::needs_quotes("xor"));
  CHECK(L::needs_quotes("1a"));
  CHECK(L::needs_quotes("0"));
  CHECK(L::needs_quotes("a-b"));
  CHECK(L::needs_quotes("\xC3\xA9t\xC3\xA9"));
  CHECK_FALSE(L::needs_quotes("desk_a"));
  CHECK_FALSE(L::needs_quotes("room1"));
  CHECK_FALSE(L::needs_quotes("Ua"));
  CHECK_FALSE(L::needs_quotes("book"));
  CHECK_FALSE(L::needs_quotes("_x.y"));
  CHECK_FALSE(L::needs_quotes("u"));
  CHECK(to_string(L::finally(ap("Fridge"))) == "F \"Fridge\"");
  CHECK(to_string(ap("say \"hi\" \\o/")) == "\"say \\\"hi\\\" \\\\o/\"");
  CHECK(to_string(!ap("desk a")) == "!\"desk a\"");
  CHECK(to_string(ap("Fridge"), Syntax::unicode) == "\"Fridge\"");
}

TEST_CASE("Print: Unicode syntax", "[ltl][print]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  CHECK(to_string(L::finally(a & L::globally(!b)), Syntax::unicode) == "◇(a ∧ □¬b)");
  CHECK(to_string(L::implies(L::next(a), L::strong_next(b)), Syntax::unicode) == "○a → X[!] b");
  CHECK(to_string(L::equiv(a, b) | L::exclusive_or(a, b), Syntax::unicode) == "a ⊕ b ∨ (a ↔ b)");
  CHECK(to_string(L::until(a, b), Syntax::unicode) == "a U b");
  CHECK(to_string(Formula::tt(), Syntax::unicode) == "true");
  CHECK(to_string(Formula::ff(), Syntax::unicode) == "false");
}

TEST_CASE("Print: LaTeX syntax", "[ltl][print]") {
  const Formula a = ap("desk_a");
  const Formula b = ap("b");
  CHECK(to_string(L::finally(a & L::globally(!b)), Syntax::latex) ==
        "\\mathbf{F}(\\mathit{desk\\_a} \\land \\mathbf{G} \\lnot \\mathit{b})");
  CHECK(to_string(L::until(a, b) | L::strong_next(b), Syntax::latex) ==
        "\\mathbf{X}[!] \\mathit{b} \\lor (\\mathit{desk\\_a} \\mathbin{\\mathbf{U}} \\mathit{b})");
  CHECK(to_string(L::implies(Formula::tt(), b) | Formula::ff(), Syntax::latex) == "\\mathit{b}");
  CHECK(to_string(L::equiv(a, b), Syntax::latex) ==
        "\\mathit{b} \\leftrightarrow \\mathit{desk\\_a}");
  CHECK(to_string(ap("a b&c"), Syntax::latex) == "\\mathit{a\\ b\\&c}");
}

TEST_CASE("Print: prefix (LBT) syntax as in the Lang2LTL data", "[ltl][print]") {
  const Formula a = ap("a");
  const Formula b = ap("b");
  const Formula c = ap("c");
  CHECK(to_string(L::finally(a & L::finally(b)), Syntax::prefix) == "F & a F b");
  // Operands in their stored order, whatever it is.
  const Formula fafb = L::finally(a) & L::finally(b);
  CHECK(to_string(fafb, Syntax::prefix) == "& " + to_string(fafb[0]) + " " + to_string(fafb[1]));
  CHECK(to_string(a & b & c, Syntax::prefix) == "& a & b c");
  CHECK(to_string(L::implies(a, L::equiv(b, c)), Syntax::prefix) == "i a e b c");
  CHECK(to_string(L::until(!a, b), Syntax::prefix) == "U ! a b");
  CHECK(to_string(L::strong_release(a, b), Syntax::prefix) == "M a b");
  CHECK(to_string(L::exclusive_or(a, c), Syntax::prefix) == "^ a c");
  CHECK(to_string(L::next(a) & L::strong_next(b), Syntax::prefix) == "& X a N b");
  CHECK(to_string(L::strong_next(!a), Syntax::prefix) == "N ! a");
  CHECK(to_string(Formula::tt(), Syntax::prefix) == "t");
  CHECK(to_string(Formula::ff(), Syntax::prefix) == "f");
  CHECK(to_string(ap("t"), Syntax::prefix) == "\"t\"");
  CHECK(to_string(!ap("desk a"), Syntax::prefix) == "! \"desk a\"");
}

TEST_CASE("Print: stream output is Spot syntax", "[ltl][print]") {
  std::ostringstream os;
  os << L::finally(ap("a") & L::finally(ap("b")));
  CHECK(os.str() == "F(a & F b)");
}

TEST_CASE("Print: 100,000 nested operators print without recursion", "[ltl][print]") {
  constexpr int depth = 100000;
  Formula x = ap("a");
  Formula u = ap("a");
  for (int i = 0; i < depth; ++i) {
    x = L::next(x);
    u = L::until(ap("b"), u);
  }
  const std::string sx = to_string(x);
  CHECK(sx.size() == 2U * depth + 1U);
  CHECK(sx.substr(0, 4) == "X X ");
  const std::string su = to_string(u);
  // b U (b U (... a)): "b U (" per level, one ")" per level but the innermost.
  CHECK(su.size() == 6U * depth + 1U - 2U);
  CHECK(to_string(x, Syntax::prefix).size() == 2U * depth + 1U);
  CHECK(!to_string(u, Syntax::latex).empty());
}

// Round trips through the parser.

TEST_CASE("Print: Spot and Unicode output parse back to the same node (random formulas)",
          "[ltl][print][parse][property]") {
  // Names that need quotes, or look like keywords, or glue in Spot's lexer.
  T::RandomFormulas gen(4242, std::vector<std::string>{"p0",
                                                       "desk_a",
                                                       "Fridge",
                                                       "desk a",
                                                       "N",
                                                       "North",
                                                       "true",
                                                       "FALSE",
                                                       "X2",
                                                       "U",
                                                       "Uber",
                                                       "xor",
                                                       "a.b",
                                                       "_x",
                                                       "say \"hi\\\"",
                                                       "t",
                                                       "i",
                                                       "e",
                                                       "f",
                                                       "F",
                                                       "GoTo",
                                                       "V",
                                                       "\xC3\xA9t\xC3\xA9"});
  int checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 20));
    for (Syntax syntax : {Syntax::spot, Syntax::unicode}) {
      const std::string text = to_string(f, syntax);
      INFO(text);
      const L::ParseResult r = L::try_parse(text);
      if (!r) FAIL_CHECK(r.error->pretty());
      if (r) CHECK(*r.formula == f);
      ++checked;
    }
  }
  CHECK(checked == 6000);
}

TEST_CASE("Print: prefix output parses back with parse_prefix", "[ltl][print][parse][property]") {
  T::RandomFormulas gen(77, std::vector<std::string>{"p0", "p1", "p2", "t", "i", "desk a", "F"});
  T::RandomFormulas equivalent_gen(78, 3);
  T::TraceTable table(3, 4);
  for (int i = 0; i < 2000; ++i) {
    const Formula f = gen(1 + static_cast<unsigned>(i % 20));
    const std::string text = to_string(f, Syntax::prefix);
    INFO(text);
    const L::ParseResult r = L::try_parse_prefix(text);
    if (!r) FAIL_CHECK(r.error->pretty());
    if (r) CHECK(*r.formula == f);  // strong next prints as N, which parse_prefix reads
    const Formula g = equivalent_gen(1 + static_cast<unsigned>(i % 12));
    const std::string gtext = to_string(g, Syntax::prefix);
    INFO(gtext);
    const Formula back = L::parse_prefix(gtext);
    CHECK(T::show_trace(table.difference(g, back)) == "none");
    CHECK(back == g);
    table.clear();
  }
}

TEST_CASE("Print: golden texts parse back as the table says", "[ltl][print][parse]") {
  for (const char* text :
       {"c | a & b", "c & a U b", "F a U b", "!a U b", "a U (b U c)", "(a U b) U c",
        "a -> (b -> c)", "(a -> b) -> c", "c xor a & b", "c | a xor b", "a xor b xor c", "X[!] a",
        "X X[!] F G !a", "\"Fridge\" U \"desk a\"", "a M b W c R d", "1", "0", "◇(a ∧ □¬b)",
        "○a → X[!] b"}) {
    const Formula f = L::parse(text);
    INFO(text << "  ->  " << to_string(f));
    CHECK(L::parse(to_string(f)) == f);
    CHECK(L::parse(to_string(f, Syntax::unicode)) == f);
  }
  // The printed form is the canonical one: minimal parentheses, sorted operands.
  CHECK(to_string(L::parse("(a & b) | c")) == "c | a & b");
  CHECK(to_string(L::parse("(F a) U b")) == "F a U b");
  CHECK(to_string(L::parse("a U b U c")) == "a U (b U c)");
  CHECK(to_string(L::parse("G(a -> F b)")) == "G(a -> F b)");
  CHECK(to_string(L::parse("N a")) == "X[!] a");
  CHECK(to_string(L::parse("\"Fridge\"")) == "\"Fridge\"");
}

TEST_CASE("Print: 100,000 nested X print and parse back", "[ltl][print][parse]") {
  Formula f = ap("a");
  for (int i = 0; i < 100000; ++i) f = (i % 2 == 0) ? L::next(f) : L::strong_next(!f);
  L::ParseOptions options;
  options.max_depth = 300000;
  CHECK(L::parse(to_string(f), options) == f);
  CHECK(L::parse(to_string(f, Syntax::unicode), options) == f);
}

TEST_CASE("Print: the Lang2LTL formulas round-trip in every readable syntax",
          "[ltl][print][parse][data]") {
  const std::string path = std::string(TANDEM_SHARED_DATA) + "/lang2ltl/lang2ltl_lifted.csv";
  std::ifstream in(path);
  if (!in) TANDEM_SKIP(path + " is absent");
  std::string line;
  std::getline(in, line);  // header
  std::set<std::string> formulas;
  // The ltl_prefix column is the fourth from the end (the utterance may hold commas).
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t end = line.size();
    for (int k = 0; k < 4 && end != std::string::npos; ++k) {
      const std::size_t comma = line.rfind(',', end - 1);
      if (comma == std::string::npos) break;
      fields.push_back(line.substr(comma + 1, end - comma - 1));
      end = comma;
    }
    if (fields.size() == 4) formulas.insert(fields[3]);
  }
  REQUIRE(formulas.size() > 100);
  for (const std::string& text : formulas) {
    INFO(text);
    const Formula f = L::parse_prefix(text);
    CHECK(L::parse_prefix(to_string(f, Syntax::prefix)) == f);
    CHECK(L::parse(to_string(f)) == f);
    CHECK(L::parse(to_string(f, Syntax::unicode)) == f);
  }
}

}  // namespace print_test
