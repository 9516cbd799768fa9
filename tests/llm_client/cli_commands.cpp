// SPDX-License-Identifier: MIT
#include "llm_client/cli_commands.hpp"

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

}  // namespace tandem::testing
