// SPDX-License-Identifier: MIT
/// \file `llm_translate`: translate commands or preferences with a model server.
///
///   llm_translate [--url URL] [--model NAME] [--kind command|preference]
///                 [--vocabulary P,Q,...] [--stream] [--grammar] [--raw] [--timeout S] TEXT...
///
/// Starts nothing itself: point it at llama.cpp's server (`llama-server -m model.gguf`,
/// http://127.0.0.1:8080/v1, the default), Ollama (http://127.0.0.1:11434/v1), vLLM, or
/// OpenAI (https://api.openai.com/v1 with TANDEM_LLM_API_KEY set). `--raw` prints the
/// model's answer to the prompt instead of the checked formula.
///
/// `--timeout S` is the whole budget of one text (requests, retries and the waits between
/// them; 0.001 to 86400 s, default 120); each wait is announced on standard error. What
/// the server wrote is printed escaped (`nl::printable`), with the API key masked.

#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <tandem/ltl/print.hpp>
#include <tandem/nl/llm_translator.hpp>
#include <tandem/nl/prompt.hpp>
#include <tandem/nl/safe_text.hpp>

#include "llm_client/openai_client.hpp"
#include "llm_client/timeout.hpp"

namespace {

void usage(std::ostream& out) {
  out << "usage: llm_translate [--url URL] [--model NAME] [--kind command|preference]\n"
         "                     [--vocabulary P,Q,...] [--stream] [--grammar] [--raw]\n"
         "                     [--timeout SECONDS] TEXT...\n"
         "Translates each TEXT with an OpenAI-compatible server (default "
         "http://127.0.0.1:8080/v1,\nor $TANDEM_LLM_URL); the key comes from "
         "$TANDEM_LLM_API_KEY.\n"
         "  --timeout S  the whole time budget of one TEXT, retries and waits included\n"
         "               (0.001 to 86400 seconds; default 120)\n";
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  tandem::llm_client::ClientOptions options;
  if (const char* u = std::getenv("TANDEM_LLM_URL")) options.base_url = u;
  const char* key = std::getenv("TANDEM_LLM_API_KEY");
  options.api_key = key != nullptr ? key : "";
  // Text from the server, as it may be shown: escaped, and the key masked.
  auto shown = [&](std::string_view text) {
    return tandem::nl::masked(tandem::nl::printable(text, tandem::nl::Newlines::keep),
                              *options.api_key);
  };
  tandem::nl::TextKind kind = tandem::nl::TextKind::command;
  std::vector<std::string> vocabulary;
  std::vector<std::string> texts;
  bool raw = false;
  bool grammar = false;
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw std::runtime_error(a + " needs a value");
        return args[++i];
      };
      if (a == "--help" || a == "-h") {
        usage(std::cout);
        return 0;
      } else if (a == "--url") {
        options.base_url = value();
      } else if (a == "--model") {
        options.model = value();
      } else if (a == "--kind") {
        auto k = tandem::nl::text_kind_from_string(value());
        if (!k) throw std::runtime_error("--kind must be command or preference");
        kind = *k;
      } else if (a == "--vocabulary") {
        vocabulary = split_commas(value());
      } else if (a == "--timeout") {
        try {
          options.timeout = tandem::llm_client::parse_timeout(value());
        } catch (const tandem::llm_client::TimeoutValueError& e) {
          throw std::runtime_error("--timeout " + std::string(e.what()));
        }
      } else if (a == "--stream") {
        options.stream = true;
      } else if (a == "--grammar") {
        grammar = true;
      } else if (a == "--raw") {
        raw = true;
      } else if (a.rfind("--", 0) == 0) {
        throw std::runtime_error("unknown option " + a);
      } else {
        texts.push_back(a);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "llm_translate: " << shown(e.what()) << "\n";
    usage(std::cerr);
    return 2;
  }
  if (texts.empty()) {
    usage(std::cerr);
    return 2;
  }
  int status = 0;
  try {
    if (options.stream)
      options.on_delta = [&](std::string_view piece) { std::cerr << shown(piece) << std::flush; };
    options.on_retry_wait = [&](const tandem::llm_client::RetryWait& w) {
      std::cerr << "note: waiting " << tandem::nl::seconds_text(w.wait) << " before attempt "
                << w.next_attempt << " of " << w.max_attempts << " ("
                << (w.server_asked ? "as the server asked: " : "") << shown(w.reason) << ")\n";
    };
    tandem::llm_client::OpenAiClient client(options);
    tandem::nl::LlmTranslatorOptions topts;
    topts.constrain = grammar;
    topts.time_budget = options.timeout;
    tandem::nl::LlmTranslator<tandem::llm_client::OpenAiClient&> translator(client, topts);
    for (const auto& text : texts) {
      try {
        if (raw) {
          tandem::nl::ChatRequest request;
          request.messages = tandem::nl::build_prompt(kind, text, vocabulary);
          request.deadline = std::chrono::steady_clock::now() + options.timeout;
          std::cout << shown(client.complete(request).text) << "\n";
        } else {
          const auto f = translator.translate({text, kind, vocabulary});
          if (options.stream) std::cerr << "\n";
          std::cout << tandem::ltl::to_string(f) << "\n";
        }
      } catch (const tandem::Error& e) {
        std::cerr << "error: " << shown(e.what()) << "\n";
        status = 1;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << shown(e.what()) << "\n";
    return 1;
  }
  return status;
}
