// SPDX-License-Identifier: MIT
// libFuzzer target for the infix and prefix LTL parsers. Beyond "no crash", it checks
// invariants: a parse is deterministic (the same text gives the same node), the formula
// tree is consistent (arities, flattened and sorted n-ary operators, depth within the
// limit, names non-empty), it prints and parses back to the same node, a vocabulary is
// respected, and every error has a sane position and caret.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/parse.hpp>

#include "fuzz/spot_printer.hpp"

namespace {

using tandem::ltl::Formula;
using tandem::ltl::Op;

[[noreturn]] void fail(const char* what, std::string_view input) {
  std::fprintf(stderr, "invariant violated: %s\ninput: %.*s\n", what,
               static_cast<int>(input.size()), input.data());
  std::abort();
}

void check(bool ok, const char* what, std::string_view input) {
  if (!ok) fail(what, input);
}

void check_tree(Formula f, std::size_t max_depth, std::string_view input) {
  check(f.depth() <= max_depth, "depth within max_depth", input);
  f.traverse([&](Formula g) {
    const Op op = g.op();
    if (op == Op::ap) check(!g.ap_name().empty(), "proposition names are non-empty", input);
    if (op == Op::tt || op == Op::ff || op == Op::ap) check(g.arity() == 0, "leaf arity", input);
    if (tandem::ltl::is_unary(op)) check(g.arity() == 1, "unary arity", input);
    if (tandem::ltl::is_binary(op)) check(g.arity() == 2, "binary arity", input);
    if (tandem::ltl::is_nary(op)) {
      check(g.arity() >= 2, "n-ary arity", input);
      for (std::size_t i = 0; i < g.arity(); ++i) {
        check(g[i].op() != op, "n-ary operands are flattened", input);
        check(!g[i].is_constant(), "n-ary operands are not constants", input);
        if (i > 0) check(tandem::ltl::structural_less(g[i - 1], g[i]), "sorted, unique", input);
      }
    }
    std::size_t depth = 0;
    for (Formula k : g.children()) depth = std::max<std::size_t>(depth, k.depth());
    check(g.depth() == depth + 1, "cached depth", input);
    return false;
  });
}

void check_error(const tandem::ltl::ParseError& e, std::string_view input) {
  check(e.line() >= 1 && e.column() >= 1, "1-based position", input);
  std::size_t points = 0;
  for (char c : e.source_line()) points += (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
  check(e.column() <= points + 1, "column within the line (or one past it)", input);
  const std::string prefix = std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": ";
  check(std::string_view(e.what()).substr(0, prefix.size()) == prefix, "what() prefix", input);
  check(!e.message().empty() && !e.expected().empty(), "message and expected", input);
  const std::string caret = e.caret_line();
  check(!caret.empty() && caret.back() == '^', "caret line ends in ^", input);
  check(e.pretty() == std::string(e.what()) + "\n" + e.source_line() + "\n" + caret, "pretty",
        input);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  tandem::ltl::ParseOptions options;
  options.max_depth = 200;  // keeps the printer's recursion and memory small

  auto r = tandem::ltl::try_parse(text, options);
  if (r) {
    const Formula f = *r.formula;
    check_tree(f, options.max_depth, text);
    auto again = tandem::ltl::try_parse(text, options);
    check(again && *again.formula == f, "re-parse gives the identical node", text);
    const std::string printed = tandem::testing::SpotPrinter()(f);
    tandem::ltl::ParseOptions loose;
    loose.max_depth = 10 * options.max_depth;
    auto back = tandem::ltl::try_parse(printed, loose);
    check(back && *back.formula == f, "print and parse back gives the same node", text);
    // A vocabulary of the formula's own propositions gives the same formula, or refuses a
    // proposition that the factories simplified away (`T R 1` is `1`), and nothing else.
    std::vector<std::string> names;
    f.traverse([&](Formula g) {
      if (g.is_ap()) names.emplace_back(g.ap_name());
      return false;
    });
    tandem::ltl::ParseOptions with_vocabulary = options;
    with_vocabulary.vocabulary = names;
    auto v = tandem::ltl::try_parse(text, with_vocabulary);
    if (v) {
      check(*v.formula == f, "own vocabulary gives the same formula", text);
    } else {
      check_error(*v.error, text);
      check(v.error->expected() == "a proposition of the vocabulary",
            "own vocabulary refuses only a proposition", text);
    }
    if (!names.empty()) {
      with_vocabulary.vocabulary = std::vector<std::string>{};
      auto w = tandem::ltl::try_parse(text, with_vocabulary);
      check(!w, "empty vocabulary refuses a proposition", text);
      check_error(*w.error, text);
    }
  } else {
    check(r.error.has_value(), "a failed parse has an error", text);
    check_error(*r.error, text);
    auto again = tandem::ltl::try_parse(text, options);
    check(!again && std::string(again.error->what()) == r.error->what(), "the same error again",
          text);
  }

  auto p = tandem::ltl::try_parse_prefix(text, options);
  if (p) {
    check_tree(*p.formula, options.max_depth, text);
    const std::string printed = tandem::testing::SpotPrinter()(*p.formula);
    tandem::ltl::ParseOptions loose;
    loose.max_depth = 10 * options.max_depth;
    auto back = tandem::ltl::try_parse(printed, loose);
    check(back && *back.formula == *p.formula, "prefix: print and parse back", text);
  } else {
    check_error(*p.error, text);
  }
  return 0;
}
