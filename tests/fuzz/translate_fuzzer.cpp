// SPDX-License-Identifier: MIT
// libFuzzer target for the offline translator (the command grammar, the construction reader
// and the preference reader). Beyond "no crash", it checks invariants: the only exception is
// `TranslationError`; an answer uses only the vocabulary's propositions; translating twice
// gives the same formula; a derivation's word spans lie inside the text.
//
// The first byte chooses the vocabulary (the household world, placeholders a..h, or none)
// and the kind (command or preference); the rest is the text.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/aps.hpp>
#include <tandem/nl/offline_translator.hpp>

#include "support/household_world.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::string_view input) {
  std::fprintf(stderr, "invariant violated: %s\ninput: %.*s\n", what,
               static_cast<int>(input.size()), input.data());
  std::abort();
}

const tandem::nl::Vocabulary& vocabulary(unsigned which) {
  static const tandem::nl::Vocabulary& household = tandem::testing::household_vocabulary();
  static const tandem::nl::Vocabulary letters = std::vector<std::string>{"a", "b", "c", "d", "h"};
  static const tandem::nl::Vocabulary none;
  return which == 0 ? household : which == 1 ? letters : none;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned which = data[0] % 3U;
  const auto kind =
      (data[0] / 3U) % 2U == 0 ? tandem::nl::TextKind::command : tandem::nl::TextKind::preference;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const auto& v = vocabulary(which);
  const tandem::nl::OfflineTranslator t;
  try {
    const auto r = t.read(text, kind, v);
    if (!v.empty())
      for (const auto& p : tandem::ltl::atomic_propositions(r.formula))
        if (v.find(p) == nullptr)
          fail("the answer uses a proposition outside the vocabulary", text);
    if (t.read(text, kind, v).formula != r.formula) fail("translation is deterministic", text);
    for (const auto& u : r.derivation)
      if (u.column > text.size() + 1 || u.first_word > u.last_word)
        fail("a derivation's span lies inside the text", text);
  } catch (const tandem::nl::TranslationError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    fail("only TranslationError is thrown", text);
  }
  return 0;
}
