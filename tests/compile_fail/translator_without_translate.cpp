// SPDX-License-Identifier: MIT
// Must NOT compile: a Translator without translate(request).
#include <tandem/nl/translator.hpp>

struct NotATranslator {
  int answer() const { return 42; }
};

static_assert(tandem::nl::Translator<NotATranslator>,
              "tandem::nl::Translator: NotATranslator lacks translate(request)");

int main() { return 0; }
