// SPDX-License-Identifier: MIT
#pragma once
/// \file `error_reply`: a script step of the loopback model server (llm_client/test_server.hpp)
/// that answers with an HTTP error in OpenAI's shape, `{"error":{"message":...}}`, and may
/// ask the client to wait (`Retry-After`), for the LLM client's and the CLI's retry tests.

#include <optional>
#include <string>
#include <string_view>

#include "llm_client/test_server.hpp"

namespace tandem::test {

/// Answers every request of its connection with `status reason`, the body
/// `{"error":{"message":"<message>"}}` and, given `retry_after_seconds`, the header
/// `Retry-After: <seconds>`.
inline TestServer::Handler error_reply(unsigned status, std::string_view reason,
                                       std::string_view message,
                                       std::optional<long> retry_after_seconds = std::nullopt) {
  std::string body = R"({"error":{"message":")";
  for (const char c : message) {
    if (c == '"' || c == '\\') body += '\\';
    body += c;
  }
  body += R"("}})";
  const std::string headers =
      retry_after_seconds ? "Retry-After: " + std::to_string(*retry_after_seconds) + "\r\n" : "";
  const std::string response = http_response(status, reason, body, headers);
  return [response](Connection& c) { c.write(response); };
}

}  // namespace tandem::test
