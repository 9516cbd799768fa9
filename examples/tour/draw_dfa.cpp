// SPDX-License-Identifier: MIT
/// \file Parse a formula, build its minimal DFA and draw it:
///   draw_dfa 'F(book & F desk_a) & F(juice & F desk_a)' | dot -Tsvg > dfa.svg
#include <iostream>
#include <string>

#include <tandem/automata/dot.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>

int main(int argc, char** argv) {
  const std::string text = argc > 1 ? argv[1] : "F(book & F desk_a) & F(juice & F desk_a)";
  const tandem::ltl::ParseResult parsed = tandem::ltl::try_parse(text);
  if (!parsed) {
    std::cerr << "error: " << parsed.error->pretty() << "\n";
    return 1;
  }
  const tandem::automata::Dfa dfa = tandem::automata::to_dfa(*parsed.formula);
  std::cerr << "draw_dfa: " << dfa.num_states() << " states, " << dfa.num_edges() << " edges\n";
  tandem::automata::write_dot(std::cout, dfa, text);
  return 0;
}
