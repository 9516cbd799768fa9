// SPDX-License-Identifier: MIT
#pragma once
/// \file The `LlmClient` concept: chat messages in, text out. The library holds no
/// networking; `examples/llm_client` supplies an OpenAI-compatible HTTP model of it.
///
/// Valid expressions (`c` a `C&`, `r` a `const ChatRequest&`):
///
/// | expression      | type           | meaning                                              |
/// |-----------------|----------------|------------------------------------------------------|
/// | `c.complete(r)` | `ChatResponse` | the model's answer to `r.messages`; throws LlmError  |
///
/// A client honours what it can of the request (temperature, max_tokens, stop, seed,
/// grammar) and ignores what its server cannot do; `grammar` is a GBNF grammar
/// (`tandem/nl/gbnf.hpp`) that a constraining server (llama.cpp's `grammar`) applies.
/// `deadline` is different: it is the caller's whole budget for the request, waits between
/// retries included, and a client must not run past it (it gives up with an `LlmError`
/// that says so rather than wait for an answer that would come too late).

#include <chrono>
#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tandem/config.hpp>

namespace tandem::nl {

/// One message of a chat: `role` is "system", "user" or "assistant".
struct ChatMessage {
  std::string role;
  std::string content;
  friend bool operator==(const ChatMessage&, const ChatMessage&) = default;
};

/// A chat-completion request.
struct ChatRequest {
  std::vector<ChatMessage> messages;
  double temperature = 0.0;
  int max_tokens = 256;
  std::vector<std::string> stop;
  std::optional<std::uint64_t> seed;
  /// A GBNF grammar that constrains decoding, for servers that support it.
  std::optional<std::string> grammar;
  /// The time by which the whole request must be done, retries and their waits included;
  /// nullopt: only the client's own limits.
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

/// A chat-completion answer.
struct ChatResponse {
  std::string text;           ///< the assistant message's content
  std::string finish_reason;  ///< "stop", "length", ... (empty when the server said none)
  std::string model;          ///< the model the server says answered (may be empty)
};

/// A model server could not answer (after the client's own retries): the message says
/// what happened (HTTP status and the server's message, a timeout, malformed JSON, ...).
class LlmError : public Error {
 public:
  using Error::Error;
};

namespace detail {

/// `c.complete(request)` returns a `ChatResponse`.
template <class C>
concept HasComplete = requires(C& c, const ChatRequest& r) {
  { c.complete(r) } -> std::same_as<ChatResponse>;
};

}  // namespace detail

/// A chat model (see the table above).
template <class C>
concept LlmClient = detail::HasComplete<C>;

/// Checks `C` against `LlmClient` with a readable message; use as
/// `static_assert(check_llm_client<C>())`.
template <class C>
constexpr bool check_llm_client() {
  static_assert(detail::HasComplete<C>,
                "tandem::nl::LlmClient: C must provide `ChatResponse complete(const "
                "ChatRequest&)`; see tandem/nl/llm_client.hpp");
  return detail::HasComplete<C>;
}

/// A duration as the LLM path writes it in its messages: "5 s", "0.25 s", "100000 s".
inline std::string seconds_text(std::chrono::milliseconds ms) {
  std::string t = std::to_string(ms.count() / 1000);
  if (const long long frac = ms.count() % 1000; frac != 0) {
    std::string f = std::to_string(frac);
    f = std::string(3 - f.size(), '0') + f;
    while (f.back() == '0') f.pop_back();
    t += "." + f;
  }
  return t + " s";
}

}  // namespace tandem::nl
