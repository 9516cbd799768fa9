// SPDX-License-Identifier: MIT
// A user's program: it only knows the installed (or vendored) headers and tandem::tandem.
#include <cstdio>

#include <tandem/tandem.hpp>

int main() {
  using namespace tandem::ltl;
  const Formula task = finally(Formula::ap("vacuum") & finally(Formula::ap("mop")));
  std::printf("consumer: task of %u nodes, co-safe: %s\n", task.tree_size(),
              task.is_syntactic_cosafe() ? "yes" : "no");
  return task.is_syntactic_cosafe() ? 0 : 1;
}
