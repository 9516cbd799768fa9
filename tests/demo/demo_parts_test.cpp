// SPDX-License-Identifier: MIT
// The demo's report page is filled through escaped slots (examples/cli/html_template.hpp),
// and Graphviz is run without a shell (examples/cli/run_program.hpp).
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "cli/html_template.hpp"
#include "cli/run_program.hpp"

namespace demo_parts_test {

using tandem::cli::find_program;
using tandem::cli::HtmlTemplate;
using tandem::cli::run_program;

TEST_CASE("html template: text slots are escaped, markup slots are not") {
  const std::string page = HtmlTemplate("<p title=\"{{t}}\">{{t}}</p>{{{m}}}")
                               .text("t", "<script>alert(\"x\")</script> & co")
                               .markup("m", "<b>bold</b>")
                               .render();
  CHECK(page ==
        "<p title=\"&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; co\">"
        "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; co</p><b>bold</b>");
  // A single quote too, so that a text slot may stand in a single-quoted attribute.
  CHECK(HtmlTemplate("<a title='{{t}}'>").text("t", "it's").render() == "<a title='it&#39;s'>");
  // A value that looks like a slot is text, not a slot.
  CHECK(HtmlTemplate("{{a}}").text("a", "{{b}}").render() == "{{b}}");
}

TEST_CASE("html template: a slot without a value, a value without a slot, a wrong kind") {
  CHECK_THROWS_WITH(HtmlTemplate("<p>{{missing}}</p>").render(),
                    Catch::Contains("no value for {{missing}}"));
  CHECK_THROWS_WITH(HtmlTemplate("<p></p>").text("extra", "x").render(),
                    Catch::Contains("{{extra}}"));
  CHECK_THROWS_WITH(HtmlTemplate("{{{svg}}}").text("svg", "<svg/>").render(),
                    Catch::Contains("a markup slot given text"));
  CHECK_THROWS_WITH(HtmlTemplate("{{t}}").markup("t", "<b/>").render(),
                    Catch::Contains("a text slot given markup"));
  CHECK_THROWS_WITH(HtmlTemplate("<p>{{open").render(), Catch::Contains("is not closed"));
}

TEST_CASE("run_program: arguments reach the program as they are, no shell") {
  const auto test = find_program("test");
  REQUIRE(test);
  // One argument with a space and shell syntax in it, compared with itself: 0 only if each
  // reached `test` whole and unexpanded.
  CHECK(run_program(*test, {"a b $(false) \"q\"", "=", "a b $(false) \"q\""}) == 0);
  CHECK(run_program(*test, {"$HOME", "=",
                            std::string(std::getenv("HOME") ? std::getenv("HOME") : "")}) == 1);
  CHECK(run_program(*test, {"x", "=", "y"}) == 1);
  CHECK_FALSE(run_program("/nonexistent/program", {}));
  CHECK_FALSE(find_program("no-such-program-tandem"));
}

}  // namespace demo_parts_test
