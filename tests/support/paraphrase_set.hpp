// SPDX-License-Identifier: MIT
#pragma once
/// \file Reads the writers' paraphrase sets (tests/nl/data/paraphrases_*.tsv), for the test
/// suite and the translation benchmark.

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace tandem::testing {

/// One line of a set: pattern <TAB> sentence <TAB> expected formula (Spot syntax, LTLf).
struct Paraphrase {
  std::string pattern;
  std::string text;
  std::string formula;
};

/// The rows of the set at `path` (comment lines start with '#'); nullopt when it is absent.
inline std::optional<std::vector<Paraphrase>> read_paraphrase_set(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::vector<Paraphrase> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    Paraphrase p;
    std::getline(ss, p.pattern, '\t');
    std::getline(ss, p.text, '\t');
    std::getline(ss, p.formula, '\t');
    rows.push_back(std::move(p));
  }
  return rows;
}

}  // namespace tandem::testing
