// SPDX-License-Identifier: MIT
/// \file The server-sent-events reader and the base-URL parser, without a network.

#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "llm_client/sse.hpp"
#include "llm_client/url.hpp"

namespace sse_url_test {

using Catch::Matchers::Contains;
using tandem::llm_client::parse_url;
using tandem::llm_client::SseParser;
using tandem::llm_client::UrlError;

namespace {

std::vector<std::string> events_of(const std::vector<std::string>& pieces) {
  SseParser p;
  std::vector<std::string> out;
  auto on = [&](std::string_view d) { out.emplace_back(d); };
  for (const auto& piece : pieces) p.feed(piece, on);
  p.finish(on);
  return out;
}

}  // namespace

TEST_CASE("SSE: data lines, comments, other fields and line endings", "[llm_client][sse]") {
  const std::string stream =
      ": ping\n"
      "event: message\n"
      "id: 1\n"
      "data: {\"a\":1}\n"
      "\n"
      "data:no-space\r\n"
      "\r\n"
      "data: line one\n"
      "data: line two\n"
      "\n"
      ": another ping\r\r"
      "data: [DONE]\r"
      "\r";
  const std::vector<std::string> expected{"{\"a\":1}", "no-space", "line one\nline two", "[DONE]"};
  CHECK(events_of({stream}) == expected);

  SECTION("split at every position, and byte by byte") {
    for (std::size_t cut = 0; cut <= stream.size(); ++cut)
      CHECK(events_of({stream.substr(0, cut), stream.substr(cut)}) == expected);
    std::vector<std::string> bytes;
    for (char c : stream) bytes.emplace_back(1, c);
    CHECK(events_of(bytes) == expected);
  }
  SECTION("random splits (seeded)") {
    std::mt19937 rng(42);
    for (int round = 0; round < 50; ++round) {
      std::vector<std::string> pieces;
      std::size_t i = 0;
      while (i < stream.size()) {
        const std::size_t n = 1 + rng() % 9;
        pieces.push_back(stream.substr(i, n));
        i += n;
      }
      CHECK(events_of(pieces) == expected);
    }
  }
}

TEST_CASE("SSE: a last event without a blank line is completed at the end", "[llm_client][sse]") {
  CHECK(events_of({"data: x\n"}) == std::vector<std::string>{"x"});
  CHECK(events_of({"data: y"}) == std::vector<std::string>{"y"});
  CHECK(events_of({": only a comment\n\n"}).empty());
  CHECK(events_of({""}).empty());
}

TEST_CASE("URL: base URLs of the usual servers", "[llm_client][url]") {
  auto u = parse_url("http://127.0.0.1:8080/v1");
  CHECK(u.scheme == "http");
  CHECK(u.host == "127.0.0.1");
  CHECK(u.port == "8080");
  CHECK(u.path == "/v1");
  CHECK(u.chat_completions_target() == "/v1/chat/completions");
  CHECK(u.host_header() == "127.0.0.1:8080");

  u = parse_url("https://api.openai.com/v1/");
  CHECK(u.tls());
  CHECK(u.port == "443");
  CHECK(u.path == "/v1");
  CHECK(u.host_header() == "api.openai.com");

  u = parse_url("HTTP://localhost:11434/v1/chat/completions");
  CHECK(u.scheme == "http");
  CHECK(u.chat_completions_target() == "/v1/chat/completions");

  u = parse_url("http://example.org");
  CHECK(u.port == "80");
  CHECK(u.path.empty());
  CHECK(u.chat_completions_target() == "/chat/completions");

  u = parse_url("http://[::1]:9000/v1");
  CHECK(u.host == "::1");
  CHECK(u.host_header() == "[::1]:9000");
}

TEST_CASE("URL: bad base URLs say what is wrong", "[llm_client][url]") {
  CHECK_THROWS_WITH(parse_url("127.0.0.1:8080"), Contains("http://"));
  CHECK_THROWS_WITH(parse_url("ftp://x/v1"), Contains("http or https"));
  CHECK_THROWS_WITH(parse_url("http:///v1"), Contains("no host"));
  CHECK_THROWS_WITH(parse_url("http://host:/v1"), Contains("empty port"));
  CHECK_THROWS_WITH(parse_url("http://host:80a/v1"), Contains("number"));
  CHECK_THROWS_WITH(parse_url("http://host:70000"), Contains("65535"));
  CHECK_THROWS_WITH(parse_url("http://user:pw@host/v1"), Contains("TANDEM_LLM_API_KEY"));
  // The credentials are not echoed.
  CHECK_THROWS_WITH(parse_url("http://user:s3cret-pw@host/v1"),
                    Contains("'http://***@host/v1'") && !Contains("s3cret"));
  CHECK_THROWS_WITH(parse_url("http://[::1/v1"), Contains("["));
  CHECK_THROWS_AS(parse_url("http://host/v1?x=1"), UrlError);
}

}  // namespace sse_url_test
