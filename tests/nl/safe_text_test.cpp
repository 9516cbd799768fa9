// SPDX-License-Identifier: MIT
/// \file Text from outside made safe to print: control characters escaped, keys masked.

#include <string>

#include <catch2/catch.hpp>

#include <tandem/nl/safe_text.hpp>

namespace safe_text_test {

using tandem::nl::masked;
using tandem::nl::Newlines;
using tandem::nl::printable;

TEST_CASE("printable: terminal escape sequences are written out, not sent", "[nl][safe_text]") {
  // The reply: retitle the window (OSC ... BEL), then clear the screen (CSI 2J).
  const std::string reply = "\x1b]0;pwned\x07\x1b[2JF a";
  CHECK(printable(reply) == "\\x1b]0;pwned\\x07\\x1b[2JF a");
  CHECK(printable("a\rb") == "a\\rb");  // a carriage return would overwrite the line
  CHECK(printable(std::string("nul\0byte", 8)) == "nul\\x00byte");
  CHECK(printable("del\x7f") == "del\\x7f");
  CHECK(printable("two\nlines\tand a tab") == "two\\nlines\\tand a tab");
  CHECK(printable("two\nlines\tand a tab", Newlines::keep) == "two\nlines\tand a tab");
  CHECK(printable("a\rb", Newlines::keep) == "a\\rb");
}

TEST_CASE("printable: C1 and bidirectional controls, and bytes that are not UTF-8",
          "[nl][safe_text]") {
  CHECK(printable("\xC2\x9B"
                  "2J") == "\\u009b2J");  // U+009B, the one-character CSI
  CHECK(printable("abc\xE2\x80\xAE"
                  "fed") == "abc\\u202efed");  // RIGHT-TO-LEFT OVERRIDE
  CHECK(printable("\xE2\x81\xA6x\xE2\x81\xA9") == "\\u2066x\\u2069");
  CHECK(printable("line\xE2\x80\xA8sep") == "line\\u2028sep");
  CHECK(printable("caf\xE9") == "caf\\xe9");              // Latin-1
  CHECK(printable("\xC0\xAF") == "\\xc0\\xaf");           // an overlong '/'
  CHECK(printable("\xED\xA0\x80") == "\\xed\\xa0\\x80");  // a surrogate
  CHECK(printable("\xE2\x88") == "\\xe2\\x88");           // cut short
}

TEST_CASE("printable: ordinary text of any script passes, and escaping is idempotent",
          "[nl][safe_text]") {
  const std::string plain =
      "G(a -> F b) \xC2\xAC\xE2\x88\xA7\xE2\x97\x87 caf\xC3\xA9 \xF0\x9F\xA4\x96";
  CHECK(printable(plain) == plain);
  CHECK(printable("") == "");
  for (const std::string& s : {std::string("\x1b[31mred\x1b[0m"), std::string("x\xC2\x85y\xff"),
                               std::string("back\\slash \\x1b stays")}) {
    const std::string once = printable(s);
    CHECK(printable(once) == once);
    for (char c : once) CHECK((static_cast<unsigned char>(c) >= 0x20 && c != 0x7f));
  }
}

TEST_CASE("masked: every occurrence of the key, and only a real key", "[nl][safe_text]") {
  CHECK(masked("Incorrect API key provided: sk-abc123. Key sk-abc123 is revoked", "sk-abc123") ==
        "Incorrect API key provided: [API key]. Key [API key] is revoked");
  CHECK(masked("no key here", "sk-abc123") == "no key here");
  CHECK(masked("a short one: abc", "abc") == "a short one: abc");  // too short to look for
  CHECK(masked("anything", "") == "anything");
  CHECK(masked("sk-abc123sk-abc123", "sk-abc123") == "[API key][API key]");
}

}  // namespace safe_text_test
