// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem parse`: read formulas and print them in the chosen syntax (CLI.md).

#include <algorithm>
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/safe_text.hpp>

#include "args.hpp"

namespace tandem::cli {

inline constexpr std::string_view parse_help =
    R"(usage: tandem parse [--to spot|unicode|latex|prefix] [--from infix|prefix] [FORMULA ...]

Reads formulas from the arguments, or one per line from standard input (blank lines
are skipped), and prints each in the chosen syntax, one per line.

  --to spot      Spot's syntax (default): parses back to the same formula
       unicode   ¬ ∧ ∨ → ↔ ○ ◇ □ (also parses back)
       latex     for math mode: \mathbf{F} (\mathit{a} \land ...)
       prefix    LBT prefix notation, as in the Lang2LTL data: & F a F b
  --from infix   Spot's infix syntax, Unicode operators too (default)
         prefix  LBT prefix notation (! & | i e ^ X F G U R W M, t f)

A formula that does not parse prints to standard error
  error: LINE:COLUMN: MESSAGE
then the input line and a caret under the column (LINE and COLUMN counted from 1; LINE
is the line of standard input, or the argument number: arguments count as the lines
of one input, so an argument that spans lines counts each of them). The other inputs
are still read, and the exit status is then 1. Exit status 2: a usage error. A UTF-8
byte-order mark at the start of the input is skipped.

X is weak next and X[!] strong next (LTLf, as Spot reads it). Names starting with
F, G or X glue as in Spot (Fbook = F(book)): quote them, "Fridge".
)";

/// `e.caret_line()` for the source line as `nl::printable(line, Newlines::keep)` shows it:
/// the caret stays under the offending character when characters before it are escaped
/// (an ESC is shown as the four characters `\x1b`).
inline std::string printable_caret_line(const ltl::ParseError& e) {
  const std::string& src = e.source_line();
  std::size_t end = 0;  // the bytes of the columns before the caret, as caret_line counts them
  std::size_t col = 1;
  while (end < src.size() && col < e.column()) {
    ++end;
    while (end < src.size() && (static_cast<unsigned char>(src[end]) & 0xC0U) == 0x80U) ++end;
    ++col;
  }
  const std::string shown = nl::printable(std::string_view(src).substr(0, end), nl::Newlines::keep);
  std::string caret;
  for (const char c : shown)
    if ((static_cast<unsigned char>(c) & 0xC0U) != 0x80U) caret.push_back(c == '\t' ? '\t' : ' ');
  caret.append(e.column() - col, ' ');  // past the end of the line
  caret.push_back('^');
  return caret;
}

inline int run_parse_command(const std::vector<std::string>& args, std::istream& in,
                             std::ostream& out, std::ostream& err) {
  // Short options, before `--`: `-h` is help; no formula starts with `-` and a letter, so
  // such a word is an option this command does not have (not a formula to report).
  for (const std::string& arg : args) {
    if (arg == "--") break;
    if (arg == "-h") {
      out << parse_help;
      return 0;
    }
    if (arg.size() >= 2 && arg[0] == '-' && ltl::detail::is_ident_start(arg[1]))
      throw UsageError("unknown option " + arg + " (a formula that starts with '-' goes after --)");
  }
  const Args a(args, {"to", "from"});
  if (a.flag("help")) {
    out << parse_help;
    return 0;
  }
  const std::string to = a.choice("to", {"spot", "unicode", "latex", "prefix"}, "spot");
  const bool from_prefix = a.choice("from", {"infix", "prefix"}, "infix") == "prefix";
  const ltl::Syntax syntax = to == "unicode"  ? ltl::Syntax::unicode
                             : to == "latex"  ? ltl::Syntax::latex
                             : to == "prefix" ? ltl::Syntax::prefix
                                              : ltl::Syntax::spot;
  bool failed = false;
  // `first_line` is the input line (or argument) where `text` starts, for the error's LINE.
  auto handle = [&](std::string_view text, std::size_t first_line) {
    const ltl::ParseResult r = from_prefix ? ltl::try_parse_prefix(text) : ltl::try_parse(text);
    if (r) {
      out << ltl::to_string(*r.formula, syntax) << '\n';
      return;
    }
    failed = true;
    const ltl::ParseError& e = *r.error;
    out.flush();  // keep the outputs in input order when both go to one terminal
    // The input is echoed escaped (a formula holding ESC [ 2 J must not clear the screen),
    // with the caret moved to stay under the escaped column.
    err << "error: " << first_line + e.line() - 1 << ':' << e.column() << ": "
        << nl::printable(e.message()) << '\n'
        << nl::printable(e.source_line(), nl::Newlines::keep) << '\n'
        << printable_caret_line(e) << '\n';
  };
  const std::vector<std::string>& formulas = a.positional();
  if (!formulas.empty()) {
    std::size_t first_line = 1;
    for (const std::string& f : formulas) {
      handle(f, first_line);
      first_line += 1 + static_cast<std::size_t>(std::count(f.begin(), f.end(), '\n'));
    }
    return failed ? 1 : 0;
  }
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (number == 1 && ltl::detail::bom_length(line) != 0)
      line.erase(0, ltl::detail::utf8_bom.size());
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t\f\v") == std::string::npos) continue;
    handle(line, number);
    out.flush();
  }
  return failed ? 1 : 0;
}

}  // namespace tandem::cli
