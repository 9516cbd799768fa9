// SPDX-License-Identifier: MIT
// `tandem parse` (examples/cli/parse_command.hpp) as the CLI contract says, called
// in-process: errors with the right line, help, a byte-order mark on standard input.

#include "cli/parse_command.hpp"

#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace parse_command_test {

namespace {

struct Run {
  int status = 0;
  std::string out, err;
};

Run parse_command(const std::vector<std::string>& args, const std::string& input = {}) {
  std::istringstream in(input);
  std::ostringstream out, err;
  Run r;
  r.status = tandem::cli::run_parse_command(args, in, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace

TEST_CASE("CLI parse: an argument of several lines reports the line of the error", "[ltl][cli]") {
  const Run r = parse_command({"F a &\n  & b"});
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK(r.err == "error: 2:3: unexpected operator `&`; expected a formula\n  & b\n  ^\n");
  // Arguments count as the lines of one input: a one-line argument is its number, and a
  // later argument is counted after the lines of those before it.
  const Run s = parse_command({"a", "(b\n|", "c )"});
  CHECK(s.status == 1);
  CHECK(s.out == "a\n");
  CHECK(s.err ==
        "error: 3:2: unexpected end of input; expected a formula\n|\n ^\n"
        "error: 4:3: unexpected ')'; expected a binary operator or end of input\nc )\n  ^\n");
}

TEST_CASE("CLI parse: -h is help, not a formula", "[ltl][cli]") {
  const Run h = parse_command({"-h"});
  CHECK(h.status == 0);
  CHECK(h.err.empty());
  CHECK(h.out.rfind("usage: tandem parse", 0) == 0);
  CHECK(parse_command({"--help"}).out == h.out);
  CHECK(parse_command({"a", "-h"}).out == h.out);
  // Another short option is a usage error (exit 2 from the tool), not a parse error.
  CHECK_THROWS_AS(parse_command({"-x"}), tandem::cli::UsageError);
  // After `--` everything is a formula.
  const Run f = parse_command({"--", "-h"});
  CHECK(f.status == 1);
  CHECK(f.err.rfind("error: 1:1: unexpected character `-`", 0) == 0);
}

TEST_CASE("CLI parse: a byte-order mark at the start of standard input is skipped", "[ltl][cli]") {
  const Run r = parse_command({},
                              "\xEF\xBB\xBF"
                              "F a\nG b\n");
  CHECK(r.status == 0);
  CHECK(r.out == "F a\nG b\n");
  CHECK(r.err.empty());
  // A first line that holds only the mark is blank.
  CHECK(parse_command({}, "\xEF\xBB\xBF\r\na U b\r\n").out == "a U b\n");
  // Its columns are those of the line without it.
  const Run e = parse_command({},
                              "\xEF\xBB\xBF"
                              "a &\n");
  CHECK(e.status == 1);
  CHECK(e.err == "error: 1:4: unexpected end of input; expected a formula\na &\n   ^\n");
  // An argument may start with one too.
  CHECK(parse_command({"\xEF\xBB\xBF"
                       "X[!] a"})
            .out == "X[!] a\n");
}

}  // namespace parse_command_test
