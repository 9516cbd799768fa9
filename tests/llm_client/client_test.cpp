// SPDX-License-Identifier: MIT
/// \file The OpenAI-compatible client against a real HTTP server on 127.0.0.1.

#include <chrono>
#include <string>
#include <vector>

#include <boost/json.hpp>
#include <catch2/catch.hpp>

#include "llm_client/openai_client.hpp"
#include "llm_client/test_server.hpp"

namespace client_test {

using Catch::Matchers::Contains;
using tandem::llm_client::ClientOptions;
using tandem::llm_client::HttpStatusError;
using tandem::llm_client::OpenAiClient;
using tandem::llm_client::TimeoutError;
using tandem::nl::ChatRequest;
using tandem::nl::LlmError;
using tandem::test::Connection;
using tandem::test::http_chunk;
using tandem::test::http_response;
using tandem::test::TestServer;
using namespace std::chrono_literals;

namespace {

ClientOptions fast_options(const TestServer& server) {
  ClientOptions o;
  o.base_url = server.url();
  o.api_key = "";
  o.timeout = 2s;
  o.initial_backoff = 10ms;
  o.max_backoff = 40ms;
  o.max_retries = 3;
  return o;
}

ChatRequest simple_request() {
  ChatRequest r;
  r.messages = {{"system", "You translate."}, {"user", "go to a then b"}};
  return r;
}

const char* ok_body =
    "{\"id\":\"x\",\"object\":\"chat.completion\",\"model\":\"m1\",\"choices\":[{\"index\":0,"
    "\"message\":{\"role\":\"assistant\",\"content\":\"F(a & F b)\"},\"finish_reason\":\"stop\"}]}";

TestServer::Handler answer(std::string body) {
  return [body](Connection& c) { c.write(http_response(200, "OK", body)); };
}

std::string stream_headers(bool chunked) {
  std::string h =
      "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-cache\r\n";
  h += chunked ? "Transfer-Encoding: chunked\r\n\r\n" : "Connection: close\r\n\r\n";
  return h;
}

std::string delta_event(const std::string& content) {
  return "data: " +
         boost::json::serialize(boost::json::object{
             {"choices",
              boost::json::array{boost::json::object{
                  {"index", 0}, {"delta", boost::json::object{{"content", content}}}}}}}) +
         "\n\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("LLM client: a plain answer, and every field of the request it sends",
          "[llm_client][http]") {
  TestServer server({answer(ok_body)});
  ClientOptions o = fast_options(server);
  o.model = "tiny-model";
  o.api_key = "sekret";
  OpenAiClient client(o);
  ChatRequest r = simple_request();
  r.messages[1].content = "va à la salle \"b\"";
  r.temperature = 0.25;
  r.max_tokens = 32;
  r.stop = {"\nCommand:"};
  r.seed = 7;
  r.grammar = "root ::= \"a\"";
  const auto resp = client.complete(r);
  CHECK(resp.text == "F(a & F b)");
  CHECK(resp.finish_reason == "stop");
  CHECK(resp.model == "m1");
  CHECK(client.last_attempts() == 1);

  const auto reqs = server.requests();
  REQUIRE(reqs.size() == 1);
  CHECK(reqs[0].method == "POST");
  CHECK(reqs[0].target == "/v1/chat/completions");
  CHECK(reqs[0].header("authorization") == "Bearer sekret");
  CHECK_THAT(reqs[0].header("content-type"), Contains("application/json"));
  CHECK(reqs[0].header("host") == "127.0.0.1:" + std::to_string(server.port()));
  const auto body = boost::json::parse(reqs[0].body).as_object();
  CHECK(body.at("model").as_string() == "tiny-model");
  REQUIRE(body.at("messages").as_array().size() == 2);
  CHECK(body.at("messages").as_array()[0].at("role").as_string() == "system");
  CHECK(body.at("messages").as_array()[1].at("content").as_string() == "va à la salle \"b\"");
  CHECK(body.at("temperature").as_double() == Approx(0.25));
  CHECK(body.at("max_tokens").to_number<int>() == 32);
  CHECK(body.at("stop").as_array()[0].as_string() == "\nCommand:");
  CHECK(body.at("seed").to_number<int>() == 7);
  CHECK(body.at("grammar").as_string() == "root ::= \"a\"");
  CHECK(body.at("stream").as_bool() == false);
}

TEST_CASE("LLM client: no key, no model, no grammar leave those out", "[llm_client][http]") {
  TestServer server({answer(ok_body)});
  OpenAiClient client(fast_options(server));
  client.complete(simple_request());
  const auto reqs = server.requests();
  REQUIRE(reqs.size() == 1);
  CHECK(reqs[0].header("authorization").empty());
  const auto body = boost::json::parse(reqs[0].body).as_object();
  CHECK_FALSE(body.contains("model"));
  CHECK_FALSE(body.contains("grammar"));
  CHECK_FALSE(body.contains("seed"));
}

TEST_CASE("LLM client: a streamed answer, chunked, with lines split across reads",
          "[llm_client][http][stream]") {
  const std::size_t piece = GENERATE(std::size_t{1}, std::size_t{5}, std::size_t{64});
  std::string events = ": ping\n\n";
  events += "data: {\"choices\":[{\"index\":0,\"delta\":{\"role\":\"assistant\"}}]}\r\n\r\n";
  events += delta_event("F(a");
  events += ": keep-alive\n";
  events += delta_event(" & F b)");
  events +=
      "data: {\"choices\":[{\"index\":0,\"delta\":{},\"finish_reason\":\"stop\"}],"
      "\"model\":\"m2\"}\n\n";
  events += "data: [DONE]\n\n";
  TestServer server({[&](Connection& c) {
    c.write(stream_headers(true));
    for (std::size_t i = 0; i < events.size(); i += piece) {
      if (!c.write(http_chunk(std::string_view(events).substr(i, piece)))) return;
      if (i % (piece * 16) == 0) std::this_thread::sleep_for(1ms);  // separate reads
    }
    c.write(http_chunk(""));
  }});
  ClientOptions o = fast_options(server);
  o.stream = true;
  std::vector<std::string> pieces;
  o.on_delta = [&](std::string_view p) { pieces.emplace_back(p); };
  OpenAiClient client(o);
  const auto resp = client.complete(simple_request());
  CHECK(resp.text == "F(a & F b)");
  CHECK(resp.finish_reason == "stop");
  CHECK(resp.model == "m2");
  CHECK(pieces == std::vector<std::string>{"F(a", " & F b)"});
  const auto body = boost::json::parse(server.requests().at(0).body).as_object();
  CHECK(body.at("stream").as_bool() == true);
  CHECK(server.requests().at(0).header("accept") == "text/event-stream");
}

TEST_CASE("LLM client: a stream closed without [DONE] is fine once a finish reason came",
          "[llm_client][http][stream]") {
  TestServer server({[](Connection& c) {
    c.write(stream_headers(false));
    c.write(delta_event("G !c"));
    c.write("data: {\"choices\":[{\"delta\":{},\"finish_reason\":\"length\"}]}\n");
  }});
  ClientOptions o = fast_options(server);
  o.stream = true;
  OpenAiClient client(o);
  const auto resp = client.complete(simple_request());
  CHECK(resp.text == "G !c");
  CHECK(resp.finish_reason == "length");
}

TEST_CASE("LLM client: a stream cut off before any end is an error", "[llm_client][http][stream]") {
  TestServer server({[](Connection& c) {
    c.write(stream_headers(false));
    c.write(delta_event("F (a &"));
  }});
  ClientOptions o = fast_options(server);
  o.stream = true;
  OpenAiClient client(o);
  CHECK_THROWS_WITH(client.complete(simple_request()), Contains("without [DONE]"));
}

TEST_CASE("LLM client: a server that ignores `stream` and answers JSON still works",
          "[llm_client][http][stream]") {
  TestServer server({answer(ok_body)});
  ClientOptions o = fast_options(server);
  o.stream = true;
  OpenAiClient client(o);
  CHECK(client.complete(simple_request()).text == "F(a & F b)");
}

TEST_CASE("LLM client: garbage answers are clear errors, not retried", "[llm_client][http]") {
  SECTION("not JSON") {
    TestServer server({answer("<html>oops</html>")});
    OpenAiClient client(fast_options(server));
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("malformed JSON"));
    CHECK(server.connections() == 1);
  }
  SECTION("not HTTP") {
    TestServer server({[](Connection& c) { c.write("SSH-2.0-OpenSSH_9.2\r\n\r\n"); }});
    OpenAiClient client(fast_options(server));
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("not HTTP"));
    CHECK(server.connections() == 1);
  }
  SECTION("a streamed event that is not JSON") {
    TestServer server({[](Connection& c) {
      c.write(stream_headers(false));
      c.write("data: {\"choices\": [oops\n\n");
    }});
    ClientOptions o = fast_options(server);
    o.stream = true;
    OpenAiClient client(o);
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("malformed JSON in a streamed"));
  }
  SECTION("an error event in the stream") {
    TestServer server({[](Connection& c) {
      c.write(stream_headers(false));
      c.write("data: {\"error\":{\"message\":\"context too long\",\"code\":400}}\n\n");
    }});
    ClientOptions o = fast_options(server);
    o.stream = true;
    OpenAiClient client(o);
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("context too long"));
  }
}

TEST_CASE("LLM client: empty choices and missing content are errors", "[llm_client][http]") {
  SECTION("no choices") {
    TestServer server({answer(R"({"choices":[]})")});
    OpenAiClient client(fast_options(server));
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("no choices"));
  }
  SECTION("null content") {
    TestServer server({answer(R"({"choices":[{"message":{"role":"assistant","content":null}}]})")});
    OpenAiClient client(fast_options(server));
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("no text content"));
  }
  SECTION("an error object with status 200") {
    TestServer server({answer(R"({"error":{"message":"model not loaded"}})")});
    OpenAiClient client(fast_options(server));
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("model not loaded"));
  }
}

TEST_CASE("LLM client: 500s then success is retried with backoff", "[llm_client][http][retry]") {
  auto fail = [](Connection& c) {
    c.write(http_response(500, "Internal Server Error", R"({"error":{"message":"busy"}})"));
  };
  TestServer server({fail, fail, answer(ok_body)});
  OpenAiClient client(fast_options(server));
  CHECK(client.complete(simple_request()).text == "F(a & F b)");
  CHECK(server.connections() == 3);
  CHECK(client.last_attempts() == 3);
}

TEST_CASE("LLM client: retries are bounded and the error carries the server's message",
          "[llm_client][http][retry]") {
  TestServer server({[](Connection& c) {
    c.write(http_response(503, "Service Unavailable", R"({"error":{"message":"model crashed"}})"));
  }});
  ClientOptions o = fast_options(server);
  o.max_retries = 2;
  OpenAiClient client(o);
  CHECK_THROWS_WITH(client.complete(simple_request()), Contains("HTTP 503") &&
                                                           Contains("model crashed") &&
                                                           Contains("after 3 attempts"));
  CHECK(server.connections() == 3);
}

TEST_CASE("LLM client: 429 honours Retry-After, capped", "[llm_client][http][retry]") {
  SECTION("a short Retry-After is waited for") {
    TestServer server({[](Connection& c) {
                         c.write(http_response(429, "Too Many Requests",
                                               R"({"error":{"message":"slow down"}})",
                                               "Retry-After: 1\r\n"));
                       },
                       answer(ok_body)});
    OpenAiClient client(fast_options(server));
    const auto t0 = std::chrono::steady_clock::now();
    CHECK(client.complete(simple_request()).text == "F(a & F b)");
    CHECK(seconds_since(t0) >= 0.9);
    CHECK(server.connections() == 2);
  }
  SECTION("a long Retry-After is capped by max_retry_after") {
    TestServer server(
        {[](Connection& c) {
           c.write(http_response(429, "Too Many Requests", "{}", "Retry-After: 3600\r\n"));
         },
         answer(ok_body)});
    ClientOptions o = fast_options(server);
    o.max_retry_after = 150ms;
    OpenAiClient client(o);
    const auto t0 = std::chrono::steady_clock::now();
    CHECK(client.complete(simple_request()).text == "F(a & F b)");
    const double s = seconds_since(t0);
    CHECK(s >= 0.14);
    CHECK(s < 3.0);
  }
}

TEST_CASE("LLM client: client errors (4xx) are not retried", "[llm_client][http]") {
  TestServer server({[](Connection& c) {
    c.write(http_response(401, "Unauthorized",
                          R"({"error":{"message":"Incorrect API key provided"}})"));
  }});
  OpenAiClient client(fast_options(server));
  try {
    client.complete(simple_request());
    FAIL("no exception");
  } catch (const HttpStatusError& e) {
    CHECK(e.status() == 401);
    CHECK(e.server_message() == "Incorrect API key provided");
    CHECK_THAT(std::string(e.what()), Contains("HTTP 401") && Contains("/v1/chat/completions"));
  }
  CHECK(server.connections() == 1);
}

TEST_CASE("LLM client: a server that hangs is cut off by the timeout", "[llm_client][http][time]") {
  TestServer server({[](Connection& c) { c.wait_for_close(5s); }});
  ClientOptions o = fast_options(server);
  o.timeout = 300ms;
  OpenAiClient client(o);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_AS(client.complete(simple_request()), TimeoutError);
  const double s = seconds_since(t0);
  CHECK(s >= 0.25);
  CHECK(s < 2.0);
  CHECK(server.connections() == 1);  // a timeout is not retried by default
}

TEST_CASE("LLM client: with retry_on_timeout a hang is retried, a bounded number of times",
          "[llm_client][http][time]") {
  TestServer server({[](Connection& c) { c.wait_for_close(5s); }, answer(ok_body)});
  ClientOptions o = fast_options(server);
  o.timeout = 200ms;
  o.retry_on_timeout = true;
  o.max_retries = 1;
  OpenAiClient client(o);
  CHECK(client.complete(simple_request()).text == "F(a & F b)");
  CHECK(server.connections() == 2);
}

TEST_CASE("LLM client: a slow trickle", "[llm_client][http][time][stream]") {
  std::string events = delta_event("F a") + delta_event(" & F b") +
                       "data: {\"choices\":[{\"delta\":{},\"finish_reason\":\"stop\"}]}\n\n" +
                       "data: [DONE]\n\n";
  SECTION("slower than the deadline: timeout") {
    TestServer server({[&](Connection& c) {
      c.write(stream_headers(false));
      c.trickle(events, 1, 20ms);  // about 4 s in all
    }});
    ClientOptions o = fast_options(server);
    o.stream = true;
    o.timeout = 400ms;
    OpenAiClient client(o);
    const auto t0 = std::chrono::steady_clock::now();
    CHECK_THROWS_AS(client.complete(simple_request()), TimeoutError);
    CHECK(seconds_since(t0) < 2.0);
  }
  SECTION("within the deadline: the whole answer") {
    TestServer server({[&](Connection& c) {
      c.write(stream_headers(false));
      c.trickle(events, 16, 10ms);
    }});
    ClientOptions o = fast_options(server);
    o.stream = true;
    OpenAiClient client(o);
    CHECK(client.complete(simple_request()).text == "F a & F b");
  }
}

TEST_CASE("LLM client: connection refused is retried, then a clear error",
          "[llm_client][http][retry]") {
  // A port that was just free: bind, note it, close.
  unsigned short port = 0;
  {
    boost::asio::io_context ioc;
    boost::asio::ip::tcp::acceptor a(
        ioc, boost::asio::ip::tcp::endpoint(boost::asio::ip::address_v4::loopback(), 0));
    port = a.local_endpoint().port();
  }
  ClientOptions o;
  o.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
  o.initial_backoff = 10ms;
  o.max_retries = 2;
  o.timeout = 2s;
  OpenAiClient client(o);
  CHECK_THROWS_WITH(client.complete(simple_request()),
                    Contains("cannot connect") && Contains("after 3 attempts"));
  CHECK(client.last_attempts() == 3);
}

TEST_CASE("LLM client: the server closing without an answer is retried",
          "[llm_client][http][retry]") {
  TestServer server({[](Connection&) {}, answer(ok_body)});
  OpenAiClient client(fast_options(server));
  CHECK(client.complete(simple_request()).text == "F(a & F b)");
  CHECK(server.connections() == 2);
}

TEST_CASE("LLM client: a message that is not UTF-8 is refused before sending",
          "[llm_client][http]") {
  TestServer server({answer(ok_body)});
  OpenAiClient client(fast_options(server));
  ChatRequest r = simple_request();
  r.messages[1].content = "caf\xE9";  // Latin-1
  CHECK_THROWS_WITH(client.complete(r), Contains("message 2") && Contains("UTF-8"));
  CHECK(server.connections() == 0);
}

TEST_CASE("LLM client: options are checked", "[llm_client]") {
  ClientOptions o;
  o.base_url = "ftp://example.org";
  CHECK_THROWS_WITH(OpenAiClient(o), Contains("http or https"));
  o.base_url = "http://127.0.0.1:8080/v1";
  o.timeout = 0ms;
  CHECK_THROWS_AS(OpenAiClient(o), tandem::Error);
}

TEST_CASE("LLM client: HTTPS with certificate checks", "[llm_client][https]") {
  static const tandem::test::Certificate cert =
      tandem::test::self_signed_certificate("IP:127.0.0.1");
  SECTION("a certificate the client trusts, for the host it asked for") {
    TestServer server({answer(ok_body)}, &cert);
    ClientOptions o = fast_options(server);
    o.ca_certificates_pem = cert.cert_pem;
    o.api_key = "sekret";
    OpenAiClient client(o);
    CHECK(client.url().tls());
    CHECK(client.complete(simple_request()).text == "F(a & F b)");
    REQUIRE(server.requests().size() == 1);
    CHECK(server.requests()[0].header("authorization") == "Bearer sekret");
  }
  SECTION("streaming over TLS") {
    TestServer server({[](Connection& c) {
                        c.write(stream_headers(true));
                        c.write(http_chunk(delta_event("G !c")));
                        c.write(http_chunk("data: [DONE]\n\n"));
                        c.write(http_chunk(""));
                      }},
                      &cert);
    ClientOptions o = fast_options(server);
    o.ca_certificates_pem = cert.cert_pem;
    o.stream = true;
    OpenAiClient client(o);
    CHECK(client.complete(simple_request()).text == "G !c");
  }
  SECTION("an untrusted certificate is refused, not retried") {
    TestServer server({answer(ok_body)}, &cert);
    OpenAiClient client(fast_options(server));
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("TLS handshake"));
    CHECK(server.connections() == 0);
  }
  SECTION("a certificate for another host is refused") {
    static const tandem::test::Certificate other =
        tandem::test::self_signed_certificate("DNS:model.example.org");
    TestServer server({answer(ok_body)}, &other);
    ClientOptions o = fast_options(server);
    o.ca_certificates_pem = other.cert_pem;
    OpenAiClient client(o);
    CHECK_THROWS_WITH(client.complete(simple_request()), Contains("TLS handshake"));
  }
  SECTION("verify_tls = false accepts any certificate") {
    TestServer server({answer(ok_body)}, &cert);
    ClientOptions o = fast_options(server);
    o.verify_tls = false;
    OpenAiClient client(o);
    CHECK(client.complete(simple_request()).text == "F(a & F b)");
  }
}

TEST_CASE("LLM client: the request's deadline caps a Retry-After, and says so",
          "[llm_client][http][retry][budget]") {
  // Issue 14: `--timeout 5` against a 429 with `Retry-After: 100000` held the tool 90 s.
  TestServer server({[](Connection& c) {
    c.write(http_response(429, "Too Many Requests", R"({"error":{"message":"slow down"}})",
                          "Retry-After: 100000\r\n"));
  }});
  ClientOptions o = fast_options(server);
  o.max_retry_after = 30s;
  int waits = 0;
  o.on_retry_wait = [&](const tandem::llm_client::RetryWait&) { ++waits; };
  OpenAiClient client(o);
  ChatRequest r = simple_request();
  r.deadline = std::chrono::steady_clock::now() + 1500ms;
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(client.complete(r), Contains("HTTP 429") && Contains("slow down") &&
                                            Contains("asks to wait 100000 s (Retry-After)") &&
                                            Contains("of the time budget are left"));
  CHECK(seconds_since(t0) < 1.0);
  CHECK(waits == 0);
  CHECK(server.connections() == 1);
}

TEST_CASE("LLM client: a wait that fits the budget is announced, then taken",
          "[llm_client][http][retry][budget]") {
  TestServer server({[](Connection& c) {
                       c.write(http_response(429, "Too Many Requests",
                                             R"({"error":{"message":"slow down"}})",
                                             "Retry-After: 1\r\n"));
                     },
                     answer(ok_body)});
  ClientOptions o = fast_options(server);
  std::vector<tandem::llm_client::RetryWait> waits;
  o.on_retry_wait = [&](const tandem::llm_client::RetryWait& w) { waits.push_back(w); };
  OpenAiClient client(o);
  ChatRequest r = simple_request();
  r.deadline = std::chrono::steady_clock::now() + 5s;
  CHECK(client.complete(r).text == "F(a & F b)");
  REQUIRE(waits.size() == 1);
  CHECK(waits[0].wait == 1000ms);
  CHECK(waits[0].server_asked);
  CHECK(waits[0].next_attempt == 2);
  CHECK(waits[0].max_attempts == 4);
  CHECK_THAT(waits[0].reason, Contains("HTTP 429 Too Many Requests: slow down"));
}

TEST_CASE("LLM client: each attempt's timeout is cut to what is left of the deadline",
          "[llm_client][http][time][budget]") {
  TestServer server({[](Connection& c) { c.wait_for_close(5s); }});
  ClientOptions o = fast_options(server);
  o.timeout = 3s;
  o.retry_on_timeout = true;  // even so: no time is left for a retry
  OpenAiClient client(o);
  ChatRequest r = simple_request();
  r.deadline = std::chrono::steady_clock::now() + 400ms;
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(client.complete(r), Contains("what was left of the time budget"));
  const double s = seconds_since(t0);
  CHECK(s >= 0.3);
  CHECK(s < 1.5);
  CHECK(server.connections() == 1);
  // A deadline already past: nothing is sent.
  r.deadline = std::chrono::steady_clock::now() - 1ms;
  CHECK_THROWS_WITH(client.complete(r), Contains("time budget ran out before"));
  CHECK(server.connections() == 1);
}

TEST_CASE("LLM client: what the server writes reaches messages escaped, the key masked",
          "[llm_client][http][safe_text]") {
  SECTION("an error body with terminal escapes and the echoed key") {
    TestServer server({[](Connection& c) {
      c.write(http_response(
          401,
          "Unauthorized\xC2\x9B"
          "2J",  // a C1 CSI in the reason phrase (obs-text)
          "{\"error\":{\"message\":\"\\u001b]0;owned\\u0007Incorrect API key provided: "
          "sk-test-0123456789\"}}"));
    }});
    ClientOptions o = fast_options(server);
    o.api_key = "sk-test-0123456789";
    OpenAiClient client(o);
    try {
      client.complete(simple_request());
      FAIL("no exception");
    } catch (const HttpStatusError& e) {
      const std::string what = e.what();
      CHECK(what.find('\x1b') == std::string::npos);
      CHECK(what.find('\x07') == std::string::npos);
      CHECK(what.find("\xC2\x9B") == std::string::npos);
      CHECK_THAT(what, Contains("Unauthorized\\u009b2J"));
      CHECK(what.find("sk-test-0123456789") == std::string::npos);
      CHECK_THAT(what, Contains("\\x1b]0;owned\\x07Incorrect API key provided: [API key]"));
      CHECK(e.server_message().find("sk-test") == std::string::npos);
    }
    CHECK(server.requests().at(0).header("authorization") == "Bearer sk-test-0123456789");
  }
  SECTION("garbage that is not JSON") {
    TestServer server(
        {answer("\x1b[2Joops \xC2\x9B"
                "31m")});
    OpenAiClient client(fast_options(server));
    try {
      client.complete(simple_request());
      FAIL("no exception");
    } catch (const LlmError& e) {
      const std::string what = e.what();
      CHECK(what.find('\x1b') == std::string::npos);
      CHECK_THAT(what, Contains("\\x1b[2Joops \\u009b31m"));
    }
  }
}

}  // namespace client_test
