// SPDX-License-Identifier: MIT
#include <cstdio>

#include <tandem/tandem.hpp>

tandem::ltl::Formula built_in_a();

int main() {
  using namespace tandem::ltl;
  const Formula here = finally(Formula::ap("book") & finally(Formula::ap("desk_a")));
  std::printf("one table: %s\n", here == built_in_a() ? "yes" : "no");
  return here == built_in_a() ? 0 : 1;
}
