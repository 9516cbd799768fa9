// SPDX-License-Identifier: MIT
/// \file `tandem translate --llm URL` end to end against a loopback model server: lifting,
/// retries with the error fed back, the key, the model, the timeout, and the exit status.

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include "cli/translate_command.hpp"
#include "llm_client/test_server.hpp"

using Catch::Matchers::Contains;
using tandem::cli::run_translate_command;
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

struct Run {
  int status;
  std::string out;
  std::string err;
};

Run run(const std::vector<std::string>& args, const std::string& input = "") {
  std::istringstream in(input);
  std::ostringstream out;
  std::ostringstream err;
  const int status = run_translate_command(args, in, out, err);
  return {status, out.str(), err.str()};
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

TEST_CASE("translate --llm: texts from standard input; an untranslatable one is an error line",
          "[llm_client][cli]") {
  // Text 1 succeeds; text 2 gets three answers outside the vocabulary; text 3 succeeds.
  TestServer server({says("F a"), says("F zz"), says("F zz"), says("F zz"), says("G !a")});
  const Run r = run({"--llm", server.url(), "--vocabulary", "dock,lava"},
                    "go to the dock\n\nfly to the moon\navoid the lava\n");
  CHECK(r.status == 1);
  CHECK(r.out == "F dock\nG !lava\n");
  CHECK_THAT(r.err, Contains("error: cannot translate \"fly to the moon\"") &&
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

TEST_CASE("translate --llm: --timeout bounds each request", "[llm_client][cli][time]") {
  TestServer server({[](Connection& c) { c.wait_for_close(std::chrono::seconds(5)); }});
  const auto t0 = std::chrono::steady_clock::now();
  const Run r = run({"--llm", server.url(), "--timeout", "0.3", "go somewhere"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(r.status == 1);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains("error: cannot translate \"go somewhere\"") &&
                        Contains("no answer within 300 ms"));
  CHECK(s < 2.0);
}

TEST_CASE("translate --llm: a bad URL is a usage error", "[llm_client][cli]") {
  CHECK_THROWS_AS(run({"--llm", "localhost:8080", "x"}), tandem::cli::UsageError);
  CHECK_THROWS_AS(run({"--llm", "http://127.0.0.1:8080/v1", "--timeout", "soon", "x"}),
                  tandem::cli::UsageError);
}
