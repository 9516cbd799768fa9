// SPDX-License-Identifier: MIT
#pragma once
/// \file `OpenAiClient`: an OpenAI-compatible chat-completions client over Boost.Beast
/// (HTTP, and HTTPS with OpenSSL) and Boost.JSON. It models `tandem::nl::LlmClient`.
///
/// It speaks `POST {base}/chat/completions` as llama.cpp's server, vLLM, Ollama's `/v1`
/// and OpenAI do: `model`, `messages`, `temperature`, `max_tokens`, `stop`, `seed`, and
/// llama.cpp's `grammar` (a GBNF text, sent only when the request has one). The API key
/// (`ClientOptions::api_key`, by default `$TANDEM_LLM_API_KEY`) goes in an
/// `Authorization: Bearer` header.
///
/// - Streaming (`ClientOptions::stream`): the answer arrives as server-sent events
///   (`data: {...}` lines with `choices[0].delta.content`, `: ping` comments, `[DONE]`),
///   chunked or not; each piece is handed to `on_delta` as it arrives.
/// - Timeout: one deadline (`timeout`, default 120 s) bounds each HTTP attempt from
///   resolving the host to the last byte, so a server that hangs or trickles is cut off.
/// - Retries: 429, 500, 502, 503, 504 and connection failures (refused, reset, closed
///   before an answer) are retried up to `max_retries` times with exponential backoff
///   (`initial_backoff`, doubling, at most `max_backoff`), honouring a `Retry-After` of
///   whole seconds (at most `max_retry_after`). A timeout is retried only with
///   `retry_on_timeout`. Before each wait, `on_retry_wait` hears how long and why (the
///   tool prints it: a wait is never silent).
/// - The request's `deadline` (`nl::ChatRequest::deadline`, the caller's whole budget)
///   caps everything: each attempt's timeout is cut to what is left, and a wait that would
///   end past it is not begun: the client gives up at once, saying how long the server
///   asked to wait and how much of the budget was left.
/// - Everything else is an `nl::LlmError` saying what happened: the HTTP status with the
///   server's own message, malformed JSON, an answer without choices or content, a
///   message that is not UTF-8.
/// - What the server wrote (its messages, reason phrases, pieces of a bad body) reaches
///   an error message only through `nl::printable` (control characters escaped) and with
///   the API key masked (`nl::masked`), so neither a terminal escape sequence nor an echoed
///   key is ever printed by a caller that shows the message.
///
/// One client serves one request at a time (it is not thread-safe); each request opens a
/// new connection.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/json.hpp>

#include <tandem/nl/llm_client.hpp>
#include <tandem/nl/safe_text.hpp>

#include "llm_client/answer.hpp"
#include "llm_client/sse.hpp"
#include "llm_client/url.hpp"

namespace tandem::llm_client {

/// A wait before another attempt, as `ClientOptions::on_retry_wait` hears of it.
struct RetryWait {
  std::chrono::milliseconds wait{};  ///< how long the client will sleep
  std::string reason;                ///< what failed ("HTTP 429 Too Many Requests: slow down")
  int next_attempt = 0;              ///< the attempt that follows the wait (2 for the first retry)
  int max_attempts = 0;              ///< attempts in all (1 + max_retries)
  bool server_asked = false;         ///< the wait is the server's Retry-After (capped)
};

struct ClientOptions {
  std::string base_url = "http://127.0.0.1:8080/v1";
  /// The model name; empty: the field is left out (llama.cpp serves its one model).
  std::string model;
  /// The Bearer token; nullopt: `$TANDEM_LLM_API_KEY` if set, else none.
  std::optional<std::string> api_key;
  /// Per HTTP attempt (and never past the request's deadline).
  std::chrono::milliseconds timeout{120'000};
  bool stream = false;
  /// Streaming: called with each piece of the answer as it arrives (the server's raw
  /// text: escape it with `nl::printable` before showing it).
  std::function<void(std::string_view)> on_delta;
  /// Called before each wait for a retry: how long, and why (already printable and masked).
  std::function<void(const RetryWait&)> on_retry_wait;
  int max_retries = 3;
  std::chrono::milliseconds initial_backoff{500};
  std::chrono::milliseconds max_backoff{8'000};
  std::chrono::milliseconds max_retry_after{30'000};
  bool retry_on_timeout = false;
  bool verify_tls = true;  ///< check the server's certificate and host name (HTTPS)
  /// Extra trusted certificates (PEM), beside the system's (a private CA, a test server).
  std::string ca_certificates_pem;
  /// The request field that carries `ChatRequest::grammar` (llama.cpp: "grammar").
  std::string grammar_field = "grammar";
  std::size_t max_response_bytes = 64U << 20U;
};

/// The server answered with an HTTP error status.
class HttpStatusError : public nl::LlmError {
 public:
  HttpStatusError(const std::string& what, unsigned status, std::string server_message)
      : nl::LlmError(what), status_(status), server_message_(std::move(server_message)) {}
  unsigned status() const noexcept { return status_; }
  const std::string& server_message() const noexcept { return server_message_; }

 private:
  unsigned status_;
  std::string server_message_;
};

/// No answer within an attempt's timeout, or the request's deadline (the caller's time
/// budget) left no time for one.
class TimeoutError : public nl::LlmError {
 public:
  using nl::LlmError::LlmError;
};

class OpenAiClient {
 public:
  explicit OpenAiClient(ClientOptions options = {});

  /// Sends `request`, retrying as the file comment says; throws nl::LlmError.
  nl::ChatResponse complete(const nl::ChatRequest& request);

  const ClientOptions& options() const noexcept { return options_; }
  const Url& url() const noexcept { return url_; }
  /// HTTP attempts the last `complete` made (1 when the first one answered).
  int last_attempts() const noexcept { return last_attempts_; }

  /// The JSON body `complete` sends for `request`.
  std::string request_body(const nl::ChatRequest& request) const;

 private:
  /// The limit of one HTTP attempt: the client's timeout, or what is left of the
  /// request's deadline when that is less.
  struct AttemptLimit {
    std::chrono::milliseconds timeout;
    bool by_deadline = false;
    std::string text() const;
  };
  nl::ChatResponse attempt(const std::string& body, const AttemptLimit& limit);
  template <class Stream>
  nl::ChatResponse exchange(Stream& stream, boost::asio::io_context& ioc, const AttemptLimit& limit,
                            const std::string& body);
  /// `text` made safe to print: control characters escaped, the API key masked.
  std::string safe(std::string_view text) const;

  ClientOptions options_;
  Url url_;
  std::string api_key_;
  int last_attempts_ = 0;
};

// Implementation

namespace detail {

namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace net = boost::asio;
namespace json = boost::json;

/// A failure worth another attempt.
struct Retryable {
  std::string message;
  std::optional<std::chrono::milliseconds> retry_after;
};

/// Runs the asynchronous operation that `start(handler)` begins until it completes.
template <class Start>
beast::error_code run_op(net::io_context& ioc, Start&& start) {
  beast::error_code result;
  bool done = false;
  start([&](beast::error_code ec, auto&&...) {
    result = ec;
    done = true;
  });
  ioc.restart();
  ioc.run();
  if (!done) result = net::error::operation_aborted;
  return result;
}

}  // namespace detail

inline OpenAiClient::OpenAiClient(ClientOptions options)
    : options_(std::move(options)), url_(parse_url(options_.base_url)) {
  if (options_.api_key) {
    api_key_ = *options_.api_key;
  } else if (const char* k = std::getenv("TANDEM_LLM_API_KEY")) {
    api_key_ = k;
  }
  if (options_.timeout.count() <= 0) throw Error("the LLM request timeout must be positive");
  if (options_.max_retries < 0) options_.max_retries = 0;
}

inline std::string OpenAiClient::request_body(const nl::ChatRequest& request) const {
  namespace json = boost::json;
  json::object o;
  if (!options_.model.empty()) o["model"] = options_.model;
  json::array messages;
  for (std::size_t i = 0; i < request.messages.size(); ++i) {
    const auto& m = request.messages[i];
    if (!detail::valid_utf8(m.content) || !detail::valid_utf8(m.role))
      throw nl::LlmError("message " + std::to_string(i + 1) + " (" + detail::shorten(m.role, 20) +
                         ") is not valid UTF-8");
    messages.push_back(json::object{{"role", m.role}, {"content", m.content}});
  }
  o["messages"] = std::move(messages);
  o["temperature"] = request.temperature;
  if (request.max_tokens > 0) o["max_tokens"] = request.max_tokens;
  if (!request.stop.empty()) {
    json::array stop;
    for (const auto& s : request.stop) stop.emplace_back(s);
    o["stop"] = std::move(stop);
  }
  if (request.seed) o["seed"] = *request.seed;
  if (request.grammar) {
    if (!detail::valid_utf8(*request.grammar)) throw nl::LlmError("the grammar is not valid UTF-8");
    o[options_.grammar_field] = *request.grammar;
  }
  o["stream"] = options_.stream;
  return json::serialize(o);
}

inline std::string OpenAiClient::AttemptLimit::text() const {
  std::string t = std::to_string(timeout.count()) + " ms";
  return by_deadline ? t + " (what was left of the time budget)" : t;
}

inline std::string OpenAiClient::safe(std::string_view text) const {
  return nl::masked(nl::printable(text), api_key_);
}

inline nl::ChatResponse OpenAiClient::complete(const nl::ChatRequest& request) {
  using clock = std::chrono::steady_clock;
  const std::string body = request_body(request);
  const std::string where =
      "POST " + url_.scheme + "://" + url_.host_header() + url_.chat_completions_target();
  std::chrono::milliseconds backoff = options_.initial_backoff;
  const int max_attempts = options_.max_retries + 1;
  auto left = [&]() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(*request.deadline - clock::now());
  };
  last_attempts_ = 0;
  for (int attempt_no = 1;; ++attempt_no) {
    AttemptLimit limit{options_.timeout};
    if (request.deadline) {
      const auto rest = left();
      if (rest.count() < 1)
        throw TimeoutError(where + ": the time budget ran out before " +
                           (attempt_no == 1 ? std::string("the request could be sent")
                                            : "attempt " + std::to_string(attempt_no)));
      if (rest < limit.timeout) limit = {rest, true};
    }
    last_attempts_ = attempt_no;
    try {
      return attempt(body, limit);
    } catch (const detail::Retryable& r) {
      const std::string reason = safe(r.message);
      if (attempt_no >= max_attempts)
        throw nl::LlmError(where + ": " + reason + " (gave up after " + std::to_string(attempt_no) +
                           (attempt_no == 1 ? " attempt)" : " attempts)"));
      std::chrono::milliseconds wait = backoff;
      if (r.retry_after) wait = std::min(*r.retry_after, options_.max_retry_after);
      if (request.deadline && clock::now() + wait >= *request.deadline) {
        const std::string asked =
            r.retry_after ? "the server asks to wait " + nl::seconds_text(*r.retry_after) +
                                " (Retry-After) before another attempt"
                          : "another attempt would follow a wait of " + nl::seconds_text(wait);
        throw TimeoutError(where + ": " + reason + "; " + asked + ", but only " +
                           nl::seconds_text(std::max(left(), std::chrono::milliseconds(0))) +
                           " of the time budget are left (gave up after " +
                           std::to_string(attempt_no) +
                           (attempt_no == 1 ? " attempt)" : " attempts)"));
      }
      if (options_.on_retry_wait)
        options_.on_retry_wait(
            RetryWait{wait, reason, attempt_no + 1, max_attempts, r.retry_after.has_value()});
      std::this_thread::sleep_for(wait);
      backoff = std::min(backoff * 2, options_.max_backoff);
    } catch (const HttpStatusError& e) {
      throw HttpStatusError(where + ": " + safe(e.what()), e.status(), safe(e.server_message()));
    } catch (const TimeoutError& e) {
      throw TimeoutError(where + ": " + safe(e.what()));
    } catch (const nl::LlmError& e) {
      throw nl::LlmError(where + ": " + safe(e.what()));
    }
  }
}

inline nl::ChatResponse OpenAiClient::attempt(const std::string& body, const AttemptLimit& limit) {
  namespace net = detail::net;
  namespace beast = detail::beast;
  using tcp = net::ip::tcp;
  const auto deadline = std::chrono::steady_clock::now() + limit.timeout;
  auto timed_out = [&]() -> nl::ChatResponse {
    // A retry after the budget's own cut would find no time left: not retryable.
    if (options_.retry_on_timeout && !limit.by_deadline)
      throw detail::Retryable{"no answer within " + limit.text(), std::nullopt};
    throw TimeoutError("no answer within " + limit.text());
  };
  net::io_context ioc;

  // Resolve, bounded by the deadline.
  tcp::resolver resolver(ioc);
  beast::error_code rec;
  tcp::resolver::results_type endpoints;
  bool resolved = false;
  resolver.async_resolve(url_.host, url_.port,
                         [&](beast::error_code ec, tcp::resolver::results_type r) {
                           rec = ec;
                           endpoints = std::move(r);
                           resolved = true;
                         });
  ioc.run_for(limit.timeout);
  if (!resolved) {
    resolver.cancel();
    ioc.restart();
    ioc.run();
    return timed_out();
  }
  if (rec) throw detail::Retryable{"cannot resolve " + url_.host + ": " + rec.message(), {}};

  if (!url_.tls()) {
    beast::tcp_stream stream(ioc);
    stream.expires_at(deadline);
    const auto ec = detail::run_op(
        ioc, [&](auto handler) { stream.async_connect(endpoints, std::move(handler)); });
    if (ec == beast::error::timeout) return timed_out();
    if (ec) throw detail::Retryable{"cannot connect: " + ec.message(), {}};
    auto response = exchange(stream, ioc, limit, body);
    beast::error_code ignored;
    stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
    return response;
  }

  net::ssl::context ctx(net::ssl::context::tls_client);
  ctx.set_default_verify_paths();
  if (!options_.ca_certificates_pem.empty()) {
    beast::error_code cec;
    ctx.add_certificate_authority(
        net::buffer(options_.ca_certificates_pem.data(), options_.ca_certificates_pem.size()), cec);
    if (cec) throw nl::LlmError("the extra CA certificates do not load: " + cec.message());
  }
  ctx.set_verify_mode(options_.verify_tls ? net::ssl::verify_peer : net::ssl::verify_none);
  beast::ssl_stream<beast::tcp_stream> stream(ioc, ctx);
  // Server Name Indication for a host name (not for an IP address): SSL_set_tlsext_host_name,
  // without the macro's C cast.
  beast::error_code not_ip;
  net::ip::make_address(url_.host, not_ip);
  if (not_ip && SSL_ctrl(stream.native_handle(), SSL_CTRL_SET_TLSEXT_HOSTNAME,
                         TLSEXT_NAMETYPE_host_name, const_cast<char*>(url_.host.c_str())) != 1)
    throw nl::LlmError("cannot set the TLS server name " + url_.host);
  if (options_.verify_tls) stream.set_verify_callback(net::ssl::host_name_verification(url_.host));
  beast::get_lowest_layer(stream).expires_at(deadline);
  auto ec = detail::run_op(ioc, [&](auto handler) {
    beast::get_lowest_layer(stream).async_connect(endpoints, std::move(handler));
  });
  if (ec == beast::error::timeout) return timed_out();
  if (ec) throw detail::Retryable{"cannot connect: " + ec.message(), {}};
  ec = detail::run_op(ioc, [&](auto handler) {
    stream.async_handshake(net::ssl::stream_base::client, std::move(handler));
  });
  if (ec == beast::error::timeout) return timed_out();
  if (ec) throw nl::LlmError("TLS handshake with " + url_.host + " failed: " + ec.message());
  auto response = exchange(stream, ioc, limit, body);
  // A polite close, but never past the attempt's limit (the budget may be nearly spent).
  beast::get_lowest_layer(stream).expires_at(
      std::min(deadline, std::chrono::steady_clock::now() + std::chrono::seconds(2)));
  detail::run_op(ioc, [&](auto handler) { stream.async_shutdown(std::move(handler)); });
  return response;
}

template <class Stream>
nl::ChatResponse OpenAiClient::exchange(Stream& stream, boost::asio::io_context& ioc,
                                        const AttemptLimit& limit, const std::string& body) {
  namespace beast = detail::beast;
  namespace http = detail::http;
  namespace json = detail::json;
  // The stream's expiry was set by the caller from `limit` and bounds every step.
  auto timed_out = [&]() -> nl::ChatResponse {
    if (options_.retry_on_timeout && !limit.by_deadline)
      throw detail::Retryable{"no answer within " + limit.text(), std::nullopt};
    throw TimeoutError("no answer within " + limit.text());
  };

  http::request<http::string_body> req{http::verb::post, url_.chat_completions_target(), 11};
  req.set(http::field::host, url_.host_header());
  req.set(http::field::user_agent, "tandem-llm-client/0.1");
  req.set(http::field::content_type, "application/json");
  req.set(http::field::accept, options_.stream ? "text/event-stream" : "application/json");
  if (!api_key_.empty()) req.set(http::field::authorization, "Bearer " + api_key_);
  req.body() = body;
  req.prepare_payload();

  auto ec = detail::run_op(
      ioc, [&](auto handler) { http::async_write(stream, req, std::move(handler)); });
  if (ec == beast::error::timeout) return timed_out();
  if (ec) throw detail::Retryable{"sending the request failed: " + ec.message(), {}};

  beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(options_.max_response_bytes);
  ec = detail::run_op(ioc, [&](auto handler) {
    http::async_read_header(stream, buffer, parser, std::move(handler));
  });
  if (ec == beast::error::timeout) return timed_out();
  if (ec && ec.category() == http::make_error_code(http::error::bad_version).category() &&
      ec != http::error::end_of_stream && ec != http::error::partial_message)
    throw nl::LlmError("the server's answer is not HTTP (" + ec.message() + ")");
  if (ec) throw detail::Retryable{"the connection ended before an answer: " + ec.message(), {}};

  const unsigned status = parser.get().result_int();
  const auto& header = parser.get();
  const std::string content_type(header[http::field::content_type]);
  const bool event_stream = content_type.find("text/event-stream") != std::string::npos;

  auto read_all = [&]() {
    while (!parser.is_done()) {
      auto e = detail::run_op(
          ioc, [&](auto handler) { http::async_read(stream, buffer, parser, std::move(handler)); });
      if (e == beast::error::timeout) timed_out();
      if (e == http::error::body_limit)
        throw nl::LlmError("the answer is larger than " +
                           std::to_string(options_.max_response_bytes) + " bytes");
      if (e) throw detail::Retryable{"the connection broke during the answer: " + e.message(), {}};
    }
  };

  if (status != 200) {
    std::optional<std::chrono::milliseconds> retry_after;
    if (auto it = header.find(http::field::retry_after); it != header.end())
      retry_after =
          detail::parse_retry_after(std::string_view(it->value().data(), it->value().size()));
    std::string message;
    try {
      read_all();
      message = detail::server_message(parser.get().body());
    } catch (const nl::LlmError&) {
      throw;
    } catch (const detail::Retryable&) {
      message = "(the body was cut off)";
    }
    const std::string what = "HTTP " + std::to_string(status) + " " + std::string(header.reason()) +
                             (message.empty() ? "" : ": ") + message;
    if (status == 429 || status == 408 || status == 500 || status == 502 || status == 503 ||
        status == 504)
      throw detail::Retryable{what, retry_after};
    throw HttpStatusError(what, status, message);
  }

  nl::ChatResponse out;
  if (!event_stream) {
    read_all();
    const std::string& text = parser.get().body();
    json::error_code jec;
    json::value v = json::parse(text, jec);
    if (jec || !v.is_object())
      throw nl::LlmError("malformed JSON in the answer (" +
                         (jec ? jec.message() : std::string("not an object")) +
                         "): " + detail::shorten(text));
    const auto& o = v.as_object();
    if (o.contains("error")) throw nl::LlmError("the server says: " + detail::server_message(text));
    bool saw_content = false;
    if (!detail::read_choice(o, "message", out.text, out.finish_reason, saw_content))
      throw nl::LlmError("the answer has no choices: " + detail::shorten(text));
    if (!saw_content)
      throw nl::LlmError("the answer's first choice has no text content: " + detail::shorten(text));
    out.model = detail::model_of(o);
    if (options_.on_delta) options_.on_delta(out.text);
    return out;
  }

  // Server-sent events.
  SseParser sse;
  bool done = false;
  bool any_choice = false;
  bool saw_content = false;
  bool delivered = false;  // pieces were handed to on_delta: a retry would repeat them
  std::size_t consumed = 0;
  auto on_event = [&](std::string_view data) {
    if (done) return;
    if (data == "[DONE]") {
      done = true;
      return;
    }
    json::error_code jec;
    json::value v = json::parse(data, jec);
    if (jec || !v.is_object())
      throw nl::LlmError("malformed JSON in a streamed event (" +
                         (jec ? jec.message() : std::string("not an object")) +
                         "): " + detail::shorten(data));
    const auto& o = v.as_object();
    if (o.contains("error")) throw nl::LlmError("the server says: " + detail::server_message(data));
    std::string piece;
    bool piece_content = false;
    if (detail::read_choice(o, "delta", piece, out.finish_reason, piece_content)) any_choice = true;
    saw_content = saw_content || piece_content;
    if (out.model.empty()) out.model = detail::model_of(o);
    if (!piece.empty()) {
      out.text += piece;
      if (options_.on_delta) {
        delivered = true;
        options_.on_delta(piece);
      }
    }
  };
  auto drain = [&]() {
    const std::string& b = parser.get().body();
    if (b.size() > consumed) {
      sse.feed(std::string_view(b).substr(consumed), on_event);
      consumed = b.size();
    }
  };
  drain();
  while (!done && !parser.is_done()) {
    auto e = detail::run_op(ioc, [&](auto handler) {
      http::async_read_some(stream, buffer, parser, std::move(handler));
    });
    drain();
    if (done) break;
    if (e == beast::error::timeout) return timed_out();
    if (e == http::error::body_limit)
      throw nl::LlmError("the streamed answer is larger than " +
                         std::to_string(options_.max_response_bytes) + " bytes");
    if (e) {
      if (delivered) throw nl::LlmError("the stream broke off: " + e.message());
      throw detail::Retryable{"the stream broke off: " + e.message(), {}};
    }
  }
  if (!done) sse.finish(on_event);
  if (!done && out.finish_reason.empty())
    throw nl::LlmError("the stream ended without [DONE] or a finish reason (" +
                       std::to_string(out.text.size()) + " bytes of answer so far)");
  if (!any_choice) throw nl::LlmError("the streamed answer has no choices");
  if (!saw_content) throw nl::LlmError("the streamed answer has no text content");
  return out;
}

static_assert(nl::check_llm_client<OpenAiClient>());

}  // namespace tandem::llm_client
