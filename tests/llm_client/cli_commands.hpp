// SPDX-License-Identifier: MIT
#pragma once
/// \file The tool's `translate` and `explain` commands, for the tests that run them in-process.
/// They are compiled once, in cli_commands.cpp: translate_command.hpp brings the HTTP client,
/// the offline translator and the LLM translator with it, too much to compile again in every
/// test file that runs a command.

#include <iosfwd>
#include <string>
#include <vector>

#include "cli/args.hpp"  // UsageError: what the commands throw on bad arguments

namespace tandem::testing {

/// `tandem translate ARGS...` (tandem::cli::run_translate_command).
int translate_command(const std::vector<std::string>& argv, std::istream& in, std::ostream& out,
                      std::ostream& err);

/// `tandem explain ARGS...` (tandem::cli::run_explain_command).
int explain_command(const std::vector<std::string>& argv, std::istream& in, std::ostream& out,
                    std::ostream& err);

/// What a command returned and printed.
struct CommandRun {
  int status;
  std::string out;
  std::string err;
};

/// `tandem translate ARGS...` with `input` as its standard input.
CommandRun run_translate(const std::vector<std::string>& argv, const std::string& input = "");
/// `tandem explain ARGS...` with `input` as its standard input.
CommandRun run_explain(const std::vector<std::string>& argv, const std::string& input = "");

}  // namespace tandem::testing
