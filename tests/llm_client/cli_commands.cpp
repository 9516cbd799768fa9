// SPDX-License-Identifier: MIT
#include "llm_client/cli_commands.hpp"

#include <sstream>

#include "cli/explain_command.hpp"
#include "cli/translate_command.hpp"

namespace tandem::testing {

int translate_command(const std::vector<std::string>& argv, std::istream& in, std::ostream& out,
                      std::ostream& err) {
  return cli::run_translate_command(argv, in, out, err);
}

int explain_command(const std::vector<std::string>& argv, std::istream& in, std::ostream& out,
                    std::ostream& err) {
  return cli::run_explain_command(argv, in, out, err);
}

namespace {
template <class Command>
CommandRun run_with_input(Command command, const std::vector<std::string>& argv,
                          const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  const int status = command(argv, in, out, err);
  return {status, out.str(), err.str()};
}
}  // namespace

CommandRun run_translate(const std::vector<std::string>& argv, const std::string& input) {
  return run_with_input(translate_command, argv, input);
}

CommandRun run_explain(const std::vector<std::string>& argv, const std::string& input) {
  return run_with_input(explain_command, argv, input);
}

}  // namespace tandem::testing
