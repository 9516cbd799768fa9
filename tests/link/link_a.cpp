// SPDX-License-Identifier: MIT
#include <tandem/tandem.hpp>

tandem::ltl::Formula built_in_a() {
  using namespace tandem::ltl;
  return finally(Formula::ap("book") & finally(Formula::ap("desk_a")));
}
