// SPDX-License-Identifier: MIT
/// \file Runs every `$ build/bin/tandem ...` line of the README's plain code blocks and checks
/// that the tool prints exactly the lines shown under it (stdout and stderr together), so the
/// guide's transcripts cannot drift from the tool.
///
/// usage: readme_transcripts README.md TANDEM_PROGRAM WORKING_DIRECTORY
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Transcript {
  std::size_t line = 0;  ///< 1-based line of the `$` in the README
  std::string command;   ///< after `$ build/bin/tandem`
  std::string expected;  ///< the lines shown under it, each ended by '\n'
};

std::string trim_right(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

std::vector<Transcript> transcripts_of(std::istream& in) {
  const std::string prompt = "$ build/bin/tandem";
  std::vector<Transcript> found;
  std::string line;
  bool in_fence = false, plain = false, in_transcript = false;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.starts_with("```")) {
      // Only plain blocks (no language after the opening fence) hold transcripts.
      plain = !in_fence && line == "```";
      in_fence = !in_fence;
      in_transcript = false;
      continue;
    }
    if (!in_fence || !plain) continue;
    if (line.starts_with("$ ")) {
      in_transcript = line.starts_with(prompt);
      if (in_transcript) found.push_back({number, line.substr(prompt.size()), {}});
      continue;
    }
    if (in_transcript) found.back().expected += line + "\n";
  }
  return found;
}

std::string run(const std::string& shell_command, int& status) {
  std::string output;
  FILE* pipe = popen((shell_command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    status = -1;
    return output;
  }
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  status = pclose(pipe);
  return output;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: readme_transcripts README.md TANDEM_PROGRAM WORKING_DIRECTORY\n";
    return 2;
  }
  std::ifstream readme(argv[1]);
  if (!readme) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 2;
  }
  const auto transcripts = transcripts_of(readme);
  if (transcripts.empty()) {
    std::cerr << argv[1] << ": no `$ build/bin/tandem` transcript found\n";
    return 1;
  }
  int failures = 0;
  for (const auto& t : transcripts) {
    int status = 0;
    const std::string command =
        std::string("cd '") + argv[3] + "' && '" + argv[2] + "'" + t.command;
    const std::string got = run(command, status);
    if (trim_right(got) == trim_right(t.expected)) continue;
    ++failures;
    std::cerr << argv[1] << ":" << t.line << ": `tandem" << t.command << "` printed\n"
              << got << "-- but the README shows --\n"
              << t.expected << "--\n";
  }
  std::cout << transcripts.size() - static_cast<std::size_t>(failures) << " of "
            << transcripts.size() << " transcripts print what the README shows\n";
  return failures == 0 ? 0 : 1;
}
