// SPDX-License-Identifier: MIT
/// \file `tandem translate --llm URL` end to end against a loopback model server: lifting,
/// retries with the error fed back, the key, the model, the timeout, and the exit status.

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include "llm_client/cli_commands.hpp"
#include "llm_client/test_server.hpp"

namespace translate_cli_test {

using Catch::Matchers::Contains;
using tandem::test::Connection;
using tandem::test::http_response;
using tandem::test::TestServer;

namespace {

std::string chat_answer(const std::string& content) {
  return boost::json::serialize(boost::json::object{
      {"choices", boost::json::array{boost::json::object{
                      {"message", boost::json::object{{"role", "assistant"}, {"content", content}}},
                      {"finish_reason", "stop"}}}}});
}

TestServer::Handler says(const std::string& content) {
  return [content](Connection& c) { c.write(http_response(200, "OK", chat_answer(content))); };
}

using Run = tandem::testing::CommandRun;

Run run(const std::vector<std::string>& args, const std::string& input = "") {
  return tandem::testing::run_translate(args, input);
}

/// The last user message of a recorded request.
std::string last_user_message(const tandem::test::HttpRequest& r) {
  const auto body = boost::json::parse(r.body).as_object();
  const auto& msgs = body.at("messages").as_array();
  return std::string(msgs.back().at("content").as_string());
}

}  // namespace

TEST_CASE("translate --llm: lifted text in, the world's names out", "[llm_client][cli]") {
  TestServer server({says("Here you go:\n```\nF(a & F b)\n```")});
  const Run r = run({"--llm", server.url(), "--model", "tiny", "--vocabulary", "kitchen,hall",
                     "go to the kitchen, then the hall"});
  CHECK(r.status == 0);
  CHECK(r.out == "F(kitchen & F hall)\n");
  CHECK(r.err.empty());
  const auto reqs = server.requests();
  REQUIRE(reqs.size() == 1);
  CHECK_THAT(last_user_message(reqs[0]),
             Contains("go to a, then b") && Contains("Use only these propositions: a, b."));
  CHECK(boost::json::parse(reqs[0].body).at("model").as_string() == "tiny");
}

TEST_CASE("translate --llm: a bad answer is asked again with the error fed back",
          "[llm_client][cli]") {
  TestServer server({says("F(a &"), says("G !a")});
  const Run r = run({"--llm", server.url(), "--vocabulary", "lava", "never step on the lava"});
  CHECK(r.status == 0);
  CHECK(r.out == "G !lava\n");
  const auto reqs = server.requests();
  REQUIRE(reqs.size() == 2);
  CHECK_THAT(last_user_message(reqs[1]), Contains("could not be used") && Contains("F(a &"));
}

TEST_CASE("translate --llm: standard input keeps lines aligned; a refused line is empty",
          "[llm_client][cli][batch]") {
  // Line 1 succeeds; line 2 is blank; line 3 gets three answers outside the vocabulary;
  // line 4 succeeds.
  TestServer server({says("F a"), says("F zz"), says("F zz"), says("F zz"), says("G !a")});
  const Run r = run({"--llm", server.url(), "--vocabulary", "dock,lava"},
                    "go to the dock\n\nfly to the moon\navoid the lava\n");
  CHECK(r.status == 1);
  CHECK(r.out == "F dock\n\n\nG !lava\n");
  CHECK_THAT(r.err, Contains("error: 3: cannot translate \"fly to the moon\"") &&
                        Contains("outside the vocabulary: zz"));
  CHECK(server.connections() == 5);
}

TEST_CASE("translate --llm: preferences, and the key from TANDEM_LLM_API_KEY",
          "[llm_client][cli]") {
  TestServer server({says("The human will mop.\nLogical Command for AI: \"vacuum & !mop\"")});
  ::setenv("TANDEM_LLM_API_KEY", "k-123", 1);
  const Run r = run({"--llm", server.url(), "--kind", "preference", "--vocabulary", "vacuum,mop",
                     "I'll mop, you vacuum"});
  ::unsetenv("TANDEM_LLM_API_KEY");
  CHECK(r.status == 0);
  CHECK(r.out == "!mop & vacuum\n");
  CHECK(server.requests().at(0).header("authorization") == "Bearer k-123");
}

TEST_CASE("translate --llm: --timeout bounds a request", "[llm_client][cli][time]") {
  TestServer server({[](Connection& c) { c.wait_for_close(std::chrono::seconds(5)); }});
  const auto t0 = std::chrono::steady_clock::now();
  const Run r = run({"--llm", server.url(), "--timeout", "0.3", "go somewhere"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains("error: cannot translate \"go somewhere\"") &&
                        Contains("no answer within") && Contains("time budget"));
  CHECK(s < 2.0);
}

TEST_CASE("translate --llm: --timeout is the whole budget; a Retry-After past it ends at once",
          "[llm_client][cli][time][budget]") {
  // Issue 14's reproduction: 429 with `Retry-After: 100000` held `--timeout 5` for 90 s.
  TestServer server({[](Connection& c) {
    c.write(http_response(429, "Too Many Requests", R"({"error":{"message":"rate limited"}})",
                          "Retry-After: 100000\r\n"));
  }});
  const auto t0 = std::chrono::steady_clock::now();
  const Run r = run({"--llm", server.url(), "--timeout", "5", "go somewhere"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.status == 1);
  CHECK(s < 2.0);
  CHECK_THAT(r.err, Contains("rate limited") && Contains("asks to wait 100000 s") &&
                        Contains("time budget"));
  CHECK(server.connections() == 1);
}

TEST_CASE("translate --llm: a wait within the budget is said on standard error",
          "[llm_client][cli][time][budget]") {
  TestServer server({[](Connection& c) {
                       c.write(http_response(503, "Service Unavailable",
                                             R"({"error":{"message":"loading model"}})",
                                             "Retry-After: 1\r\n"));
                     },
                     says("F a")});
  const Run r =
      run({"--llm", server.url(), "--timeout", "10", "--vocabulary", "dock", "go to the dock"});
  CHECK(r.status == 0);
  CHECK(r.out == "F dock\n");
  CHECK_THAT(r.err, Contains("note: waiting 1 s before attempt 2 of 4 (as the server asked: "
                             "HTTP 503 Service Unavailable: loading model)"));
}

TEST_CASE("translate --llm: the budget spans the translator's own attempts too",
          "[llm_client][cli][time][budget]") {
  // Every answer is unusable and comes after 400 ms: a 1 s budget allows about two.
  TestServer server({[](Connection& c) {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    c.write(http_response(200, "OK", chat_answer("not a formula (")));
  }});
  const auto t0 = std::chrono::steady_clock::now();
  const Run r = run({"--llm", server.url(), "--timeout", "1", "go somewhere"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.status == 1);
  CHECK(s < 1.8);
  CHECK(server.connections() <= 3);
  CHECK_THAT(r.err, Contains("time budget"));
}

TEST_CASE("translate --llm: a reply with terminal escapes is printed escaped",
          "[llm_client][cli][safe_text]") {
  // Issue 14: `ESC]0;...BEL ESC[2J` in a reply reached standard error raw.
  const std::string reply = "\x1b]0;pwned\x07\x1b[2J I refuse";
  TestServer server({says(reply)});
  const Run r = run({"--llm", server.url(), "--vocabulary", "dock", "go to the dock"});
  CHECK(r.status == 1);
  CHECK(r.err.find('\x1b') == std::string::npos);
  CHECK(r.err.find('\x07') == std::string::npos);
  CHECK_THAT(r.err, Contains("\\x1b]0;pwned\\x07\\x1b[2J I refuse"));
}

TEST_CASE("translate --llm: an API key the server echoes back is never printed",
          "[llm_client][cli][safe_text]") {
  TestServer server(
      {[](Connection& c) {
         c.write(http_response(
             401, "Unauthorized",
             R"({"error":{"message":"Incorrect API key provided: sk-live-987654321"}})"));
       },
       says("I was told the key is sk-live-987654321")});
  ::setenv("TANDEM_LLM_API_KEY", "sk-live-987654321", 1);
  const Run r = run({"--llm", server.url(), "go somewhere"}, "");
  const Run r2 = run({"--llm", server.url(), "go somewhere"}, "");
  ::unsetenv("TANDEM_LLM_API_KEY");
  CHECK(r.status == 1);
  CHECK(r.err.find("sk-live-987654321") == std::string::npos);
  CHECK_THAT(r.err, Contains("Incorrect API key provided: [API key]"));
  CHECK(r2.err.find("sk-live-987654321") == std::string::npos);
  CHECK_THAT(r2.err, Contains("the key is [API key]"));
}

TEST_CASE("translate: --timeout values say the range", "[llm_client][cli]") {
  for (const char* bad : {"abc", "1e300", "0.0001", "0", "-1", "inf", "nan", "", "0x10", "5 "}) {
    INFO(bad);
    CHECK_THROWS_WITH(run({"--llm", "http://127.0.0.1:1/v1", "--timeout", bad, "x"}),
                      Contains("--timeout must be a number of seconds from 0.001 to 86400"));
  }
  CHECK_THROWS_WITH(run({"--llm", "http://127.0.0.1:1/v1", "--timeout", "1e300", "x"}),
                    Contains("longer than a day"));
  CHECK_THROWS_WITH(run({"--llm", "http://127.0.0.1:1/v1", "--timeout", "0.0001", "x"}),
                    Contains("shorter than a millisecond"));
}

TEST_CASE("translate --llm: a bad URL is a usage error", "[llm_client][cli]") {
  CHECK_THROWS_AS(run({"--llm", "localhost:8080", "x"}), tandem::cli::UsageError);
  CHECK_THROWS_AS(run({"--llm", "http://127.0.0.1:8080/v1", "--timeout", "soon", "x"}),
                  tandem::cli::UsageError);
}

}  // namespace translate_cli_test
