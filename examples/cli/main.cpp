// SPDX-License-Identifier: MIT
/// \file The `tandem` command-line tool: formulas, automata, language, plans and the demo.
///
/// Exit status: 0 on success, 1 when the answer is "no" or an input was bad, 2 on a usage
/// error (see shared CLI contract in the README).

#include <algorithm>
#include <cstddef>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <tandem/nl/safe_text.hpp>
#include <tandem/version.hpp>

#include "args.hpp"
#include "commands.hpp"

namespace {

void print_usage(std::ostream& out) {
  out << "usage: tandem <command> [options] [arguments]\n\ncommands:\n";
  std::size_t width = 0;
  for (const auto& c : tandem::cli::commands()) width = std::max(width, std::string(c.name).size());
  for (const auto& c : tandem::cli::commands())
    out << "  " << c.name << std::string(width + 2 - std::string(c.name).size(), ' ') << c.summary
        << "\n";
  out << "\n'tandem <command> --help' tells more. tandem " TANDEM_VERSION "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "tandem " TANDEM_VERSION "\n";
    return 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& c : tandem::cli::commands()) {
    if (c.name != name) continue;
    try {
      return c.run(args, std::cin, std::cout, std::cerr);
    } catch (const tandem::cli::UsageError& e) {
      // An error's text may quote its input (a file name, a field, a formula): escaped.
      std::cerr << "tandem " << name << ": "
                << tandem::nl::printable(e.what(), tandem::nl::Newlines::keep) << "\n(try 'tandem "
                << name << " --help')\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "error: " << tandem::nl::printable(e.what(), tandem::nl::Newlines::keep) << "\n";
      return 1;
    }
  }
  std::cerr << "tandem: unknown command '" << name << "'\n";
  print_usage(std::cerr);
  return 2;
}
