// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem translate`: commands and preferences in English to formulas (CLI.md,
/// "Language").
///
/// Texts come from the arguments, or one per line from standard input (blank lines are
/// skipped); each prints one formula line in Spot syntax on standard output. Without
/// `--llm` (or `$TANDEM_LLM_URL`) the embedded offline translator answers; with it, an
/// OpenAI-compatible server does (`LlmTranslator` over `llm_client::OpenAiClient`), the key
/// coming from `$TANDEM_LLM_API_KEY`. A text that cannot be translated prints
/// `error: cannot translate "TEXT": WHY` (and, for a model, its attempts) on standard error;
/// the others still print, and the exit status is then 1.

#include <chrono>
#include <cstdlib>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <tandem/ltl/print.hpp>
#include <tandem/nl/translator.hpp>

#include "args.hpp"

#if __has_include(<tandem/nl/offline_translator.hpp>)
#include <tandem/nl/offline_translator.hpp>
#define TANDEM_CLI_HAS_OFFLINE_TRANSLATOR 1
#endif

#if defined(TANDEM_HAS_LLM_CLIENT)
#include <tandem/nl/llm_translator.hpp>

#include "llm_client/openai_client.hpp"
#endif

namespace tandem::cli {

#if defined(TANDEM_HAS_LLM_CLIENT)
/// The HTTP client's options for `--llm URL --model NAME` (a bad URL is a usage error);
/// shared by every subcommand that can ask a model server.
inline llm_client::ClientOptions llm_client_options(const std::string& url,
                                                    const std::string& model) {
  llm_client::ClientOptions options;
  try {
    options.base_url = llm_client::parse_url(url).to_string();
  } catch (const llm_client::UrlError& e) {
    throw UsageError(std::string("--llm: ") + e.what());
  }
  options.model = model;
  return options;
}
#endif

namespace detail::translate {

inline void usage(std::ostream& out) {
  out << "usage: tandem translate [--kind command|preference] [--llm URL] [--model NAME]\n"
         "                        [--timeout SECONDS] [--vocabulary P,Q,...] [TEXT ...]\n"
         "\n"
         "Translates each TEXT (or each line of standard input) to a formula, printed one a\n"
         "line in Spot syntax.\n"
         "  --kind        command (default): a task, as LTL over finite traces;\n"
         "                preference: who does what, as task literals ('I'll do a' -> !a)\n"
         "  --vocabulary  the propositions (regions, tasks) the formula may use, comma-separated\n"
         "  --llm URL     an OpenAI-compatible server, e.g. http://127.0.0.1:8080/v1 (default:\n"
         "                $TANDEM_LLM_URL; without either, or with 'offline', the embedded\n"
         "                offline translator answers); key from $TANDEM_LLM_API_KEY\n"
         "  --model NAME  the model to ask for (default: $TANDEM_LLM_MODEL, else the server's)\n"
         "  --timeout S   bounds each request to the server (default 120 seconds)\n"
         "An answer that does not parse, or uses propositions outside --vocabulary, is asked\n"
         "again with the error fed back (3 attempts in all). A text that cannot be translated\n"
         "prints an 'error:' line for it, and the exit status is 1.\n";
}

inline std::vector<std::string> split_vocabulary(const std::string& list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = name.find_first_not_of(" \t");
    const auto e = name.find_last_not_of(" \t");
    name = b == std::string::npos ? std::string() : name.substr(b, e - b + 1);
    if (name.empty())
      throw UsageError("--vocabulary has an empty name in '" + list +
                       "' (write names separated by commas)");
    names.push_back(std::move(name));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

inline double timeout_seconds(const Args& args) {
  const auto v = args.value("timeout");
  if (!v) return 120.0;
  std::size_t used = 0;
  double s = 0;
  try {
    s = std::stod(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size() || v->empty() || !(s > 0) || s > 86400)
    throw UsageError("--timeout must be a number of seconds above 0 (at most 86400), not '" + *v +
                     "'");
  return s;
}

/// Prints the error of one text: the first line prefixed with "error: ", the rest as is.
inline void print_error(std::ostream& err, const std::string& what) {
  err << "error: " << what << "\n";
}

template <class Translate>
int run_texts(const std::vector<std::string>& texts, Translate&& translate, std::ostream& out,
              std::ostream& err) {
  int status = 0;
  for (const auto& text : texts) {
    try {
      out << ltl::to_string(translate(text)) << "\n";
    } catch (const Error& e) {
      out.flush();
      print_error(err, e.what());
      status = 1;
    }
  }
  return status;
}

}  // namespace detail::translate

inline int run_translate_command(const std::vector<std::string>& argv, std::istream& in,
                                 std::ostream& out, std::ostream& err) {
  const Args args(argv, {"kind", "llm", "model", "timeout", "vocabulary"});
  if (args.flag("help")) {
    detail::translate::usage(out);
    return 0;
  }
  const std::string kind_name = args.choice("kind", {"command", "preference"}, "command");
  const nl::TextKind kind = *nl::text_kind_from_string(kind_name);
  std::vector<std::string> vocabulary;
  if (auto v = args.value("vocabulary")) vocabulary = detail::translate::split_vocabulary(*v);
  const double timeout = detail::translate::timeout_seconds(args);
  std::optional<std::string> url = args.value("llm");
  if (!url) {
    if (const char* env = std::getenv("TANDEM_LLM_URL"); env != nullptr && *env != '\0') url = env;
  }
  if (url && (url->empty() || *url == "offline")) url.reset();
  std::string model = args.value_or("model", "");
  if (model.empty())
    if (const char* env = std::getenv("TANDEM_LLM_MODEL")) model = env;

  std::vector<std::string> texts = args.positional();
  if (texts.empty()) {
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      texts.push_back(line);
    }
  }

  if (url) {
#if defined(TANDEM_HAS_LLM_CLIENT)
    llm_client::ClientOptions options = llm_client_options(*url, model);
    options.timeout = std::chrono::milliseconds(static_cast<long long>(timeout * 1000.0));
    llm_client::OpenAiClient client(options);
    nl::LlmTranslator<llm_client::OpenAiClient&> translator(client);
    return detail::translate::run_texts(
        texts,
        [&](const std::string& text) {
          return translator.translate({text, kind, vocabulary});
        },
        out, err);
#else
    (void)timeout;
    err << "error: this tandem was built without the HTTP client, so --llm (or TANDEM_LLM_URL) "
           "cannot be used; rebuild with the tandem_llm_client target linked\n";
    return 1;
#endif
  }
  (void)timeout;
#if defined(TANDEM_CLI_HAS_OFFLINE_TRANSLATOR)
  nl::OfflineTranslator offline;
  return detail::translate::run_texts(
      texts,
      [&](const std::string& text) {
        return offline.translate({text, kind, vocabulary});
      },
      out, err);
#else
  err << "error: the offline translator is not available in this build; use --llm URL\n";
  return 1;
#endif
}

}  // namespace tandem::cli
